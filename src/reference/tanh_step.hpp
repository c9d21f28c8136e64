#pragma once
// Paper 004 (Section 4) compares step responses on a step "approximated by a differentiable
// function involving the hyperbolic tangent function", because its NLC needs the reference's
// derivative; the paper does not print the formula. rigd uses
//   y(t) = offset + amplitude/2 [1 + tanh((t - start_s)/tau_s)]                     (step)
//   y(t) = offset + amplitude/2 [tanh((t - start_s)/tau_s) - tanh((t - end_s)/tau_s)] (pulse)
// the pulse being the paper's application and removal of the step force (Figs. 4, 6-9). The
// 10-90 % rise time is 2 atanh(0.8) tau_s = 2.197 tau_s; the value is within 1e-4 of the final
// levels 5 tau_s from each edge. Derivatives with T = tanh(u): T' = 1 - T^2,
// T'' = -2 T (1 - T^2), T''' = (1 - T^2)(6 T^2 - 2), each divided by tau_s^n.

#include <memory>

#include "rig/config.hpp"
#include "rig/trajectory.hpp"

namespace rig::reference {

class TanhStep final : public Trajectory {
 public:
  // end_s <= start_s means a step with no removal.
  TanhStep(double amplitude, double offset, double start_s, double tau_s, double end_s);
  [[nodiscard]] Derivatives at(double t_s) const noexcept override;

 private:
  [[nodiscard]] Derivatives edge(double t_s, double centre_s) const noexcept;
  double amplitude_, offset_, start_s_, tau_s_, end_s_;
};

// Keys: amplitude, tau_s (> 0), start_s (>= 0, required: the step centre), offset = 0, and
// end_s (> start_s, optional) for a pulse.
std::unique_ptr<Trajectory> make_tanh_step(config::Reader& r);

}  // namespace rig::reference
