#include "rt/cycle.hpp"

#include <algorithm>
#include <cmath>

#include "control/controller_handoff.hpp"
#include "rt/clock.hpp"
#include "telemetry/flight_recorder.hpp"

namespace rig::rt {

using safety::Action;
using safety::Command;
using safety::FaultCode;
using safety::StationState;

namespace {

std::vector<safety::ChannelSafety> safety_of(const std::vector<Channel>& channels) {
  std::vector<safety::ChannelSafety> out;
  for (const auto& c : channels) out.push_back(c.safety);
  return out;
}

}  // namespace

Cycle::Cycle(hal::Backend& hal, std::vector<Channel>& channels, const CycleIo& io,
             const RunPlan& plan, const std::vector<telemetry::Window>& metric_windows)
    : hal_(hal),
      channels_(channels),
      io_(io),
      plan_(plan),
      supervisor_(safety_of(channels), io.events),
      program_(channels, plan.fade_s) {
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    estimators_[i].configure(channels_[i].velocity_filter, plan_.period_s);
    if (i < metric_windows.size()) metrics_[i] = telemetry::MetricsAccumulator(metric_windows[i]);
  }
  if (io_.sequence != nullptr) start_t_s_ = io_.sequence->start_s();
}

void Cycle::arm(double t_s) noexcept {
  sample_.t_s = t_s;
  stamp_ = {t_s - start_t_s_, 0};
  if (hal_.read(sample_) != StepStatus::ok) {
    supervisor_.trip({FaultCode::hal_read, 0, stamp_.t_s, 0.0, 0.0}, stamp_);
  }
  for (std::size_t i = 0; i < channels_.size(); ++i) estimators_[i].reset(sample_.ch[i]);
}

void Cycle::apply(Command c, std::size_t test) noexcept {
  const TestProfile* profile = nullptr;
  if (c == Command::start && test != kChannelReferences) {
    // Not a test this cycle can run: no decision, rather than a start of something else.
    if (!plan_.tests || test >= plan_.tests->size()) return;
    profile = &(*plan_.tests)[test];
  }
  const StationState before = supervisor_.state();
  const bool revoked = io_.gate != nullptr && io_.gate->revoked();
  const auto decision = supervisor_.request(c, stamp_, revoked);
  if (!decision.accepted) {
    if (io_.sequence != nullptr) io_.sequence->refused();
    return;
  }
  switch (c) {
    case Command::hydraulics_low:
      if (before == StationState::safe) {
        // The loop closes now: controllers start from the measured state, the reference holds
        // the measured value (bumpless).
        program_.hold_at_measured(sample_);
        for (std::size_t i = 0; i < channels_.size(); ++i) {
          channels_[i].controller->reset(sample_.ch[i]);
        }
      }
      break;
    case Command::start:
      program_.start(profile);
      test_ = test;
      test_duration_s_ =
          profile != nullptr ? profile->duration_s : std::numeric_limits<double>::infinity();
      start_t_s_ = sample_.t_s;
      stamp_.t_s = 0.0;
      break;
    case Command::hold:
      program_.hold();
      break;
    case Command::resume:
      program_.resume();
      break;
    case Command::stop:
      program_.stop();
      break;
    case Command::reset:
      // The station is SAFE now: the HAL clears its own latched faults, hydraulics stay off.
      hal_.reset_faults();
      break;
    case Command::hydraulics_off:
    case Command::hydraulics_high:
      break;
  }
}

void Cycle::apply_action(Action a) noexcept {
  if (supervisor_.state() != StationState::running) return;
  if (a == Action::stop) apply(Command::stop);
  if (a == Action::hold && !supervisor_.held()) apply(Command::hold);
}

