#pragma once
// Signal validity beyond what the HAL reports (NE 43 range, A/D saturation, stale): a non-finite
// value, a value stuck at exactly the same number for N cycles (a frozen converter or
// transmitter: a live 16-bit channel always shows some noise), and a rate of change no physical
// signal of the rig can have (a spike, a loose contact).
//
// The rate check compares against the last *accepted* value and the time since it was accepted:
// a one-sample spike is rejected and the next good sample is accepted again; a genuine jump
// (a specimen breaking) becomes plausible as the elapsed time grows, so it is accepted after
// |jump| / max_rate seconds instead of latching the signal invalid forever.

#include <cstdint>
#include <limits>

#include "rig/config.hpp"
#include "rig/signals.hpp"

namespace rig::safety {

struct ValiditySpec {
  std::uint32_t stuck_cycles = 0;                             // 0 = no stuck check
  double max_rate = std::numeric_limits<double>::infinity();  // SI units per second
};

class SignalValidator {
 public:
  SignalValidator() noexcept = default;
  explicit SignalValidator(const ValiditySpec& spec) noexcept : spec_(spec) {}

  // RT. The fault of this cycle's value given the HAL's own verdict `hal` (which wins) and the
  // loop period dt_s.
  Fault update(double value, Fault hal, double dt_s) noexcept;
  void reset() noexcept;

 private:
  ValiditySpec spec_;
  double last_ = std::numeric_limits<double>::quiet_NaN();      // previous raw value
  double accepted_ = std::numeric_limits<double>::quiet_NaN();  // last value that passed
  double since_accepted_s_ = 0.0;
  std::uint32_t same_ = 0;
};

// Reads one signal's checks, e.g. `force_N: {stuck_cycles: 200, max_rate: 5.0e6}`. Calls done().
ValiditySpec read_validity(config::Reader& r);

}  // namespace rig::safety
