#include "control/tvcrc.hpp"

#include <algorithm>
#include <cmath>

#include "control/output_limit.hpp"

namespace rig::control {

TvcrcModel read_tvcrc_model(config::Reader& r) {
  using config::Range;
  TvcrcModel m;
  m.area_m2 = r.number("area_m2", Range::positive());
  m.total_volume_m3 = r.number("total_volume_m3", Range::positive());
  m.bulk_modulus_Pa = r.number("bulk_modulus_Pa", Range::positive());
  m.leakage_m3_per_s_Pa = r.number("leakage_m3_per_s_Pa", Range::non_negative(), 0.0);
  m.mass_kg = r.number("mass_kg", Range::positive());
  m.viscous_Ns_per_m = r.number("viscous_Ns_per_m", Range::non_negative());
  m.sensor_stiffness_N_per_m = r.number("sensor_stiffness_N_per_m", Range::positive());
  r.done();
  return m;
}

TvcrcConfig read_tvcrc_config(config::Reader& r, const ChannelContext& channel) {
  using config::Range;
  TvcrcConfig c;
  if (channel.controlled != ControlledVariable::force) {
    r.error("type", "tvcrc is a force controller; the channel is position-controlled");
  }
  c.gains.kappa1 = r.number("kappa1", Range::positive(), c.gains.kappa1);
  c.gains.kappa2 = r.number("kappa2", Range::positive(), c.gains.kappa2);
  c.gains.kappa3 = r.number("kappa3", Range::positive(), c.gains.kappa3);
  c.lambda1_s = r.number("lambda1", Range::positive(), c.lambda1_s);
  c.lambda2_s = r.number("lambda2", Range::positive(), c.lambda2_s);
  c.disturbance_observers = r.boolean("disturbance_observers", true);
  {
    config::Reader model = r.child("model");
    c.model = read_tvcrc_model(model);
  }
  {
    config::Reader valve = r.child("valve");
    c.valve = read_valve_model(valve);
  }
  if (auto barrier = r.optional_child("barrier")) c.barrier = read_barrier_bound(*barrier);
  c.output_limit_V = read_output_limit(r, channel);
  r.done();
  return c;
}

Tvcrc::Tvcrc(const TvcrcConfig& config)
    : c_(config), do1_(config.lambda1_s), do2_(config.lambda2_s) {}

double Tvcrc::velocity_model(const State& s) const noexcept {
  const TvcrcModel& m = c_.model;
  return m.g2() * s.x3 - (m.viscous_Ns_per_m * s.x2 + s.x1) / m.mass_kg;
}

double Tvcrc::pressure_model(const State& s, double q) const noexcept {
  const TvcrcModel& m = c_.model;
  return m.g3() * (q - m.area_m2 * s.x2 - m.leakage_m3_per_s_Pa * s.x3);
}

void Tvcrc::reset(const ChannelSample& y) noexcept {
  const State s{y.force_N, y.velocity_mps, y.load_pressure_Pa()};
  prev_ = s;
  do1_.reset(s.x2);
  do2_.reset(s.x3);
  q_applied_prev_ = 0.0;
  d1_hat_ = 0.0;
  d2_hat_ = 0.0;
  violated_ = false;
  internals_.fill(0.0);
  // A non-finite measurement at arm time cannot seed the observers; the first good step does.
  primed_ = std::isfinite(s.x1) && std::isfinite(s.x2) && std::isfinite(s.x3);
}

StepStatus Tvcrc::step(const StepInput& in, ChannelCommand& out) noexcept {
  const ChannelSample& y = in.y;
  const State s{y.force_N, y.velocity_mps, y.load_pressure_Pa()};
  const double dt = in.dt_s;
  const Derivatives& yd = in.r.target;
  const Derivatives& far = in.r.far_end;
  const bool finite = std::isfinite(s.x1) && std::isfinite(s.x2) && std::isfinite(s.x3) &&
                      std::isfinite(yd.value) && std::isfinite(yd.d1) && std::isfinite(yd.d2) &&
                      std::isfinite(yd.d3) && std::isfinite(far.d1) && std::isfinite(far.d2) &&
                      std::isfinite(far.d3) && std::isfinite(in.t_s);
  const bool valid = y.valid(Signal::force) && y.valid(Signal::position) &&
                     y.valid(Signal::pressure_a) && y.valid(Signal::pressure_b);
  if (!finite || !valid || !(dt > 0.0)) return StepStatus::error;

  if (!primed_) {
    prev_ = s;
    do1_.reset(s.x2);
    do2_.reset(s.x3);
    q_applied_prev_ = 0.0;
    primed_ = true;
  }

  // DOs over the last period (eqs. 12-13); Q_L was held at the applied value meanwhile.
  double xi1 = do1_.xi();
  double xi2 = do2_.xi();
  double d1_hat = 0.0;
  double d2_hat = 0.0;
  if (c_.disturbance_observers) {
    xi1 = do1_.peek(prev_.x2, velocity_model(prev_), s.x2, velocity_model(s), dt);
    xi2 = do2_.peek(prev_.x3, pressure_model(prev_, q_applied_prev_), s.x3,
                    pressure_model(s, q_applied_prev_), dt);
    d1_hat = do1_.estimate(xi1, s.x2);
    d2_hat = do2_.estimate(xi2, s.x3);
  }

  const Derivatives kb = c_.barrier.at(in.t_s, yd);
  const TvcrcLawInput law_in{s.x1, s.x2, s.x3, yd, far, kb, d1_hat, d2_hat};
  const TvcrcLawTerms t = tvcrc_law(c_.model, c_.gains, law_in);
  const double valve_V = c_.valve.command_for_load_flow(t.load_flow_m3ps, s.x3, c_.output_limit_V);
  const double q_applied = c_.valve.load_flow(valve_V, s.x3);
  if (!std::isfinite(t.load_flow_m3ps) || !std::isfinite(valve_V) || !std::isfinite(xi1) ||
      !std::isfinite(xi2)) {
    return StepStatus::error;
  }

  if (c_.disturbance_observers) {
    do1_.commit(xi1);
    do2_.commit(xi2);
  }
  prev_ = s;
  q_applied_prev_ = q_applied;
  d1_hat_ = d1_hat;
  d2_hat_ = d2_hat;
  violated_ = violated_ || t.at_barrier;
  internals_ = {t.z1,
                kb.value,
                t.xi,
                t.alpha1,
                t.z2,
                t.alpha2,
                t.z3,
                c_.model.mass_kg * d1_hat,
                d2_hat,
                t.load_flow_m3ps,
                violated_ ? 1.0 : 0.0};
  out.valve_V = valve_V;
  return StepStatus::ok;
}

std::span<const std::string_view> Tvcrc::internal_names() const noexcept {
  static constexpr std::array<std::string_view, kCount> kNames{"z1_N",
                                                               "kb_N",
                                                               "z1_over_kb",
                                                               "alpha1_mps",
                                                               "z2_mps",
                                                               "alpha2_Pa",
                                                               "z3_Pa",
                                                               "d1_hat_N",
                                                               "d2_hat_Paps",
                                                               "load_flow_m3ps",
                                                               "constraint_violated"};
  return kNames;
}

void Tvcrc::internals(std::span<double> out) const noexcept {
  std::copy_n(internals_.begin(), std::min(out.size(), internals_.size()), out.begin());
}

std::unique_ptr<Controller> make_tvcrc(config::Reader& r, const ChannelContext& channel) {
  return std::make_unique<Tvcrc>(read_tvcrc_config(r, channel));
}

}  // namespace rig::control
