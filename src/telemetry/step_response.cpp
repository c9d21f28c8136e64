#include "telemetry/step_response.hpp"

#include <cmath>

namespace rig::telemetry {

StepResponse analyse_step(std::span<const double> t, std::span<const double> reference,
                          std::span<const double> measured) {
  StepResponse s;
  if (t.size() < 10 || reference.size() != t.size() || measured.size() != t.size()) return s;
  const double r0 = reference.front();
  // The step's top is where the reference is farthest from its start; a pulse (a step that
  // returns, paper 004's tanh pulses) is analysed up to where the reference leaves its top.
  std::size_t top = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::abs(reference[i] - r0) > std::abs(reference[top] - r0)) top = i;
  }
  const double r1 = reference[top];
  const double step = r1 - r0;
  if (!(std::abs(step) > 0.0)) return s;
  std::size_t n = top;
  while (n < t.size() && std::abs(reference[n] - r1) <= 0.01 * std::abs(step)) ++n;
  // Progress of a value along the step: 0 at the initial level, 1 at the final one.
  const auto progress = [&](double v) { return (v - r0) / step; };

  std::size_t start = 0;
  while (start < n && std::abs(progress(reference[start])) < 0.01) ++start;
  if (start == n) return s;
  s.step_start_s = t[start];

  std::size_t i10 = start;
  while (i10 < n && progress(measured[i10]) < 0.1) ++i10;
  std::size_t i90 = i10;
  while (i90 < n && progress(measured[i90]) < 0.9) ++i90;
  if (i90 == n) return s;  // never reached 90 %: no rise time to report
  s.rise_s = t[i90] - t[i10];

  double peak = 1.0;
  std::size_t last_outside = i90;
  for (std::size_t i = i90; i < n; ++i) {
    const double p = progress(measured[i]);
    peak = std::max(peak, p);
    if (std::abs(p - progress(reference[i])) > 0.02) last_outside = i;
  }
  s.overshoot_pct = 100.0 * (peak - 1.0);
  s.settling_s = t[std::min(last_outside + 1, n - 1)] - s.step_start_s;

  const std::size_t tail = n - std::max<std::size_t>(1, (n - i90) / 10);
  double sum = 0.0;
  for (std::size_t i = tail; i < n; ++i) sum += reference[i] - measured[i];
  s.final_error = sum / static_cast<double>(n - tail);
  s.valid = true;
  return s;
}

}  // namespace rig::telemetry
