#pragma once
// First-order discrete filters shared by the controllers. All are discretised with backward
// Euler (s -> (1 - z^-1) / T): its pole tau / (tau + T) lies in [0, 1) for every cut-off and
// period, so neither filter rings at the Nyquist frequency the way a Tustin derivative filter
// does once its cut-off passes 1 / (pi T) (318 Hz at 1 kHz). RT: noexcept, no allocation.

#include <numbers>

namespace rig::control {

// tau of a first-order filter with cut-off `cutoff_Hz`; 0 Hz means "no filter" (tau = 0).
[[nodiscard]] inline double time_constant_s(double cutoff_Hz) noexcept {
  return cutoff_Hz > 0.0 ? 1.0 / (2.0 * std::numbers::pi * cutoff_Hz) : 0.0;
}

// D(s) = s / (tau s + 1), backward Euler:
//   d_k = tau / (tau + T) * d_{k-1} + (x_k - x_{k-1}) / (tau + T).
// For a ramp of slope m, d_k converges to m (the geometric sum of the input increments m T).
class FilteredDerivative {
 public:
  explicit FilteredDerivative(double cutoff_Hz = 0.0) noexcept
      : tau_s_(time_constant_s(cutoff_Hz)) {}

  // Starts at rest at x: the first update after reset sees no step, hence no derivative kick.
  void reset(double x) noexcept {
    previous_ = x;
    state_ = 0.0;
  }
  // The value update() would return, without changing the state (lets a caller commit only when
  // every term of its step is finite).
  [[nodiscard]] double peek(double x, double dt_s) const noexcept {
    const double den = tau_s_ + dt_s;
    return (tau_s_ * state_ + (x - previous_)) / den;
  }
  void commit(double x, double value) noexcept {
    previous_ = x;
    state_ = value;
  }
  [[nodiscard]] double value() const noexcept { return state_; }

 private:
  double tau_s_;
  double previous_ = 0.0;
  double state_ = 0.0;
};

// H(s) = tau s / (tau s + 1), backward Euler:
//   h_k = tau / (tau + T) * (h_{k-1} + x_k - x_{k-1}),
// so a constant input decays geometrically to 0 with ratio tau / (tau + T) per step. Equal to
// tau * FilteredDerivative with the same cut-off.
class Highpass {
 public:
  explicit Highpass(double cutoff_Hz = 0.0) noexcept : tau_s_(time_constant_s(cutoff_Hz)) {}

  void reset(double x) noexcept {
    previous_ = x;
    state_ = 0.0;
  }
  [[nodiscard]] double peek(double x, double dt_s) const noexcept {
    return tau_s_ / (tau_s_ + dt_s) * (state_ + x - previous_);
  }
  void commit(double x, double value) noexcept {
    previous_ = x;
    state_ = value;
  }

 private:
  double tau_s_;
  double previous_ = 0.0;
  double state_ = 0.0;
};

}  // namespace rig::control
