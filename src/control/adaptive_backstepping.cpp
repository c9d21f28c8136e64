#include "control/adaptive_backstepping.hpp"

#include <algorithm>
#include <cmath>

#include "control/output_limit.hpp"

namespace rig::control {

AbModel read_ab_model(config::Reader& r) {
  using config::Range;
  AbModel m;
  m.area_a_m2 = r.number("area_a_m2", Range::positive());
  m.area_b_m2 = r.number("area_b_m2", Range::positive());
  m.volume_a_m3 = r.number("volume_a_m3", Range::positive());
  m.volume_b_m3 = r.number("volume_b_m3", Range::positive());
  m.bulk_modulus_Pa = r.number("bulk_modulus_Pa", Range::positive());
  m.mass_kg = r.number("mass_kg", Range::positive(), 50.0);
  m.leakage_m3_per_s_Pa = r.number("leakage_m3_per_s_Pa", Range::non_negative());
  m.displacement_m3_per_rad = r.number("displacement_m3_per_rad", Range::positive());
  m.check_flow_a_m3ps = r.number("check_flow_a_m3ps", Range::any(), 0.0);
  m.check_flow_b_m3ps = r.number("check_flow_b_m3ps", Range::any(), 0.0);
  // A_R >= A_H would make k_A >= 1 and a7 = beta A_R (A_H - A_R) <= 0: not a single-rod
  // cylinder with the rod in chamber R (eq. (1)); a symmetric cylinder (A_R = A_H) is allowed.
  if (m.area_b_m2 > m.area_a_m2) r.error("area_b_m2", "must not exceed area_a_m2 (A_R <= A_H)");
  r.done();
  return m;
}

AdaptiveBacksteppingConfig read_adaptive_backstepping_config(config::Reader& r,
                                                             const ChannelContext& channel) {
  using config::Range;
  AdaptiveBacksteppingConfig c;
  if (channel.controlled != ControlledVariable::position) {
    r.error("type",
            "adaptive_backstepping is a position controller; the channel is "
            "force-controlled");
  }
  AbGains& k = c.gains;
  k.k1 = r.number("k1", Range::positive(), k.k1);
  k.k3 = r.number("k3", Range::positive(), k.k3);
  k.k4 = r.number("k4", Range::non_negative(), k.k4);
  k.H = r.number("H_mps2", Range::non_negative(), k.H);
  k.delta = r.number("delta_mps", Range::positive(), k.delta);
  k.sign_shape = r.choice<SignShape>(
      "sign_smoothing",
      {{"sign", SignShape::sign}, {"sat", SignShape::sat}, {"tanh", SignShape::tanh}},
      SignShape::sat);
  k.sign_width = r.number("sign_width_mps2", Range::positive(), k.sign_width);
  const auto tg = r.numbers("Tg", Range::non_negative(), 3, 3, std::vector<double>{1, 1e-2, 0});
  if (tg.size() == 3) k.Tg << tg[0], tg[1], tg[2];
  k.Th1 = r.number("Th1", Range::non_negative(), k.Th1);
  const auto th2 =
      r.numbers("Th2", Range::non_negative(), 5, 5, std::vector<double>{0, 10, 1e-3, 1e-4, 1e-3});
  if (th2.size() == 5) k.Th2 << th2[0], th2[1], th2[2], th2[3], th2[4];
  c.projection_fraction =
      r.number("projection_fraction", Range::open_closed(0.0, 1.0), c.projection_fraction);
  c.load = r.choice<LoadCompensation>(
      "load_compensation",
      {{"none", LoadCompensation::none}, {"measured_force", LoadCompensation::measured_force}},
      LoadCompensation::none);
  {
    config::Reader model = r.child("model");
    c.model = read_ab_model(model);
  }
  if (channel.actuator != Actuator::drive) {
    // The registry refuses this before the builder runs; a direct caller still gets a message.
    r.error("type", "adaptive_backstepping commands a pump drive speed; the channel has a valve");
  }
  c.output_limit_radps = read_output_limit(r, channel);
  r.done();
  return c;
}

AbBounds AdaptiveBacksteppingConfig::bounds() const noexcept {
  const AbEstimates nominal = model.nominal_estimates();
  AbBounds b;
  b.g_min(0) = projection_fraction * nominal.g(0);
  b.g_min(2) = projection_fraction * nominal.g(2);
  b.h1_min = projection_fraction * nominal.h1;
  return b;
}

AdaptiveBackstepping::AdaptiveBackstepping(const AdaptiveBacksteppingConfig& config)
    : c_(config), bounds_(config.bounds()), est_(config.model.nominal_estimates()) {}

void AdaptiveBackstepping::reset(const ChannelSample& y) noexcept {
  (void)y;
  est_ = c_.model.nominal_estimates();
  internals_.fill(0.0);
}

StepStatus AdaptiveBackstepping::step(const StepInput& in, ChannelCommand& out) noexcept {
  const ChannelSample& y = in.y;
  const Derivatives& r = in.r.target;
  const bool compensate = c_.load == LoadCompensation::measured_force;
  const double d_hat = compensate ? -y.force_N / c_.model.mass_kg : 0.0;
  const bool finite = std::isfinite(y.position_m) && std::isfinite(y.velocity_mps) &&
                      std::isfinite(y.pressure_a_Pa) && std::isfinite(y.pressure_b_Pa) &&
                      std::isfinite(r.value) && std::isfinite(r.d1) && std::isfinite(r.d2) &&
                      std::isfinite(r.d3) && std::isfinite(d_hat);
  const bool valid = y.valid(Signal::position) && y.valid(Signal::pressure_a) &&
                     y.valid(Signal::pressure_b) && (!compensate || y.valid(Signal::force));
  if (!finite || !valid || !(in.dt_s > 0.0)) return StepStatus::error;

  const AbLawInput law_in{y.position_m, y.velocity_mps, y.pressure_a_Pa, y.pressure_b_Pa, r, d_hat};
  const AbLawTerms t = adaptive_backstepping_law(c_.model, c_.gains, est_, law_in);
  const double omega = saturate(t.omega_radps, c_.output_limit_radps);
  const AbEstimates next =
      adapt(est_, adaptation_rates(c_.model, c_.gains, t, omega), in.dt_s, bounds_);
  if (!std::isfinite(t.omega_radps) || !std::isfinite(omega) || !next.g.allFinite() ||
      !std::isfinite(next.h1) || !next.h2.allFinite()) {
    return StepStatus::error;
  }

  est_ = next;
  internals_ = {t.z1,    t.z2,      t.z34,     t.omega1, t.omega2,   t.omega_radps,
                t.g_hat, est_.g(0), est_.g(1), est_.h1,  est_.h2(1), est_.h2(4)};
  out.drive_speed_radps = omega;
  return StepStatus::ok;
}

std::span<const std::string_view> AdaptiveBackstepping::internal_names() const noexcept {
  static constexpr std::array<std::string_view, kCount> kNames{
      "z1_m",  "z2_mps", "z34_mps2", "omega1", "omega2", "omega_unsat_radps",
      "g_hat", "a_g1",   "a_g2",     "a_h1",   "a_h2_v", "a_h2_c"};
  return kNames;
}

void AdaptiveBackstepping::internals(std::span<double> out) const noexcept {
  std::copy_n(internals_.begin(), std::min(out.size(), internals_.size()), out.begin());
}

std::unique_ptr<Controller> make_adaptive_backstepping(config::Reader& r,
                                                       const ChannelContext& channel) {
  return std::make_unique<AdaptiveBackstepping>(read_adaptive_backstepping_config(r, channel));
}

}  // namespace rig::control
