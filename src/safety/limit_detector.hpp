#pragma once
// One limit detector (MTS 793's limit detectors): a watched quantity, a lower and an upper
// limit, a persistence (the value must be outside for N consecutive cycles before it trips: one
// noisy sample does not stop a test), a hysteresis for re-arming (after a trip the value must come
// back inside by this margin before the detector can trip again: no event storm from a value
// sitting on the limit) and the action a trip asks for.
//
// A detector is only evaluated while its `when` condition holds (a supply-pressure minimum means
// nothing with the hydraulics off); while inactive it forgets its persistence count but keeps a
// trip it already latched.

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "rig/config.hpp"
#include "safety/action.hpp"
#include "safety/quantity.hpp"

namespace rig::safety {

enum class ActiveWhen : std::uint8_t {
  always,         // every cycle
  hydraulics_on,  // while the station is pressurised (the loop is closed)
  running,        // while a test runs (RUNNING, STOPPING)
};

struct LimitSpec {
  Quantity quantity = Quantity::force;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  std::uint32_t persistence = 1;  // cycles outside before the trip
  double hysteresis = 0.0;        // re-arm once inside [lower + h, upper - h]
  Action action = Action::interlock;
  ActiveWhen when = ActiveWhen::always;
};

class LimitDetector {
 public:
  explicit LimitDetector(const LimitSpec& spec) noexcept : spec_(spec) {}

  struct Outcome {
    bool tripped = false;  // tripped this cycle
    bool rearmed = false;  // re-armed this cycle
    double limit = 0.0;    // the limit crossed (when tripped)
  };
  // RT. One cycle's value (finite: invalid signals are the validity checks' business).
  Outcome update(double value) noexcept;
  // RT. The detector is not evaluated this cycle: the persistence count restarts.
  void idle() noexcept { count_ = 0; }

  // Tripped and not yet re-armed: the condition that caused the trip is still present.
  [[nodiscard]] bool latched() const noexcept { return latched_; }
  [[nodiscard]] const LimitSpec& spec() const noexcept { return spec_; }
  // Non-RT (operator reset): forget the trip. Only called once the value is back inside.
  void clear() noexcept {
    latched_ = false;
    count_ = 0;
  }

 private:
  LimitSpec spec_;
  std::uint32_t count_ = 0;
  bool latched_ = false;
};

// Reads one quantity's limits from a channel's `limits:` map: either one map
//   force_N: {lower: -12000, upper: 12000, action: interlock, persistence: 1, hysteresis: 200,
//             when: always}
// or a list of them (e.g. an indicate level inside an interlock level). Appends to `out`.
void read_limits(config::Reader& limits, Quantity q, std::vector<LimitSpec>& out);

// The default `when` of each quantity: the supply minimum and the tracking error only mean
// something while a test runs, every other limit always.
[[nodiscard]] ActiveWhen default_when(Quantity q) noexcept;

}  // namespace rig::safety
