#pragma once
// One of paper 000's disturbance observers (sec. 3.1, eqs. (10)-(13)), for a state x whose model
// is x' = m + d with m known and d unknown and slowly varying:
//
//   d_hat' = (x' - m - d_hat) / lambda                                           (eq. 10)
//
// realised without differentiating x through the auxiliary state xi = d_hat - x / lambda:
//
//   xi' = -(xi + x / lambda + m) / lambda,   d_hat = xi + x / lambda            (eqs. 11-13)
//
// so that d_tilde' = -d_tilde / lambda for constant d (eq. 51): the estimate converges with
// time constant lambda. DO1 has x = x2, m = g2 x3 + f2; DO2 has x = x3, m = g3 Q_L + f3.
//
// Discretisation. lambda1 = 1 ms equals the loop period, where forward Euler (xi += T xi') is
// deadbeat and anything faster unstable. xi' = (v - xi) / lambda with v = -(x / lambda + m) is
// a first-order lag, integrated exactly for v linear between samples (ramp-invariant):
//
//   xi_k = phi xi_{k-1} + (1 - phi) v_{k-1} + (1 - (lambda/T)(1 - phi)) (v_k - v_{k-1}),
//   phi  = exp(-T / lambda),
//
// stable for every lambda > 0 and exact when x and m are ramps over the period; the caller puts
// the input held over the period (the applied Q_L) in both m_{k-1} and m_k.

#include <cmath>

namespace rig::control {

class DisturbanceObserver {
 public:
  explicit DisturbanceObserver(double lambda_s) noexcept : lambda_(lambda_s) {}

  // RT. d_hat = 0 at the measured state x (the observer's own start, xi = -x / lambda).
  void reset(double x) noexcept { xi_ = -x / lambda_; }

  // RT. xi at the new sample from the state and model rate at the previous sample (x0, m0) and
  // at this one (x1, m1), T seconds apart. Does not change the observer (see commit()).
  [[nodiscard]] double peek(double x0, double m0, double x1, double m1, double T) noexcept {
    if (T != period_) {
      period_ = T;
      phi_ = std::exp(-T / lambda_);
      ramp_ = 1.0 - (lambda_ / T) * (1.0 - phi_);
    }
    const double v0 = -(x0 / lambda_ + m0);
    const double v1 = -(x1 / lambda_ + m1);
    return phi_ * xi_ + (1.0 - phi_) * v0 + ramp_ * (v1 - v0);
  }
  void commit(double xi) noexcept { xi_ = xi; }

  // RT. The estimate d_hat at state x for the auxiliary state xi (eq. 12 / 13).
  [[nodiscard]] double estimate(double xi, double x) const noexcept { return xi + x / lambda_; }
  [[nodiscard]] double xi() const noexcept { return xi_; }
  [[nodiscard]] double lambda_s() const noexcept { return lambda_; }

 private:
  double lambda_;
  double xi_ = 0.0;
  double period_ = 0.0;
  double phi_ = 0.0;
  double ramp_ = 0.0;
};

}  // namespace rig::control
