#include "control/pid.hpp"

#include <algorithm>
#include <cmath>

#include "control/output_limit.hpp"

namespace rig::control {

PidGains read_pid_gains(config::Reader& r, const ChannelContext& channel) {
  using config::Range;
  PidGains g;
  g.kp = r.number("kp", Range::non_negative(), 0.0);
  g.ki = r.number("ki", Range::non_negative(), 0.0);
  g.kd = r.number("kd", Range::non_negative(), 0.0);
  // Above Nyquist a first-order filter no longer filters anything the loop can see.
  g.derivative_filter_Hz =
      r.number("derivative_filter_Hz", Range::open_closed(0.0, 0.5 / channel.period_s), 100.0);
  g.anti_windup_gain = r.number("anti_windup_gain", Range::closed(0.0, 1.0 / channel.period_s),
                                1.0 / channel.period_s);
  g.output_limit_V = read_output_limit(r, channel);
  g.integrator_limit_V =
      r.number(command_key("integrator_limit", channel), Range::positive(), g.output_limit_V);
  // Feed-forward signs depend on the rig's axis conventions (see pid.hpp), so either is allowed.
  g.kff = r.number("kff", Range::any(), 0.0);
  g.velocity_ff = r.number("velocity_ff", Range::any(), 0.0);
  g.delta_p_gain = r.number("delta_p_gain", Range::non_negative(), 0.0);
  g.delta_p_highpass_Hz =
      r.number("delta_p_highpass_Hz", Range::closed(0.0, 0.5 / channel.period_s), 0.0);
  r.done();
  return g;
}

Pid::Pid(const PidGains& gains, ControlledVariable controlled, Actuator actuator)
    : g_(gains),
      controlled_(controlled),
      actuator_(actuator),
      derivative_(gains.derivative_filter_Hz),
      delta_p_highpass_(gains.delta_p_highpass_Hz) {}

void Pid::reset(const ChannelSample& y) noexcept {
  integrator_V_ = 0.0;
  bumpless_pending_ = false;
  internals_.fill(0.0);
  const double v = controlled_value(y, controlled_);
  const double p_load = y.load_pressure_Pa();
  derivative_.reset(v);
  delta_p_highpass_.reset(p_load);
  // A non-finite measurement at arm time cannot seed the filters; the first good step does.
  primed_ = std::isfinite(v) && (g_.delta_p_gain == 0.0 || std::isfinite(p_load));
}

StepStatus Pid::step(const StepInput& in, ChannelCommand& out) noexcept {
  const ChannelSample& y = in.y;
  const double dt = in.dt_s;
  const double v = controlled_value(y, controlled_);
  const bool uses_pressure = g_.delta_p_gain != 0.0;
  const double p_load = y.load_pressure_Pa();
  const double r = in.r.target.value;
  const double r_d1 = g_.kff != 0.0 ? in.r.target.d1 : 0.0;
  const double far_d1 = g_.velocity_ff != 0.0 ? in.r.far_end.d1 : 0.0;

  const bool inputs_ok = std::isfinite(dt) && dt > 0.0 && std::isfinite(v) &&
                         y.valid(controlled_signal(controlled_)) && std::isfinite(r) &&
                         std::isfinite(r_d1) && std::isfinite(far_d1) &&
                         (!uses_pressure || (std::isfinite(p_load) && y.valid(Signal::pressure_a) &&
                                             y.valid(Signal::pressure_b)));
  if (!inputs_ok) return StepStatus::error;

  if (!primed_) {
    derivative_.reset(v);
    delta_p_highpass_.reset(p_load);
    primed_ = true;
  }

  const double e = r - v;
  const double p_V = g_.kp * e;
  const double rate = derivative_.peek(v, dt);
  const double d_V = -g_.kd * rate;
  const double ff_V = g_.kff * r_d1 + g_.velocity_ff * far_d1;
  double p_filtered = 0.0;
  if (uses_pressure) {
    p_filtered = g_.delta_p_highpass_Hz > 0.0 ? delta_p_highpass_.peek(p_load, dt) : p_load;
  }
  const double dp_V = g_.delta_p_gain * p_filtered;
  const double i_V = std::clamp(bumpless_pending_ ? bumpless_output_V_ - (p_V + d_V + ff_V - dp_V)
                                                  : integrator_V_ + g_.ki * e * dt,
                                -g_.integrator_limit_V, g_.integrator_limit_V);

  const double unsaturated_V = p_V + i_V + d_V + ff_V - dp_V;
  const double valve_V = saturate(unsaturated_V, g_.output_limit_V);
  const double tracking = std::min(g_.anti_windup_gain * dt, 1.0);
  const double i_next = std::clamp(i_V + tracking * (valve_V - unsaturated_V),
                                   -g_.integrator_limit_V, g_.integrator_limit_V);

  // Finite inputs can still overflow (|e| near 1e300); refuse rather than store inf/NaN.
  if (!std::isfinite(unsaturated_V) || !std::isfinite(i_next) || !std::isfinite(rate) ||
      !std::isfinite(p_filtered)) {
    return StepStatus::error;
  }

  integrator_V_ = i_next;
  bumpless_pending_ = false;
  derivative_.commit(v, rate);
  if (uses_pressure) delta_p_highpass_.commit(p_load, p_filtered);
  internals_ = {p_V, i_V, d_V, ff_V, dp_V, unsaturated_V};
  command_of(out, actuator_) = valve_V;
  return StepStatus::ok;
}

void Pid::bumpless_from(double last_output, const ChannelSample& y,
                        const ChannelReference& ref) noexcept {
  // The first step reads the reference itself; only the measurement seeds state here.
  (void)ref;
  reset(y);
  // A non-finite last command has nothing to continue: start like an arm instead.
  bumpless_pending_ = std::isfinite(last_output);
  bumpless_output_V_ = bumpless_pending_ ? last_output : 0.0;
}

std::span<const std::string_view> Pid::internal_names() const noexcept {
  static constexpr std::array<std::string_view, kCount> kNames{"p_V",  "i_V",  "d_V",
                                                               "ff_V", "dp_V", "unsaturated_V"};
  return kNames;
}

void Pid::internals(std::span<double> out) const noexcept {
  std::copy_n(internals_.begin(), std::min(out.size(), internals_.size()), out.begin());
}

std::unique_ptr<Controller> make_pid(config::Reader& r, const ChannelContext& channel) {
  return std::make_unique<Pid>(read_pid_gains(r, channel), channel.controlled, channel.actuator);
}

}  // namespace rig::control