void Cycle::compute_commands() noexcept {
  Action worst = Action::none;
  const auto keep = [&worst](Action a) {
    if (safety::more_severe(a, worst)) worst = a;
  };
  const bool closed = safety::loop_closed(supervisor_.state());
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    Channel& c = channels_[i];
    const ChannelSample& y = sample_.ch[i];
    error_[i] = reference_.ch[i].target.value - controlled_value(y, c.controlled);
    keep(supervisor_.check_measured(i, y, error_[i], stamp_));

    ChannelCommand& u = command_.ch[i];
    if (io_.handoffs != nullptr) {
      // u still holds last cycle's command as written (shaped, or nulled outside the loop).
      const double last = c.actuator == Actuator::valve ? u.valve_V : u.drive_speed_radps;
      (void)io_.handoffs[i].take(c.controller, last, y, reference_.ch[i]);
    }
    u = {};
    u.far_end = reference_.ch[i].far_end;
    if (!closed || !safety::loop_closed(supervisor_.state())) continue;
    const auto ch = static_cast<std::uint8_t>(i);
    const control::StepInput in{y, reference_.ch[i], stamp_.t_s, plan_.period_s};
    if (c.controller->step(in, u) != StepStatus::ok) {
      supervisor_.trip({FaultCode::controller_error, ch, stamp_.t_s, 0.0, 0.0}, stamp_);
    }
    if (!std::isfinite(u.valve_V) || !std::isfinite(u.drive_speed_radps)) {
      supervisor_.trip({FaultCode::non_finite_command, ch, stamp_.t_s, u.valve_V, 0.0}, stamp_);
    }
    keep(supervisor_.check_command(i, u, stamp_));
    // Shaping: the actuator's saturation is always applied, whatever the controller asked for;
    // the other actuator's command stays 0.
    u.valve_V = c.actuator == Actuator::valve
                    ? std::clamp(u.valve_V, -c.valve_limit_V, c.valve_limit_V)
                    : 0.0;
    u.drive_speed_radps =
        c.actuator == Actuator::drive
            ? std::clamp(u.drive_speed_radps, -c.drive_speed_limit_radps, c.drive_speed_limit_radps)
            : 0.0;
  }
  apply_action(worst);
}

void Cycle::null_commands() noexcept {
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    // The far-end actuator holds where it is: where it was measured, or where it was last
    // commanded when the measurement cannot be trusted.
    const ChannelSample& y = sample_.ch[i];
    const double x = y.far_end_position_m;
    const bool measured = y.valid(Signal::far_end_position) && std::isfinite(x);
    command_.ch[i] = {0.0, 0.0, {measured ? x : far_end_hold_[i], 0.0, 0.0, 0.0}};
  }
  command_.station.hydraulics = Hydraulics::off;
}

void Cycle::write_outputs() noexcept {
  const StationState state = supervisor_.state();
  const bool power_off = supervisor_.interlock().faulted() &&
                         supervisor_.interlock().first_trip().action == Action::power_off;
  const bool revoked = io_.gate != nullptr && io_.gate->revoked();
  if (!safety::loop_closed(state)) null_commands();
  command_.station.hydraulics = safety::hydraulics_of(state);
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    if (std::isfinite(command_.ch[i].far_end.value))
      far_end_hold_[i] = command_.ch[i].far_end.value;
  }
  if (power_off || revoked) {
    hal_.safe();  // the watchdog output stops toggling: the safety relay drops
    return;
  }
  toggle_ = !toggle_;
  command_.station.watchdog_toggle = toggle_;
  const bool ok = io_.gate != nullptr
                      ? io_.gate->write_through(hal_, command_) == safety::GatedWrite::written
                      : hal_.write(command_) == StepStatus::ok;
  if (!ok) {
    if (io_.gate != nullptr && io_.gate->revoked()) {
      supervisor_.trip({io_.gate->reason(), 0, stamp_.t_s, 0.0, 0.0}, stamp_);
    } else {
      supervisor_.trip({FaultCode::hal_write, 0, stamp_.t_s, 0.0, 0.0}, stamp_);
    }
    hal_.safe();
    null_commands();  // what the HAL holds now, for telemetry and last_command()
  }
}

