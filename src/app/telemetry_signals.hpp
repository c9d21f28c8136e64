#pragma once
// Signal names a subscriber may ask for, resolved once per subscription: "force" (channel 0) or
// "<channel>.force". Per channel: force, position, velocity, pressure_a, pressure_b, supply,
// return, far_end_position, reference, error, valve, drive_speed. Values are SI (N, m, m/s, Pa)
// as in telemetry.csv, the valve command in V and the drive speed in rad/s. Non-RT.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "telemetry/record.hpp"

namespace rig::app {

enum class SignalKind : unsigned char {
  force,
  position,
  velocity,
  pressure_a,
  pressure_b,
  supply,
  return_line,
  far_end_position,
  reference,
  error,
  valve,
  drive_speed,
};

struct SignalRef {
  std::string name;  // as asked for (the key in the stream's "values")
  std::size_t channel = 0;
  SignalKind kind = SignalKind::force;
};

// `err` says what is wrong when nothing is returned.
[[nodiscard]] std::optional<SignalRef> resolve_signal(const std::string& name,
                                                      const std::vector<std::string>& channels,
                                                      std::string& err);
[[nodiscard]] double signal_value(const telemetry::Record& r, const SignalRef& s) noexcept;

}  // namespace rig::app
