#pragma once
// Step-response figures of a recorded step test (paper 004 reports its tanh steps this way):
// 10-90 % rise time, percent overshoot, 2 % settling time and the final error. Non-RT: computed
// from the telemetry after the run.

#include <span>

namespace rig::telemetry {

struct StepResponse {
  bool valid = false;        // false: the reference holds no step (or the record is too short)
  double step_start_s = 0;   // where the reference left its initial value (1 % of the step)
  double rise_s = 0;         // measured 10 % -> 90 % of the step
  double overshoot_pct = 0;  // peak beyond the final value, % of the step (0 if none)
  double settling_s = 0;     // from step start until the measurement stays within 2 % of the step
  double final_error = 0;    // mean (reference - measured) over the last 10 % of the record
};

// t, reference and measured are samples of one test phase (no fade-out); the step goes from the
// reference's first value to its last.
StepResponse analyse_step(std::span<const double> t, std::span<const double> reference,
                          std::span<const double> measured);

}  // namespace rig::telemetry
