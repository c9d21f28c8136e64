#include "rt/cycle.hpp"

#include <algorithm>
#include <cmath>

#include "rt/clock.hpp"
#include "rt/fade.hpp"

namespace rig::rt {

using safety::FaultCode;

Cycle::Cycle(hal::Backend& hal, std::vector<Channel>& channels, telemetry::Writer* telemetry,
             const RunPlan& plan, const std::vector<telemetry::Window>& metric_windows)
    : hal_(hal), channels_(channels), telemetry_(telemetry), plan_(plan) {
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    estimators_[i].configure(channels_[i].velocity_filter, plan_.period_s);
    if (i < metric_windows.size()) metrics_[i] = telemetry::MetricsAccumulator(metric_windows[i]);
  }
}

void Cycle::arm(double t_s) noexcept {
  arm_t_s_ = t_s;
  sample_.t_s = t_s;
  if (hal_.read(sample_) != StepStatus::ok) {
    interlock_.trip({FaultCode::hal_read, 0, 0.0, 0.0, 0.0});
    go_safe();
    return;
  }
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    estimators_[i].reset(sample_.ch[i]);
    channels_[i].controller->reset(sample_.ch[i]);
  }
}

void Cycle::compute_commands(double tau_s) noexcept {
  const double fade_tau = tau_s - plan_.duration_s;
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    Channel& c = channels_[i];
    ChannelReference& r = reference_.ch[i];
    r.target = fade_out(c.reference->at(tau_s), fade_tau, plan_.fade_s);
    r.far_end = c.far_end ? fade_out(c.far_end->at(tau_s), fade_tau, plan_.fade_s) : Derivatives{};

    const auto ch = static_cast<std::uint8_t>(i);
    const ChannelSample& y = sample_.ch[i];
    interlock_.check_limits(ch, y, c.limits, tau_s);
    if (!y.valid(controlled_signal(c.controlled))) {
      // A controller never works on an invalid feedback silently.
      interlock_.trip(
          {FaultCode::invalid_feedback, ch, tau_s, controlled_value(y, c.controlled), 0.0});
    }

    ChannelCommand& u = command_.ch[i];
    u.far_end = r.far_end;
    const control::StepInput in{y, r, tau_s, plan_.period_s};
    if (c.controller->step(in, u) != StepStatus::ok) {
      interlock_.trip({FaultCode::controller_error, ch, tau_s, 0.0, 0.0});
    }
    if (!std::isfinite(u.valve_V) || !std::isfinite(u.drive_speed_radps)) {
      interlock_.trip({FaultCode::non_finite_command, ch, tau_s, u.valve_V, 0.0});
    }
    // Shaping: the valve saturation is always applied, whatever the controller asked for.
    u.valve_V = std::clamp(u.valve_V, -c.valve_limit_V, c.valve_limit_V);
  }
}

void Cycle::go_safe() noexcept {
  hal_.safe();
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    ChannelCommand& u = command_.ch[i];
    u.valve_V = 0.0;
    u.drive_speed_radps = 0.0;
    // The far-end actuator holds where it is.
    u.far_end = {u.far_end.value, 0.0, 0.0, 0.0};
  }
}

Phase Cycle::step(double t_s, std::uint64_t cycle, std::int64_t wake_mono_ns,
                  double latency_us) noexcept {
  if (phase_ == Phase::done) return phase_;
  const double tau = t_s - arm_t_s_;
  sample_.t_s = t_s;
  sample_.cycle = cycle;
  if (hal_.read(sample_) != StepStatus::ok) {
    interlock_.trip({FaultCode::hal_read, 0, tau, 0.0, 0.0});
  }
  for (std::size_t i = 0; i < channels_.size(); ++i) estimators_[i].update(sample_.ch[i]);

  const bool was_faulted = interlock_.faulted();
  if (!was_faulted) compute_commands(tau);

  if (interlock_.faulted()) {
    // Same cycle as the detection: the valve goes to null before this cycle ends.
    go_safe();
    if (phase_ != Phase::fault) {
      phase_ = Phase::fault;
      fault_t_s_ = tau;
    }
  } else if (hal_.write(command_) != StepStatus::ok) {
    interlock_.trip({FaultCode::hal_write, 0, tau, 0.0, 0.0});
    go_safe();
    phase_ = Phase::fault;
    fault_t_s_ = tau;
  }

  if (phase_ != Phase::fault) {
    for (std::size_t i = 0; i < channels_.size(); ++i) {
      const double e =
          reference_.ch[i].target.value - controlled_value(sample_.ch[i], channels_[i].controlled);
      metrics_[i].update(tau, e);
    }
  }

  record_.compute_us = 1e-3 * static_cast<double>(monotonic_ns() - wake_mono_ns);
  fill_record(tau, cycle, latency_us);
  if (telemetry_ != nullptr) (void)telemetry_->push(record_);

  if (phase_ == Phase::fault) {
    if (tau - fault_t_s_ >= plan_.post_fault_s) phase_ = Phase::done;
  } else if (tau >= plan_.duration_s + plan_.fade_s) {
    go_safe();
    phase_ = Phase::done;
  } else {
    phase_ = tau >= plan_.duration_s ? Phase::fading : Phase::running;
  }
  return phase_;
}

void Cycle::fill_record(double t_s, std::uint64_t cycle, double latency_us) noexcept {
  record_.t_s = t_s;
  record_.cycle = cycle;
  record_.latency_us = latency_us;
  record_.state = static_cast<std::uint8_t>(phase_);
  record_.fault = static_cast<std::uint8_t>(interlock_.first_trip().code);
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    auto& rec = record_.ch[i];
    rec.reference = reference_.ch[i].target.value;
    rec.y = sample_.ch[i];
    rec.error = rec.reference - controlled_value(rec.y, channels_[i].controlled);
    rec.u = command_.ch[i];
    channels_[i].controller->internals(rec.internals);
  }
}

}  // namespace rig::rt
