#pragma once
// The per-channel quantities a limit detector can watch. The first seven are the measured
// signals in rig::Signal order (so a Signal converts by value); the rest are derived each cycle.

#include <cstdint>
#include <string_view>

#include "rig/signals.hpp"

namespace rig::safety {

enum class Quantity : std::uint8_t {
  force,             // N
  position,          // m
  pressure_a,        // Pa
  pressure_b,        // Pa
  supply,            // Pa
  return_line,       // Pa
  far_end_position,  // m
  velocity,          // m/s, the estimate from position
  tracking_error,    // reference - controlled variable, in the controlled variable's unit
  valve_command,     // V, the controller's output before the valve saturation
  drive_speed,       // rad/s, the controller's drive-speed output
  count
};
inline constexpr std::size_t kQuantityCount = static_cast<std::size_t>(Quantity::count);

[[nodiscard]] constexpr Quantity quantity_of(Signal s) noexcept {
  return static_cast<Quantity>(static_cast<std::uint8_t>(s));
}
[[nodiscard]] constexpr bool is_measured(Quantity q) noexcept {
  return static_cast<std::size_t>(q) < kSignalCount;
}

// The YAML key of the quantity's limit ("force_N", "supply_Pa", "tracking_error", ...).
[[nodiscard]] std::string_view limit_key(Quantity q) noexcept;
// The identifier in events and JSON ("force", "supply", ...).
[[nodiscard]] std::string_view name(Quantity q) noexcept;
// The identifier of a signal fault ("below_range", "stuck", ...), "none" when valid.
[[nodiscard]] std::string_view name(Fault f) noexcept;

}  // namespace rig::safety
