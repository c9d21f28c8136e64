#include "control/fuzzy_pid.hpp"

#include <algorithm>
#include <cmath>

#include "control/fuzzy_pid_rules.hpp"
#include "control/output_limit.hpp"

namespace rig::control {

FuzzyPidGains read_fuzzy_pid_gains(config::Reader& r, const ChannelContext& channel) {
  using config::Range;
  FuzzyPidGains g;
  g.kp = r.number("kp", Range::non_negative());
  g.ki = r.number("ki", Range::non_negative());
  g.kd = r.number("kd", Range::non_negative());
  g.e_scale = r.number("e_scale", Range::positive());
  g.de_scale = r.number("de_scale", Range::positive());
  g.dkp_scale = r.number("dkp_scale", Range::non_negative());
  g.dki_scale = r.number("dki_scale", Range::non_negative());
  g.dkd_scale = r.number("dkd_scale", Range::non_negative());
  g.derivative_filter_Hz =
      r.number("derivative_filter_Hz", Range::open_closed(0.0, 0.5 / channel.period_s), 20.0);
  g.anti_windup_gain = r.number("anti_windup_gain", Range::closed(0.0, 1.0 / channel.period_s),
                                1.0 / channel.period_s);
  g.output_limit = read_output_limit(r, channel);
  r.done();
  return g;
}

FuzzyPid::FuzzyPid(const FuzzyPidGains& gains, ControlledVariable controlled, Actuator actuator)
    : g_(gains),
      controlled_(controlled),
      actuator_(actuator),
      error_rate_(gains.derivative_filter_Hz),
      measurement_rate_(gains.derivative_filter_Hz) {}

void FuzzyPid::reset(const ChannelSample& y) noexcept {
  integrator_ = 0.0;
  bumpless_pending_ = false;
  internals_.fill(0.0);
  const double v = controlled_value(y, controlled_);
  measurement_rate_.reset(v);
  // The reference is not known here; the first step seeds the error filter.
  primed_ = false;
}

StepStatus FuzzyPid::step(const StepInput& in, ChannelCommand& out) noexcept {
  const double dt = in.dt_s;
  const double v = controlled_value(in.y, controlled_);
  const double r = in.r.target.value;
  if (!(std::isfinite(dt) && dt > 0.0 && std::isfinite(v) && std::isfinite(r) &&
        in.y.valid(controlled_signal(controlled_)))) {
    return StepStatus::error;
  }
  const double e = r - v;
  if (!primed_) {
    error_rate_.reset(e);
    measurement_rate_.reset(v);
    primed_ = true;
  }
  const double ec = error_rate_.peek(e, dt);
  const double dy = measurement_rate_.peek(v, dt);
  const double es = g_.e_scale * e;
  const double ecs = g_.de_scale * ec;
  const double kp = std::max(g_.kp + g_.dkp_scale * fuzzy::infer(fuzzy::kDeltaKp, es, ecs), 0.0);
  const double ki = std::max(g_.ki + g_.dki_scale * fuzzy::infer(fuzzy::kDeltaKi, es, ecs), 0.0);
  const double kd = std::max(g_.kd + g_.dkd_scale * fuzzy::infer(fuzzy::kDeltaKd, es, ecs), 0.0);

  const double i_k =
      bumpless_pending_ ? bumpless_output_ - (kp * e - kd * dy) : integrator_ + ki * e * dt;
  const double unsaturated = kp * e + i_k - kd * dy;
  const double command = saturate(unsaturated, g_.output_limit);
  const double i_next = i_k + std::min(g_.anti_windup_gain * dt, 1.0) * (command - unsaturated);
  if (!std::isfinite(unsaturated) || !std::isfinite(i_next) || !std::isfinite(ec) ||
      !std::isfinite(dy)) {
    return StepStatus::error;
  }
  integrator_ = i_next;
  bumpless_pending_ = false;
  error_rate_.commit(e, ec);
  measurement_rate_.commit(v, dy);
  internals_ = {kp, ki, kd, i_k, unsaturated};
  command_of(out, actuator_) = command;
  return StepStatus::ok;
}

void FuzzyPid::bumpless_from(double last_output, const ChannelSample& y,
                             const ChannelReference& ref) noexcept {
  (void)ref;  // the first step seeds the error filter from its own reference
  reset(y);
  bumpless_pending_ = std::isfinite(last_output);
  bumpless_output_ = bumpless_pending_ ? last_output : 0.0;
}

std::span<const std::string_view> FuzzyPid::internal_names() const noexcept {
  static constexpr std::array<std::string_view, kCount> kNames{"kp", "ki", "kd", "integrator",
                                                               "unsaturated"};
  return kNames;
}

void FuzzyPid::internals(std::span<double> out) const noexcept {
  std::copy_n(internals_.begin(), std::min(out.size(), internals_.size()), out.begin());
}

std::unique_ptr<Controller> make_fuzzy_pid(config::Reader& r, const ChannelContext& channel) {
  return std::make_unique<FuzzyPid>(read_fuzzy_pid_gains(r, channel), channel.controlled,
                                    channel.actuator);
}

}  // namespace rig::control
