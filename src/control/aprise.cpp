#include "control/aprise.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "control/output_limit.hpp"

namespace rig::control {

namespace {

// A list of 1 + 2m numbers under `key` into a FourierVector (zeros above 1 + 2m).
FourierVector read_fourier(config::Reader& r, std::string_view key, config::Range range, int size,
                           double fallback) {
  const auto n = static_cast<std::size_t>(size);
  const std::vector<double> v = r.numbers(key, range, n, n, std::vector<double>(n, fallback));
  FourierVector out = FourierVector::Zero();
  for (std::size_t i = 0; i < std::min(n, v.size()); ++i) out(static_cast<int>(i)) = v[i];
  return out;
}

template <int N>
void check_box(config::Reader& r, std::string_view key, const Box<N>& box,
               const Eigen::Matrix<double, N, 1>& start, int size) {
  for (int i = 0; i < size; ++i) {
    if (box.lo(i) > box.hi(i)) r.error(key, "lower bound above upper bound");
    if (start(i) < box.lo(i) || start(i) > box.hi(i)) {
      r.error(key, "initial estimate outside [min, max] (assumption 3)");
      return;
    }
  }
}

}  // namespace

ApriseParams read_aprise_params(config::Reader& r, const ChannelContext& channel) {
  using config::Range;
  ApriseParams p;
  p.k1 = r.number("k1", Range::positive(), 1.0);
  p.kr = r.number("kr", Range::positive(), 3.2e-4);
  p.beta = r.number("beta", Range::non_negative(), 0.01);
  const double period = r.number("period_s", Range::positive());
  p.fourier.omega_radps = 2.0 * std::numbers::pi / period;
  p.fourier.harmonics = static_cast<int>(r.integer("harmonics", 0, kMaxHarmonics, 2));
  const int size = 1 + 2 * p.fourier.harmonics;
  p.gamma_theta = read_theta(r, "gamma_theta", Range::non_negative(), Theta::Zero());
  p.gamma_psi = read_fourier(r, "gamma_psi", Range::non_negative(), size, 0.0);
  p.theta0 = read_theta(r, "theta0", Range::any(), Theta::Zero());
  p.theta_box.lo = read_theta(r, "theta_min", Range::any(), Theta::Zero());
  p.theta_box.hi = read_theta(r, "theta_max", Range::any(), Theta(2e-6, 4e-5, 52.0, 0.01));
  p.psi0 = read_fourier(r, "psi0", Range::any(), size, 0.0);
  p.psi_box.lo = read_fourier(r, "psi_min", Range::any(), size, -5.0);
  p.psi_box.hi = read_fourier(r, "psi_max", Range::any(), size, 5.0);
  p.output_limit_V = read_output_limit(r, channel);
  check_box(r, "theta0", p.theta_box, p.theta0, 4);
  check_box(r, "psi0", p.psi_box, p.psi0, size);
  r.done();
  return p;
}

Aprise::Aprise(const ApriseParams& params) noexcept : p_(params) {
  reset(ChannelSample{});
}

void Aprise::reset(const ChannelSample& y) noexcept {
  (void)y;
  first_ = true;
  s_theta_ = p_.theta0;
  s_psi_ = p_.psi0;
  prev_theta_integrand_.setZero();
  prev_psi_integrand_.setZero();
  theta_ = p_.theta0;
  psi_ = p_.psi0;
  rise_V_ = 0.0;
  prev_far_d3_ = 0.0;
  internals_.fill(0.0);
}

StepStatus Aprise::step(const StepInput& in, ChannelCommand& out) noexcept {
  const ChannelReference& r = in.r;
  const double force = in.y.force_N;
  if (!in.y.valid(Signal::force) || !std::isfinite(force) || !std::isfinite(r.target.value) ||
      !std::isfinite(r.target.d1) || !std::isfinite(r.target.d2) || !std::isfinite(r.target.d3) ||
      !std::isfinite(r.far_end.d1) || !std::isfinite(r.far_end.d2) ||
      !std::isfinite(r.far_end.d3)) {
    return StepStatus::error;
  }
  const double z1 = force - r.target.value;
  const Theta reg = varphi(r);
  FourierVector phi;
  FourierVector phi_dot;
  FourierVector phi_ddot;
  p_.fourier.evaluate(in.t_s, phi, phi_dot, phi_ddot);
  // The adaptation regressors w = varphi', phi' and their derivatives (see header). The fourth
  // derivative of y_d is the backward difference of the analytic y_d''' (noise-free); 0 on the
  // first step.
  const Theta w_theta = varphi_dot(r);
  const double y4 = first_ ? 0.0 : (r.far_end.d3 - prev_far_d3_) / in.dt_s;
  const Theta dw_theta(r.target.d3, r.target.d2, r.far_end.d3, y4);

  // Eq. (18): integrand (w' - k1 w) z1, trapezoidal; S projected (see header).
  const Theta theta_integrand = (dw_theta - p_.k1 * w_theta) * z1;
  const FourierVector psi_integrand = (phi_ddot - p_.k1 * phi_dot) * z1;
  Theta s_theta;
  FourierVector s_psi;
  if (first_) {
    // The boundary term Gamma w(0) z1(0) makes theta^(0) the configured start.
    s_theta = p_.theta0 + p_.gamma_theta.cwiseProduct(w_theta) * z1;
    s_psi = p_.psi0 + p_.gamma_psi.cwiseProduct(phi_dot) * z1;
  } else {
    const double half_dt = 0.5 * in.dt_s;
    s_theta =
        s_theta_ + p_.gamma_theta.cwiseProduct(theta_integrand + prev_theta_integrand_) * half_dt;
    s_psi = s_psi_ + p_.gamma_psi.cwiseProduct(psi_integrand + prev_psi_integrand_) * half_dt;
  }
  s_theta = p_.theta_box.clamp(s_theta);
  s_psi = p_.psi_box.clamp(s_psi);
  const Theta theta = p_.theta_box.clamp(s_theta - p_.gamma_theta.cwiseProduct(w_theta) * z1);
  const FourierVector psi = p_.psi_box.clamp(s_psi - p_.gamma_psi.cwiseProduct(phi_dot) * z1);

  // Eq. (16).
  const double u_a = theta.dot(reg) + psi.dot(phi);
  const double u_s1 = -p_.kr * z1;
  const double rise = std::clamp(rise_V_ + in.dt_s * (p_.k1 * p_.kr * z1 + p_.beta * sgn(z1)),
                                 -p_.output_limit_V, p_.output_limit_V);
  const double u = saturate(u_a + u_s1 - rise, p_.output_limit_V);
  if (!std::isfinite(u) || !theta.allFinite() || !psi.allFinite()) return StepStatus::error;

  first_ = false;
  s_theta_ = s_theta;
  s_psi_ = s_psi;
  prev_theta_integrand_ = theta_integrand;
  prev_psi_integrand_ = psi_integrand;
  prev_far_d3_ = r.far_end.d3;
  theta_ = theta;
  psi_ = psi;
  rise_V_ = rise;
  internals_ = {z1,       u_a,    u_s1 - rise, theta(0), theta(1), theta(2),
                theta(3), psi(0), psi(1),      psi(2),   psi(3),   psi(4)};
  out.valve_V = u;
  return StepStatus::ok;
}

std::span<const std::string_view> Aprise::internal_names() const noexcept {
  static constexpr std::array<std::string_view, kMaxInternals> kNames{
      "z1_N",   "ua_V",   "us_V",   "theta1", "theta2", "theta3",
      "theta4", "psi1_V", "psi2_V", "psi3_V", "psi4_V", "psi5_V"};
  return kNames;
}

void Aprise::internals(std::span<double> out) const noexcept {
  std::copy_n(internals_.begin(), std::min(out.size(), internals_.size()), out.begin());
}

std::unique_ptr<Controller> make_aprise(config::Reader& r, const ChannelContext& channel) {
  return std::make_unique<Aprise>(read_aprise_params(r, channel));
}

}  // namespace rig::control
