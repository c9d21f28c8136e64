#include "control/nlc.hpp"

#include <algorithm>
#include <cmath>

#include "control/output_limit.hpp"

namespace rig::control {

namespace {
double sign_of(double x) noexcept {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

NlcFriction read_friction(config::Reader& r) {
  using config::Range;
  NlcFriction f;
  f.viscous_Ns_per_m = r.number("viscous_Ns_per_m", Range::non_negative(), 0.0);
  f.coulomb_N = r.number("coulomb_N", Range::non_negative(), 0.0);
  f.smoothing_velocity_mps = r.number("smoothing_velocity_mps", Range::positive(), 1e-3);
  r.done();
  return f;
}
}  // namespace

NlcParams read_nlc_params(config::Reader& r, const ChannelContext& channel) {
  using config::Range;
  NlcParams p;
  p.variant = r.choice<NlcVariant>(
      "variant",
      {{"pressure_force", NlcVariant::pressure_force}, {"load_force", NlcVariant::load_force}},
      NlcVariant::pressure_force);
  p.sign = r.choice<NlcSign>("sign", {{"previous", NlcSign::previous}, {"exact", NlcSign::exact}},
                             NlcSign::previous);
  // k0 T >= 2 makes the discrete error dynamics e_{k+1} = (1 - k0 T) e_k unstable even on the
  // ideal model; reject it here rather than on the rig.
  p.k0 = r.number("k0", config::Range{0.0, 2.0 / channel.period_s, true, true});
  p.model = read_nlc_model(r);
  const double offset_mA = r.number("offset_current_mA", Range::any(), 0.0);
  p.offset_V = offset_mA * p.model.volts_per_mA;
  p.output_limit_V = read_output_limit(r, channel);
  if (p.variant == NlcVariant::load_force) {
    p.mass_kg = r.number("mass_kg", Range::positive());
    p.specimen_stiffness_N_per_m = r.number("specimen_stiffness_N_per_m", Range::positive());
    if (r.has("friction")) {
      config::Reader f = r.child("friction");
      p.friction = read_friction(f);
    }
  }
  r.done();
  return p;
}

void Nlc::reset(const ChannelSample& y) noexcept {
  (void)y;
  previous_sign_ = 0.0;
  internals_.fill(0.0);
}

StepStatus Nlc::step(const StepInput& in, ChannelCommand& out) noexcept {
  const ChannelSample& y = in.y;
  const NlcModel& m = p_.model;
  const bool load = p_.variant == NlcVariant::load_force;
  const double x = y.position_m;
  const double v = y.velocity_mps;
  const double p_load = y.load_pressure_Pa();
  const double force = load ? y.force_N : m.area_m2 * p_load;
  const Derivatives& ref = in.r.target;

  const bool inputs_ok = std::isfinite(x) && std::isfinite(v) && std::isfinite(p_load) &&
                         std::isfinite(force) && std::isfinite(ref.value) &&
                         std::isfinite(ref.d1) && y.valid(Signal::position) &&
                         y.valid(Signal::pressure_a) && y.valid(Signal::pressure_b) &&
                         (!load || y.valid(Signal::force));
  if (!inputs_ok) return StepStatus::error;

  const double e = force - ref.value;
  const double f = m.f_force(x, v, p_load);
  double v_new = ref.d1 - p_.k0 * e;  // eq. (16): the transformed input
  if (load) {
    const Derivatives& far = in.r.far_end;
    const double k_s = p_.specimen_stiffness_N_per_m;
    const double v_d = far.d1 + ref.d1 / k_s;
    const double a_d = far.d2 + ref.d2 / k_s;
    const double j_d = far.d3 + ref.d3 / k_s;
    const NlcFriction& fr = p_.friction;
    const double th = std::tanh(v_d / fr.smoothing_velocity_mps);
    const double friction_rate =
        (fr.viscous_Ns_per_m + fr.coulomb_N / fr.smoothing_velocity_mps * (1.0 - th * th)) * a_d;
    v_new += friction_rate + p_.mass_kg * j_d;  // eq. (21), signs from (20)
  }
  const double numerator = v_new - f;
  const double direction =
      (p_.sign == NlcSign::exact || previous_sign_ == 0.0) ? sign_of(numerator) : previous_sign_;
  const double g = m.g_force(x, p_load, direction);
  double net = 0.0;
  if (g > 0.0) {
    net = numerator / g;
  } else if (numerator != 0.0) {
    net = numerator > 0.0 ? p_.output_limit_V : -p_.output_limit_V;
  }
  const double valve_V = saturate(net + p_.offset_V, p_.output_limit_V);
  if (!std::isfinite(valve_V) || !std::isfinite(numerator)) return StepStatus::error;

  previous_sign_ = sign_of(valve_V - p_.offset_V);
  internals_ = {force, e, f, g, v_new, net, direction};
  out.valve_V = valve_V;
  return StepStatus::ok;
}

std::span<const std::string_view> Nlc::internal_names() const noexcept {
  static constexpr std::array<std::string_view, kCount> kNames{
      "F_ctrl_N", "e_N", "f_F_Nps", "g_F_Nps_per_V", "v_Nps", "net_V", "sign"};
  return kNames;
}

void Nlc::internals(std::span<double> out) const noexcept {
  std::copy_n(internals_.begin(), std::min(out.size(), internals_.size()), out.begin());
}

std::unique_ptr<Controller> make_nlc(config::Reader& r, const ChannelContext& channel) {
  return std::make_unique<Nlc>(read_nlc_params(r, channel));
}

}  // namespace rig::control
