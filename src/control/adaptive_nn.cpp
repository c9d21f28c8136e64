#include "control/adaptive_nn.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "control/output_limit.hpp"

namespace rig::control {
namespace {

AdaptiveNnModel read_model(config::Reader& r, double force_unit_N) {
  using config::Range;
  AdaptiveNnModel m;
  m.force_unit_N = force_unit_N;
  m.area_a_m2 = r.number("area_a_m2", Range::positive());
  m.area_b_m2 = r.number("area_b_m2", Range::positive());
  m.volume_a_m3 = r.number("volume_a_m3", Range::positive());
  m.volume_b_m3 = r.number("volume_b_m3", Range::positive());
  m.bulk_modulus_Pa = r.number("bulk_modulus_Pa", Range::positive());
  m.leakage_m3_per_s_Pa = r.number("leakage_m3_per_s_Pa", Range::non_negative(), 0.0);
  // kg = N s^2/m, so kN s^2/m = kg / force_unit_N; likewise for the damping and stiffness.
  m.mass = r.number("mass_kg", Range::positive()) / force_unit_N;
  m.viscous = r.number("viscous_Ns_per_m", Range::non_negative()) / force_unit_N;
  m.stiffness = r.number("stiffness_N_per_m", Range::positive()) / force_unit_N;
  m.coulomb = r.number("coulomb_N", Range::non_negative(), 0.0) / force_unit_N;
  m.smoothing_mps = r.number("smoothing_velocity_mps", Range::positive(), 1e-3);
  r.done();
  return m;
}

template <int In>
void read_layer(config::Reader& r, std::string_view w_key, std::string_view v_key,
                NnLayer<In, 1>& layer) {
  layer.w(0) = r.number(w_key, config::Range::any());
  const auto v = r.numbers(v_key, config::Range::any(), In, In);
  for (std::size_t i = 0; i < v.size() && i < static_cast<std::size_t>(In); ++i) {
    layer.v(static_cast<Eigen::Index>(i), 0) = v[i];
  }
}

}  // namespace

AdaptiveNnConfig read_adaptive_nn_config(config::Reader& r, const ChannelContext& channel) {
  using config::Range;
  AdaptiveNnConfig c;
  if (channel.controlled != ControlledVariable::force) {
    r.error("type", "adaptive_nn is a force controller; the channel is position-controlled");
  }
  const double force_unit_N = r.number("force_unit_N", Range::positive(), 1000.0);
  const double pressure_unit_Pa = r.number("pressure_unit_Pa", Range::positive(), 1e6);
  const double coupling = r.number("coupling", Range::closed(0.0, 1.0), 1.0);
  const auto k = r.numbers("k", Range::positive(), 3, 3);
  const auto o = r.numbers("o", Range::non_negative(), 3, 3);
  const auto gamma = r.numbers("gamma", Range::non_negative(), 3, 3);
  const auto a = r.numbers("a", Range::positive(), 3, 3);
  const double f_gain = r.number("f_gain", Range::non_negative());
  const double gamma_gain = r.number("gamma_gain", Range::non_negative());
  // Forward Euler of W' = -F o W decays monotonically only while F o dt < 1.
  for (std::size_t i = 0; i < 3 && i < o.size() && i < gamma.size(); ++i) {
    if (f_gain * o[i] * channel.period_s >= 1.0 ||
        gamma_gain * gamma[i] * channel.period_s >= 1.0) {
      r.error("f_gain", "f_gain * o_i and gamma_gain * gamma_i must stay below 1 / period_s");
    }
  }
  for (std::size_t i = 0; i < 3; ++i) {
    AdaptiveNnStepGains& g = c.gains[i];
    if (i < k.size()) g.k = k[i];
    if (i < o.size()) g.o = o[i];
    if (i < gamma.size()) g.gamma = gamma[i];
    if (i < a.size()) g.a = a[i];
    g.f_gain = f_gain;
    g.gamma_gain = gamma_gain;
  }
  {
    config::Reader w = r.child("initial_weights");
    read_layer(w, "w1", "v1", c.initial.nn1);
    read_layer(w, "w2", "v2", c.initial.nn2);
    read_layer(w, "w3", "v3", c.initial.nn3);
    w.done();
  }
  {
    config::Reader b = r.child("bounds");
    constexpr std::array<std::string_view, 3> kKeys{"kb1", "kb2", "kb3"};
    for (std::size_t i = 0; i < kKeys.size(); ++i) {
      config::Reader bi = b.child(kKeys[i]);
      c.bounds[i] = read_symmetric_bound(bi);
    }
    b.done();
  }
  {
    config::Reader model = r.child("model");
    c.model = read_model(model, force_unit_N);
    c.model.pressure_unit_Pa = pressure_unit_Pa;
    c.model.coupling = coupling;
  }
  {
    config::Reader valve = r.child("valve");
    c.valve = read_valve_model(valve);
  }
  c.output_limit_V = read_output_limit(r, channel);
  r.done();
  return c;
}

AdaptiveNn::AdaptiveNn(const AdaptiveNnConfig& config) : c_(config), nets_(config.initial) {}

void AdaptiveNn::reset(const ChannelSample& y) noexcept {
  (void)y;  // no filter to seed: the law is static in the measurement
  nets_ = c_.initial;
  started_ = false;
  violated_ = false;
  internals_.fill(0.0);
}

AdaptiveNnLawInput AdaptiveNn::law_input(const StepInput& in, double t_since_arm_s) const noexcept {
  const ChannelSample& y = in.y;
  const AdaptiveNnModel& m = c_.model;
  const double unit = m.force_unit_N;
  AdaptiveNnLawInput li;
  li.x1 = y.force_N / unit;
  li.x2 = y.velocity_mps;
  li.x3 = (m.area_a_m2 * y.pressure_a_Pa - m.area_b_m2 * y.pressure_b_Pa) / unit;
  li.position_m = y.position_m;
  li.p1_Pa = y.pressure_a_Pa;
  li.p2_Pa = y.pressure_b_Pa;
  li.yd = {in.r.target.value / unit, in.r.target.d1 / unit, in.r.target.d2 / unit,
           in.r.target.d3 / unit};
  li.far = in.r.far_end;
  li.kb1 = c_.bounds[0].at(t_since_arm_s);
  li.kb2 = c_.bounds[1].at(t_since_arm_s);
  li.kb3 = c_.bounds[2].at(t_since_arm_s);
  return li;
}

StepStatus AdaptiveNn::step(const StepInput& in, ChannelCommand& out) noexcept {
  const ChannelSample& y = in.y;
  const Derivatives& yd = in.r.target;
  const Derivatives& far = in.r.far_end;
  const double dt = in.dt_s;
  const bool finite = std::isfinite(y.force_N) && std::isfinite(y.velocity_mps) &&
                      std::isfinite(y.position_m) && std::isfinite(y.pressure_a_Pa) &&
                      std::isfinite(y.pressure_b_Pa) && std::isfinite(yd.value) &&
                      std::isfinite(yd.d1) && std::isfinite(yd.d2) && std::isfinite(far.value) &&
                      std::isfinite(far.d1) && std::isfinite(far.d2) && std::isfinite(in.t_s);
  const bool valid = y.valid(Signal::force) && y.valid(Signal::position) &&
                     y.valid(Signal::pressure_a) && y.valid(Signal::pressure_b);
  if (!finite || !valid || !(dt > 0.0)) return StepStatus::error;

  const double t0 = started_ ? t0_s_ : in.t_s;
  const AdaptiveNnLawInput li = law_input(in, in.t_s - t0);
  const AdaptiveNnLawTerms t = adaptive_nn_law(c_.model, c_.valve, c_.gains, nets_, li);
  AdaptiveNnNets next = nets_;
  next.nn1.integrate(t.rates1, dt);
  next.nn2.integrate(t.rates2, dt);
  next.nn3.integrate(t.rates3, dt);
  if (!std::isfinite(t.u_V) || !next.finite() || !nets_.finite()) return StepStatus::error;

  nets_ = next;
  t0_s_ = t0;
  started_ = true;
  violated_ = violated_ || t.at_barrier;
  internals_ = {t.z1 * c_.model.force_unit_N,
                t.z1 / li.kb1,
                t.z2 / li.kb2,
                t.z3 / li.kb3,
                t.alpha1,
                t.alpha2 * c_.model.force_unit_N,
                t.nn1,
                t.nn2,
                t.nn3,
                nets_.nn3.w(0),
                violated_ ? 1.0 : 0.0};
  out.valve_V = saturate(t.u_V, c_.output_limit_V);
  return StepStatus::ok;
}

std::span<const std::string_view> AdaptiveNn::internal_names() const noexcept {
  static constexpr std::array<std::string_view, kCount> kNames{
      "z1_N",     "z1_over_kb", "z2_over_kb", "z3_over_kb", "alpha1_mps",         "alpha2_N",
      "nn1_kNps", "nn2_mps2",   "nn3_kNps",   "w3",         "constraint_violated"};
  return kNames;
}

void AdaptiveNn::internals(std::span<double> out) const noexcept {
  std::copy_n(internals_.begin(), std::min(out.size(), internals_.size()), out.begin());
}

std::unique_ptr<Controller> make_adaptive_nn(config::Reader& r, const ChannelContext& channel) {
  return std::make_unique<AdaptiveNn>(read_adaptive_nn_config(r, channel));
}

}  // namespace rig::control
