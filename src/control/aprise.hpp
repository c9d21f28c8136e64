#pragma once
// `type: aprise` — paper 001's adaptive repetitive controller with RISE feedback (section III,
// eqs. (13)-(18)) for the force loop of an electro-hydraulic load simulator.
//
//   controller:
//     type: aprise
//     k1: 1                     # 1/s, r = z1' + k1 z1 (13)
//     kr: 3.2e-4                # V/N, u_s1 = -kr z1
//     beta: 0.01                # V/s, RISE sign gain
//     period_s: 20.01           # T, the known period of the reference (phi's fundamental)
//     harmonics: 2              # m <= 8; psi has 1 + 2m entries
//     gamma_theta: [5e-15, 2e-10, 1e-2, 1e-5]
//     gamma_psi: [0, 1e-4, 1e-4, 1e-4, 1e-4]     # 1 + 2m entries
//     theta0: [0, 0, 0, 0]                        # initial estimates (the paper: all zero)
//     theta_min: [0, 0, 0, 0]
//     theta_max: [2e-6, 4e-5, 52, 0.01]
//     psi0: [...], psi_min: [...], psi_max: [...] # 1 + 2m entries each, V; default 0, -/+5
//     output_limit_V: 10
//
// Model (force_model_001.hpp): theta1 x1' = u - theta^T varphi(desired) - phi^T psi
// - theta2 z1 + Delta (11), with the Fourier regressor phi of period T (fourier_regressor.hpp).
// z1 = x1 - x1d (measured minus desired force, the paper's sign).
//
// Control (16), re-derived: with u = u_a + u_s,
//   u_a  = theta^^T varphi + phi^T psi^     (feed-forward from the desired trajectory only)
//   u_s1 = -kr z1,  u_s2 = -int_0^t (k1 kr z1 + beta sgn(z1)) dv
// (15) becomes theta1 r = theta~^T varphi + phi^T psi~ + Delta - k2 z1 + u_s (19 as printed has
// phi' where phi belongs), and u_s' = -kr r - beta sgn(z1): the RISE structure of (20).
//
// sgn (17). The printed sgn*(x) = {1 if x >= 0, 0 if x < 0} cannot be what u_s2 uses: a {0, 1}
// step integrates beta into u_s2 for as long as z1 >= 0 and never removes it, a ramp bias
// rather than the odd robust term the proof needs (Lemma 1 bounds r (Delta' - beta sgn z1)
// using |sgn| = 1 with the sign of z1). We use the standard sgn with sgn(0) = 0.
//
// Adaptation. (16) prints theta^' = -Gamma_theta varphi r, psi^' = -Gamma_psi phi r, but (18)'s
// psi line integrates -Gamma_psi phi' r, and the paper's remark that psi_1 never moves (Fig. 6)
// only holds with phi' (phi'_1 = 0). phi' is the right regressor for a RISE loop: the proof
// works with the differentiated error dynamics (20), theta1 r' = theta~^T varphi' + psi~^T phi'
// + ... - kr r - beta sgn(z1), so at the test frequencies (omega << kr / theta1)
// r ~ (theta~^T varphi' + psi~^T phi') / kr: r is in phase with the regressor's derivative, not
// with the regressor (the RISE integral removes one power of s). A gradient on phi r correlates
// signals 90 degrees apart and only rotates each (A_n, B_n) pair (on the 0.1 Hz scenario the
// estimates wandered and mean|e| was 7x larger); phi' r converges. So both vectors use the
// derivative regressors, as the RISE adaptive feed-forward of Patre et al. does:
//   theta^' = -Gamma_theta varphi' r,   psi^' = -Gamma_psi phi' r
// and, r holding the unmeasurable z1', we integrate by parts (w = varphi' or phi', known
// analytically with its derivative w'):
//   theta^(t) = theta^(0) - Gamma [w z1]_0^t + Gamma int_0^t (w' - k1 w) z1 dv              (18)
// which is (18)'s psi line exactly, and its theta line with varphi -> varphi'. (18) as printed
// drops the boundary term Gamma w(0) z1(0) (the estimate would jump at arming when z1(0) != 0);
// we keep it. For theta, w' = [x1d''', x1d'', yd''', yd^(4)]: r.target.d3, and yd^(4) as the
// backward difference of the analytic r.far_end.d3.
// The term -Gamma w z1 puts an instantaneous feedback -w^T Gamma w z1 into u_a (the
// max|...Gamma...| terms of k3 in Theorem 1, eq. (24)): with the paper's Gamma_theta2 = 2e-10
// it is 2e-10 x1d'^2 = 5e-4 V/N at 0.1 Hz and 0.2 V/N at 1 Hz, far above kr; the scenarios use
// 2e-12 (config/scenarios/paper001-0.1hz.yaml says why). For psi with equal rates per (A_n, B_n)
// pair the instantaneous term is -Gamma_psi phi^T phi' z1 = 0 (cos sin - sin cos); psi acts as
// resonant filters u_n = -Gamma_psi (n w)^2 / (s^2 + (n w)^2) r, r = (s + k1) z1, which above
// n w are an integral gain Gamma_psi sum_n (n w)^2 on z1: with the paper's 1e-4 and m = 2,
// 4.9e-5 V/(N s) at 0.314 rad/s, 1.2e-3 at 1.57 and 4.9e-3 at 3.14 rad/s, 4-15x the RISE
// integral's k1 kr. It is not the source of APRISE's error spikes at the force peaks near
// stall: those are the 3rd-7th harmonics of the square-root valve law, beyond m = 2 (the
// paper001 scenarios use m = 4 and give the evidence).
// Discretisation: trapezoidal rule for the integral, z1 and the regressors sampled each step.
//
// Projection of an integral-form law. The differential Proj cannot be applied (r is unknown).
// We keep S(t) = theta^(0) + Gamma w(0) z1(0) + Gamma int (w' - k1 w) z1 — the integrator —
// inside the box (conditional integration: it stops where it would leave), and use the
// projected estimate theta^ = clamp(S - Gamma w z1) in u_a. While the estimates
// are interior this is (18) exactly, so the paper's Lyapunov argument holds verbatim there;
// on a bound, clamping onto a box that contains theta never increases any |theta~_i|, so the
// terms theta~^T varphi stay bounded by the box size, but the cross term in V' is no longer
// cancelled exactly: the cost is that only boundedness, not asymptotic tracking, follows
// while a bound is active. Clamping S (not only the output) keeps the integrator from winding
// beyond the box under persistent error, so the estimate leaves a bound as soon as the error
// reverses. The RISE integral u_s2 is held within +/- output_limit_V for the same reason.