bool Cycle::step(double t_s, std::uint64_t cycle, std::int64_t wake_mono_ns,
                 double latency_us) noexcept {
  stamp_ = {t_s - start_t_s_, cycle};
  sample_.t_s = t_s;
  sample_.cycle = cycle;
  if (io_.gate != nullptr && io_.gate->revoked()) {
    // The heartbeat watchdog (or the second signal) took the outputs while this thread was away.
    supervisor_.trip({io_.gate->reason(), 0, stamp_.t_s, 0.0, 0.0}, stamp_);
  }
  if (hal_.read(sample_) != StepStatus::ok) {
    supervisor_.trip({FaultCode::hal_read, 0, stamp_.t_s, 0.0, 0.0}, stamp_);
  }
  supervisor_.validate(sample_, plan_.period_s, stamp_);
  for (std::size_t i = 0; i < channels_.size(); ++i) estimators_[i].update(sample_.ch[i]);

  if (hook_ != nullptr) hook_->before_step(*this);
  if (pending_) {
    apply(*pending_, pending_test_);
    pending_.reset();
    pending_test_ = kChannelReferences;
  }
  if (io_.sequence != nullptr) {
    if (const auto c =
            io_.sequence->next(t_s, program_.time_s(), supervisor_.state(), supervisor_.held())) {
      apply(*c);
    }
  }
  // A profile's duration ends its test the way an operator's stop would, counted in program
  // time like the one-shot run's duration (a hold does not use it up). Program time is a
  // multiple of the period: 1e-9 s of slack makes a duration of N periods end after N cycles.
  if (supervisor_.state() == StationState::running &&
      program_.time_s() >= test_duration_s_ - 1e-9) {
    apply(Command::stop);
  }
  program_.evaluate(plan_.period_s, reference_);
  if (supervisor_.state() == StationState::stopping && program_.settled()) {
    supervisor_.stop_finished(stamp_);
  }
  compute_commands();
  // A fault latched this cycle, or since the last one (the loop's watchdogs trip between
  // cycles): the valve goes to null before this cycle ends.
  const bool new_fault = supervisor_.interlock().faulted() && !fault_handled_;
  if (new_fault) hal_.safe();
  write_outputs();
  if (supervisor_.interlock().faulted() && !fault_handled_) {
    fault_handled_ = true;
    if (io_.recorder != nullptr) io_.recorder->trigger();
  }
  if (!supervisor_.interlock().faulted()) fault_handled_ = false;  // an operator reset

  const StationState state = supervisor_.state();
  if (state == StationState::running || state == StationState::stopping) {
    for (std::size_t i = 0; i < channels_.size(); ++i) metrics_[i].update(stamp_.t_s, error_[i]);
  }

  record_.compute_us = 1e-3 * static_cast<double>(monotonic_ns() - wake_mono_ns);
  fill_record(cycle, latency_us);
  if (io_.telemetry != nullptr) (void)io_.telemetry->push(record_);
  if (io_.recorder != nullptr) io_.recorder->record(record_);
  if (io_.heartbeat != nullptr) io_.heartbeat->beat(wake_mono_ns);
  if (hook_ != nullptr) {
    hook_->after_step(*this, record_);
    if (hook_->finished()) return true;
  }
  return io_.sequence != nullptr && io_.sequence->done();
}

void Cycle::fill_record(std::uint64_t cycle, double latency_us) noexcept {
  record_.t_s = stamp_.t_s;
  record_.cycle = cycle;
  record_.latency_us = latency_us;
  record_.state = static_cast<std::uint8_t>(supervisor_.state());
  record_.fault = static_cast<std::uint8_t>(supervisor_.interlock().first_trip().code);
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    auto& rec = record_.ch[i];
    rec.reference = reference_.ch[i].target.value;
    rec.y = sample_.ch[i];
    rec.error = error_[i];
    rec.u = command_.ch[i];
    channels_[i].controller->internals(rec.internals);
  }
}

}  // namespace rig::rt
