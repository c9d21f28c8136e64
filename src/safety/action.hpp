#pragma once
// What a tripped detector makes the station do, in increasing severity (MTS 793's limit actions).
// The supervisor applies the most severe action of the cycle; a less severe one never undoes a
// more severe one.

#include <cstdint>
#include <string_view>

namespace rig::safety {

enum class Action : std::uint8_t {
  none = 0,
  indicate,   // an event for the operator; the test goes on
  hold,       // freeze the reference where it is (program hold); the loop stays closed
  stop,       // ramp the reference to the channel's stop target, then hydraulics stay as they are
  interlock,  // valve null, hydraulics off, FAULT (latched until an operator reset)
  power_off,  // interlock and the station's power outputs off as well (e-stop grade)
};

[[nodiscard]] constexpr bool more_severe(Action a, Action b) noexcept {
  return static_cast<std::uint8_t>(a) > static_cast<std::uint8_t>(b);
}
[[nodiscard]] constexpr bool faults(Action a) noexcept {
  return a == Action::interlock || a == Action::power_off;
}

// The YAML/JSON identifier: "indicate", "hold", ...
[[nodiscard]] std::string_view name(Action a) noexcept;

}  // namespace rig::safety
