#include "control/lsfi.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/output_limit.hpp"

namespace rig::control {

namespace {

// Reduced model right-hand side of F_p' (eq. 11) at (x, v, F_p) for a fixed input and sign.
double force_rate(const NlcModel& m, double x, double v, double fp, double u, double dir) {
  const double pl = fp / m.area_m2;
  return m.f_force(x, v, pl) + m.g_force(x, pl, dir) * u;
}

// Coefficients c_0..c_3 of prod (s - p_i) = s^4 + c_3 s^3 + c_2 s^2 + c_1 s + c_0.
Eigen::Vector4d characteristic(const std::array<std::complex<double>, 4>& poles) {
  std::array<std::complex<double>, 5> c{1.0, 0.0, 0.0, 0.0, 0.0};  // c[j]: coefficient of s^j
  std::size_t degree = 0;
  for (const auto& p : poles) {
    for (std::size_t j = degree + 1; j > 0; --j) c[j] = c[j - 1] - p * c[j];
    c[0] = -p * c[0];
    ++degree;
  }
  return {c[0].real(), c[1].real(), c[2].real(), c[3].real()};
}

void read_poles(config::Reader& r, LsfiParams& p) {
  using config::Range;
  std::vector<config::Reader> items = r.list("poles", 2, 4);
  std::size_t n = 0;
  for (auto& item : items) {
    const double re = item.number("re", Range::any());
    const double im = item.number("im", Range::non_negative(), 0.0);
    item.done();
    if (!(re < 0.0)) item.error("re", "a closed-loop pole must lie in the left half plane");
    const std::size_t count = im > 0.0 ? 2 : 1;
    if (n + count > p.poles.size()) {
      n += count;
      continue;
    }
    p.poles[n++] = {re, im};
    if (count == 2) p.poles[n++] = {re, -im};
  }
  if (!items.empty() && n != p.poles.size()) {
    r.error("poles", "need exactly 4 poles (an entry with im > 0 is a conjugate pair), got " +
                         std::to_string(n));
  }
}

}  // namespace

LsfiParams read_lsfi_params(config::Reader& r, const ChannelContext& channel) {
  using config::Range;
  LsfiParams p;
  p.integral_of = r.choice<LsfiIntegral>(
      "integral_of",
      {{"pressure_force", LsfiIntegral::pressure_force}, {"load_force", LsfiIntegral::load_force}},
      LsfiIntegral::pressure_force);
  p.operating_force_N = r.number("operating_force_N", Range::any(), 0.0);
  read_poles(r, p);
  p.output_limit_V = read_output_limit(r, channel);
  p.mass_kg = r.number("mass_kg", Range::positive());
  p.specimen_stiffness_N_per_m = r.number("specimen_stiffness_N_per_m", Range::positive());
  p.specimen_damping_Ns_per_m = r.number("specimen_damping_Ns_per_m", Range::non_negative(), 0.0);
  p.viscous_Ns_per_m = r.number("viscous_Ns_per_m", Range::non_negative(), 0.0);
  p.model = read_nlc_model(r);
  r.done();
  return p;
}

LsfiDesign design_lsfi(const LsfiParams& p) {
  LsfiDesign d;
  const NlcModel& m = p.model;
  const double f0 = p.operating_force_N;
  const double x0 = f0 / p.specimen_stiffness_N_per_m;
  const double pl0 = f0 / m.area_m2;
  // u_0 holds F_p against leakage; its sign picks g_F's branch (0: the mean of both).
  const double f_rest = m.f_force(x0, 0.0, pl0);
  double dir = f_rest < 0.0 ? 1.0 : (f_rest > 0.0 ? -1.0 : 0.0);
  const double g0 = m.g_force(x0, pl0, dir);
  if (!(g0 > 0.0)) return d;
  d.u0_V = -f_rest / g0;
  d.xi0 = {x0, 0.0, f0, 0.0};

  const double mass = p.mass_kg;
  const double c = p.specimen_damping_Ns_per_m + p.viscous_Ns_per_m;
  d.a(0, 1) = 1.0;
  d.a(1, 0) = -p.specimen_stiffness_N_per_m / mass;
  d.a(1, 1) = -c / mass;
  d.a(1, 2) = 1.0 / mass;
  // Central differences, steps small against the scales of the states (1 um, 1 mm/s, 1 N).
  const double hx = 1e-6, hv = 1e-3, hf = 1.0;
  const double u0 = d.u0_V;
  d.a(2, 0) =
      (force_rate(m, x0 + hx, 0.0, f0, u0, dir) - force_rate(m, x0 - hx, 0.0, f0, u0, dir)) /
      (2.0 * hx);
  d.a(2, 1) =
      (force_rate(m, x0, hv, f0, u0, dir) - force_rate(m, x0, -hv, f0, u0, dir)) / (2.0 * hv);
  d.a(2, 2) =
      (force_rate(m, x0, 0.0, f0 + hf, u0, dir) - force_rate(m, x0, 0.0, f0 - hf, u0, dir)) /
      (2.0 * hf);
  if (p.integral_of == LsfiIntegral::pressure_force) {
    d.a(3, 2) = 1.0;
  } else {
    d.a(3, 0) = p.specimen_stiffness_N_per_m;
    d.a(3, 1) = p.specimen_damping_Ns_per_m;
  }
  d.b(2) = g0;

  // Ackermann on the scaled system xi_s = T xi (states of order one: 0.1 mm, 10 mm/s, 1 kN, 1 N s;
  // unscaled, the controllability matrix spans ~1e25 and loses every digit).
  const Eigen::Vector4d scale{1e4, 1e2, 1e-3, 1.0};
  const Eigen::Matrix4d t = scale.asDiagonal();
  const Eigen::Matrix4d t_inv = scale.cwiseInverse().asDiagonal();
  const Eigen::Matrix4d as = t * d.a * t_inv;
  const Eigen::Vector4d bs = t * d.b;
  Eigen::Matrix4d wc;
  wc.col(0) = bs;
  for (int j = 1; j < 4; ++j) wc.col(j) = as * wc.col(j - 1);
  const Eigen::FullPivLU<Eigen::Matrix4d> lu(wc);
  if (!lu.isInvertible()) return d;
  const Eigen::Vector4d coef = characteristic(p.poles);
  const Eigen::Matrix4d as2 = as * as;
  const Eigen::Matrix4d phi = as2 * as2 + coef(3) * as2 * as + coef(2) * as2 + coef(1) * as +
                              coef(0) * Eigen::Matrix4d::Identity();
  // K_s = e_4^T W_c^{-1} phi(A_s): solve W_c^T y = e_4, then K_s = y^T phi.
  const Eigen::FullPivLU<Eigen::Matrix4d> lut(wc.transpose());
  const Eigen::Vector4d y = lut.solve(Eigen::Vector4d::UnitW());
  d.k = (y.transpose() * phi) * t;
  d.ok = d.k.allFinite();
  return d;
}

Lsfi::Lsfi(const LsfiParams& params) : p_(params), d_(design_lsfi(params)) {
  if (!d_.ok) throw std::invalid_argument("lsfi: the linearised model is not controllable");
}

void Lsfi::reset(const ChannelSample& y) noexcept {
  (void)y;
  integral_Ns_ = 0.0;
  internals_.fill(0.0);
}

StepStatus Lsfi::step(const StepInput& in, ChannelCommand& out) noexcept {
  const ChannelSample& y = in.y;
  const bool load = p_.integral_of == LsfiIntegral::load_force;
  const double fp = p_.model.area_m2 * y.load_pressure_Pa();
  const double force = load ? y.force_N : fp;
  const double e = force - in.r.target.value;
  const double dt = in.dt_s;
  const bool inputs_ok = std::isfinite(y.position_m) && std::isfinite(y.velocity_mps) &&
                         std::isfinite(fp) && std::isfinite(e) && std::isfinite(dt) && dt > 0.0 &&
                         y.valid(Signal::position) && y.valid(Signal::pressure_a) &&
                         y.valid(Signal::pressure_b) && (!load || y.valid(Signal::force));
  if (!inputs_ok) return StepStatus::error;

  const double z = integral_Ns_ + e * dt;
  const Eigen::Vector4d xi{y.position_m, y.velocity_mps, fp, z};
  const double unsaturated = d_.u0_V - d_.k.dot(xi - d_.xi0);
  const double valve_V = saturate(unsaturated, p_.output_limit_V);
  if (!std::isfinite(unsaturated)) return StepStatus::error;
  // Hold the integral while saturated and the new error would push further into the limit.
  const double push = -d_.k(3) * e;
  const bool winding = valve_V != unsaturated && push * unsaturated > 0.0;
  if (!winding) integral_Ns_ = z;
  internals_ = {force, e, integral_Ns_, unsaturated};
  out.valve_V = valve_V;
  return StepStatus::ok;
}

std::span<const std::string_view> Lsfi::internal_names() const noexcept {
  static constexpr std::array<std::string_view, kCount> kNames{"F_ctrl_N", "e_N", "z_Ns",
                                                               "unsaturated_V"};
  return kNames;
}

void Lsfi::internals(std::span<double> out) const noexcept {
  std::copy_n(internals_.begin(), std::min(out.size(), internals_.size()), out.begin());
}

std::unique_ptr<Controller> make_lsfi(config::Reader& r, const ChannelContext& channel) {
  const LsfiParams p = read_lsfi_params(r, channel);
  if (!r.ok()) return nullptr;
  const LsfiDesign d = design_lsfi(p);
  if (!d.ok) {
    r.error("poles", "no gains: the linearised model is not controllable at operating_force_N");
    return nullptr;
  }
  return std::make_unique<Lsfi>(p);
}

}  // namespace rig::control