#include <array>
#include <memory>
#include <span>
#include <string_view>

#include "control/force_model_001.hpp"
#include "control/fourier_regressor.hpp"
#include "control/projection.hpp"
#include "rig/config.hpp"
#include "rig/control/controller.hpp"
#include "rig/control/factory.hpp"

namespace rig::control {

struct ApriseParams {
  double k1 = 1.0;     // 1/s
  double kr = 3.2e-4;  // V/N
  double beta = 0.01;  // V/s
  FourierRegressor fourier;
  Theta gamma_theta = Theta::Zero();
  FourierVector gamma_psi = FourierVector::Zero();
  Theta theta0 = Theta::Zero();
  FourierVector psi0 = FourierVector::Zero();
  Box<4> theta_box;
  Box<kFourierSize> psi_box;
  double output_limit_V = 10.0;
};

ApriseParams read_aprise_params(config::Reader& r, const ChannelContext& channel);

class Aprise final : public Controller {
 public:
  explicit Aprise(const ApriseParams& params) noexcept;

  [[nodiscard]] std::string_view type() const noexcept override { return "aprise"; }
  void reset(const ChannelSample& y) noexcept override;
  // Returns error (state untouched) when the force or the reference is unusable.
  [[nodiscard]] StepStatus step(const StepInput& in, ChannelCommand& out) noexcept override;
  [[nodiscard]] std::span<const std::string_view> internal_names() const noexcept override;
  void internals(std::span<double> out) const noexcept override;

  // The projected estimates the last step used.
  [[nodiscard]] const Theta& theta() const noexcept { return theta_; }
  [[nodiscard]] const FourierVector& psi() const noexcept { return psi_; }
  [[nodiscard]] double rise_integral_V() const noexcept { return rise_V_; }

 private:
  ApriseParams p_;
  bool first_ = true;
  Theta s_theta_;  // integrators S of (18), projected
  FourierVector s_psi_;
  Theta prev_theta_integrand_;  // (varphi' - k1 varphi) z1 at the previous step
  FourierVector prev_psi_integrand_;
  double prev_far_d3_ = 0.0;
  Theta theta_;
  FourierVector psi_;
  double rise_V_ = 0.0;  // int (k1 kr z1 + beta sgn z1), so u_s2 = -rise_V_
  std::array<double, kMaxInternals> internals_{};
};

std::unique_ptr<Controller> make_aprise(config::Reader& r, const ChannelContext& channel);

}  // namespace rig::control
