// Critically damped (by default) second-order state-variable filter, discretised exactly.
//
// Continuous model, state s = [x_f, v]:  s' = A s + B x,  A = [0 1; -w^2 -2 zeta w],  B = [0; w^2],
// w = 2 pi cutoff_Hz. cutoff_Hz is the natural frequency, as paper 004 (Section 4: "low-pass
// filtered with a cut-off frequency of 30 Hz before differentiating the signal to obtain the
// piston velocity") names its filter; for zeta = 1 the -3 dB point of x_f is at 0.644 w.
//
// Matrix exponential in closed form: with mu = -zeta w and N = A - mu I, Cayley-Hamilton gives
// N^2 = q I, q = (zeta^2 - 1) w^2, so e^{A T} = e^{mu T} (c(T) I + s(T) N) with
//   q > 0: c = cosh(r T), s = sinh(r T) / r,  r = sqrt(q)      (over-damped)
//   q = 0: c = 1,         s = T                                (critically damped)
//   q < 0: c = cos(r T),  s = sin(r T) / r,   r = sqrt(-q)     (under-damped)
// The input held constant over a sample (ZOH) moves the state towards the equilibrium [x, 0],
// so s_{k+1} = Phi s_k + (I - Phi) [1; 0] x_k: B_d = (1 - Phi11, -Phi21). DC gain is therefore
// exactly 1 and the discrete poles e^{lambda T} lie inside the unit circle for every w > 0.
//
// Lag (zeta = 1, 30 Hz, continuous part): H(jW) = 1 / (1 + j W/w)^2, so the phase is
// -2 atan(W/w) and |H| = 1 / (1 + (W/w)^2):
//   1 Hz:  -3.82 deg, |H| = 0.9989 (about 10.6 ms, the low-frequency group delay 2 zeta / w)
//   10 Hz: -36.9 deg, |H| = 0.900  (10.2 ms)
// Ramp correction. Sampled at the hold instants, the state-variable derivative of a staircase
// reads low: for x_k = c k T the steady state of s_{k+1} = Phi s_k + B_d x_k gives
// v = c g with g = -T Phi21 / det(I - Phi) = 1 - (w T)^2 / 12 + ... (0.3 % at 30 Hz, 1 kHz).
// The stored velocity is therefore v / g (a similarity transform diag(1, 1/g) of the state:
// same poles, same x_f, DC gain of x_f still 1), so the velocity of a ramp is exactly its slope.
// The derivative output is s H(s) x, so the velocity estimate lags the true velocity by the same
// angle. value()/derivative() after update(x_k) are the state at the end of the hold interval,
// which leads the continuous filter by half a sample (0.18 deg at 1 Hz, 1 kHz).

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "rig/estimate.hpp"

namespace rig::estimate {

void DerivativeFilter::configure(const FilterConfig& cfg, double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("derivative filter: sample time must be > 0");
  }
  if (!(cfg.cutoff_Hz > 0.0) || !(cfg.cutoff_Hz < 0.5 / dt_s)) {
    throw std::invalid_argument("derivative filter: cutoff_Hz must be in (0, Nyquist = " +
                                std::to_string(0.5 / dt_s) + " Hz)");
  }
  if (!(cfg.damping > 0.0) || !std::isfinite(cfg.damping)) {
    throw std::invalid_argument("derivative filter: damping must be > 0");
  }
  const double w = 2.0 * std::numbers::pi * cfg.cutoff_Hz;
  const double zeta = cfg.damping;
  const double mu = -zeta * w;
  const double q = (zeta * zeta - 1.0) * w * w;
  double c = 1.0;
  double s = dt_s;
  // A relative threshold keeps zeta = 1 +- rounding on the exact critically damped branch.
  if (q > 1e-12 * w * w) {
    const double r = std::sqrt(q);
    c = std::cosh(r * dt_s);
    s = std::sinh(r * dt_s) / r;
  } else if (q < -1e-12 * w * w) {
    const double r = std::sqrt(-q);
    c = std::cos(r * dt_s);
    s = std::sin(r * dt_s) / r;
  }
  const double e = std::exp(mu * dt_s);
  // N = [-mu 1; -w^2 -2 zeta w - mu] = [zeta w, 1; -w^2, -zeta w].
  a11_ = e * (c + s * zeta * w);
  a12_ = e * s;
  a21_ = e * s * (-w * w);
  a22_ = e * (c - s * zeta * w);
  b1_ = 1.0 - a11_;
  b2_ = -a21_;
  const double g = -dt_s * a21_ / ((1.0 - a11_) * (1.0 - a22_) - a12_ * a21_);
  a12_ *= g;
  a21_ /= g;
  b2_ /= g;
  x_ = 0.0;
  v_ = 0.0;
}

void DerivativeFilter::reset(double x) noexcept {
  x_ = x;
  v_ = 0.0;
}

void DerivativeFilter::update(double x) noexcept {
  const double x_next = a11_ * x_ + a12_ * v_ + b1_ * x;
  const double v_next = a21_ * x_ + a22_ * v_ + b2_ * x;
  x_ = x_next;
  v_ = v_next;
}

}  // namespace rig::estimate
