#include "safety/validity.hpp"

#include <cmath>
#include <limits>

namespace rig::safety {

Fault SignalValidator::update(double value, Fault hal, double dt_s) noexcept {
  const double previous = last_;
  last_ = value;
  since_accepted_s_ += dt_s;
  if (hal != Fault::none) {
    // A value the HAL disowns is no evidence of a frozen converter: the stuck run restarts.
    last_ = std::numeric_limits<double>::quiet_NaN();
    same_ = 0;
    return hal;
  }
  if (!std::isfinite(value)) {
    same_ = 0;
    return Fault::non_finite;
  }
  same_ = value == previous ? same_ + 1 : 0;
  // same_ counts repeats, so N identical cycles are N - 1 repeats.
  if (spec_.stuck_cycles > 0 && same_ + 1 >= spec_.stuck_cycles) return Fault::stuck;
  if (std::isfinite(accepted_) && std::isfinite(spec_.max_rate) &&
      std::abs(value - accepted_) > spec_.max_rate * since_accepted_s_) {
    return Fault::implausible_rate;
  }
  accepted_ = value;
  since_accepted_s_ = 0.0;
  return Fault::none;
}

void SignalValidator::reset() noexcept {
  last_ = std::numeric_limits<double>::quiet_NaN();
  accepted_ = last_;
  since_accepted_s_ = 0.0;
  same_ = 0;
}

ValiditySpec read_validity(config::Reader& r) {
  ValiditySpec s;
  s.stuck_cycles = static_cast<std::uint32_t>(r.integer("stuck_cycles", 0, 10000000, 0));
  if (s.stuck_cycles == 1) {
    r.error("stuck_cycles", "must be 0 (off) or at least 2: one value cannot repeat itself");
  }
  s.max_rate = r.number("max_rate", config::Range::positive(), s.max_rate);
  r.done();
  return s;
}

}  // namespace rig::safety
