#pragma once
// First-cut interlocks (the full supervisor with station states and graded actions comes later):
// limit breaches, an invalid controlled-variable feedback, a non-finite or failed controller step,
// too many consecutive deadline overruns and HAL errors each latch a fault. The latch keeps the
// first trip (the cause; later trips are consequences) and stays set until reset() — like
// LinuxCNC's estop_latch, a fault never clears itself.

#include <array>
#include <cstdint>
#include <limits>
#include <string_view>

#include "rig/config.hpp"
#include "rig/signals.hpp"

namespace rig::safety {

enum class FaultCode : std::uint8_t {
  none = 0,
  force_limit,
  position_limit,
  invalid_feedback,
  non_finite_command,
  controller_error,
  overruns,
  hal_read,
  hal_write,
  operator_abort,
};

// A sentence for people ("force limit") and the identifier for files ("force_limit").
[[nodiscard]] std::string_view describe(FaultCode code) noexcept;
[[nodiscard]] std::string_view code_name(FaultCode code) noexcept;

struct Limit {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  [[nodiscard]] bool inside(double v) const noexcept { return v >= lower && v <= upper; }
};

struct ChannelLimits {
  Limit force_N;
  Limit position_m;
};

// Reads `limits: {force_N: {lower, upper}, position_m: {lower, upper}}` (each optional).
ChannelLimits read_channel_limits(config::Reader& r);

struct Trip {
  FaultCode code = FaultCode::none;
  std::uint8_t channel = 0;
  double t_s = 0.0;
  double value = 0.0;  // the offending value (NaN for non-finite commands)
  double limit = 0.0;  // the limit it crossed (0 where none applies)
};

class Interlock {
 public:
  // RT. Latches the first trip; later calls while faulted are ignored.
  void trip(const Trip& t) noexcept {
    if (!faulted()) first_ = t;
  }
  // RT. Checks one channel's measured force and position against its limits.
  void check_limits(std::uint8_t channel, const ChannelSample& y, const ChannelLimits& limits,
                    double t_s) noexcept;

  [[nodiscard]] bool faulted() const noexcept { return first_.code != FaultCode::none; }
  [[nodiscard]] const Trip& first_trip() const noexcept { return first_; }
  // Non-RT: an operator reset. The caller checks that the cause is gone first.
  void reset() noexcept { first_ = {}; }

 private:
  Trip first_;
};

}  // namespace rig::safety
