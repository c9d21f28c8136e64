#include "safety/supervisor.hpp"

#include <cmath>

namespace rig::safety {

Supervisor::Supervisor(std::vector<ChannelSafety> channels, EventSink* sink) : sink_(sink) {
  channels_.reserve(channels.size());
  for (auto& c : channels) {
    ChannelState s;
    for (const auto& spec : c.limits) s.detectors.emplace_back(spec);
    for (std::size_t i = 0; i < kSignalCount; ++i) s.validators[i] = SignalValidator(c.validity[i]);
    s.config = std::move(c);
    channels_.push_back(std::move(s));
  }
}

void Supervisor::validate(Sample& sample, double dt_s, Stamp at) noexcept {
  for (std::size_t ch = 0; ch < channels_.size(); ++ch) {
    ChannelState& c = channels_[ch];
    ChannelSample& y = sample.ch[ch];
    for (std::size_t s = 0; s < kSignalCount; ++s) {
      const Fault hal = y.fault[s];
      // A signal the rig does not wire is not a fault; it stays marked missing.
      Fault f = hal == Fault::missing
                    ? hal
                    : c.validators[s].update(y.value(static_cast<Signal>(s)), hal, dt_s);
      if (s == static_cast<std::size_t>(Signal::force) && f == Fault::none) f = cross_check(c, y);
      y.fault[s] = f;
      if (f == c.fault[s] || f == Fault::missing) {
        c.fault[s] = f;
        continue;
      }
      const auto q = quantity_of(static_cast<Signal>(s));
      Event e{at.t_s, at.cycle,
              f == Fault::none ? EventKind::signal_valid : EventKind::signal_invalid,
              static_cast<std::uint8_t>(ch), q};
      e.fault = f;
      e.value = y.value(static_cast<Signal>(s));
      emit(e);
      c.fault[s] = f;
    }
    if (loop_closed(state_)) {
      for (std::size_t s = 0; s < kSignalCount; ++s) {
        if (c.config.uses(static_cast<Signal>(s)) && y.fault[s] != Fault::none) {
          trip({FaultCode::invalid_feedback, static_cast<std::uint8_t>(ch), at.t_s,
                y.value(static_cast<Signal>(s)), 0.0, quantity_of(static_cast<Signal>(s)),
                Action::interlock},
               at);
        }
      }
    }
  }
  estop_closed_ = sample.inputs.estop_closed;
  if (!estop_closed_) {
    trip({FaultCode::estop_open, 0, at.t_s, 0.0, 0.0, Quantity::force, Action::power_off}, at);
  }
}

Fault Supervisor::cross_check(ChannelState& c, const ChannelSample& y) noexcept {
  const ForceCrossCheck& x = c.config.force_cross_check;
  if (!x.enabled || !y.valid(Signal::pressure_a) || !y.valid(Signal::pressure_b)) {
    c.disagreeing = 0;
    return Fault::none;
  }
  const double hydraulic_N = x.area_a_m2 * y.pressure_a_Pa - x.area_b_m2 * y.pressure_b_Pa;
  c.disagreeing = std::abs(y.force_N - hydraulic_N) > x.tolerance_N ? c.disagreeing + 1 : 0;
  return c.disagreeing >= x.persistence ? Fault::disagrees : Fault::none;
}

bool Supervisor::active(ActiveWhen when) const noexcept {
  switch (when) {
    case ActiveWhen::always:
      return true;
    case ActiveWhen::hydraulics_on:
      return loop_closed(state_);
    case ActiveWhen::running:
      return state_ == StationState::running || state_ == StationState::stopping;
  }
  return true;
}

Action Supervisor::evaluate(std::size_t ch, Quantity q, double value, Stamp at) noexcept {
  Action worst = Action::none;
  for (auto& d : channels_[ch].detectors) {
    const LimitSpec& spec = d.spec();
    if (spec.quantity != q) continue;
    if (!active(spec.when)) {
      // Outside its states the watched condition does not exist (a tracking error with the
      // loop open, a supply minimum with the hydraulics off): a latched trip is over.
      d.idle();
      if (d.latched()) {
        d.clear();
        Event e{at.t_s, at.cycle, EventKind::limit_rearmed, static_cast<std::uint8_t>(ch), q};
        e.action = spec.action;
        emit(e);
      }
      continue;
    }
    if (!std::isfinite(value)) {
      d.idle();
      continue;
    }
    const auto out = d.update(value);
    if (out.rearmed) {
      Event e{at.t_s, at.cycle, EventKind::limit_rearmed, static_cast<std::uint8_t>(ch), q};
      e.value = value;
      e.action = spec.action;
      emit(e);
    }
    if (!out.tripped) continue;
    Event e{at.t_s, at.cycle, EventKind::limit_tripped, static_cast<std::uint8_t>(ch), q};
    e.value = value;
    e.limit = out.limit;
    e.action = spec.action;
    emit(e);
    if (faults(spec.action)) {
      trip({FaultCode::limit, static_cast<std::uint8_t>(ch), at.t_s, value, out.limit, q,
            spec.action},
           at);
    }
    if (more_severe(spec.action, worst)) worst = spec.action;
  }
  return worst;
}

Action Supervisor::check_measured(std::size_t ch, const ChannelSample& y, double tracking_error,
                                  Stamp at) noexcept {
  Action worst = Action::none;
  const auto keep = [&worst](Action a) {
    if (more_severe(a, worst)) worst = a;
  };
  for (std::size_t s = 0; s < kSignalCount; ++s) {
    // An invalid value says nothing about the quantity; the validity checks handle it.
    const auto signal = static_cast<Signal>(s);
    const double value = y.valid(signal) ? y.value(signal) : std::nan("");
    keep(evaluate(ch, quantity_of(static_cast<Signal>(s)), value, at));
  }
  const double velocity = y.valid(Signal::position) ? y.velocity_mps : std::nan("");
  keep(evaluate(ch, Quantity::velocity, velocity, at));
  keep(evaluate(ch, Quantity::tracking_error, tracking_error, at));
  return worst;
}

Action Supervisor::check_command(std::size_t ch, const ChannelCommand& u, Stamp at) noexcept {
  const Action a = evaluate(ch, Quantity::valve_command, u.valve_V, at);
  const Action b = evaluate(ch, Quantity::drive_speed, u.drive_speed_radps, at);
  return more_severe(a, b) ? a : b;
}

void Supervisor::trip(const Trip& t, Stamp at) noexcept {
  const bool first = !interlock_.faulted();
  interlock_.trip(t);
  if (!first) return;
  Event e{at.t_s, at.cycle, EventKind::fault_latched, t.channel, t.quantity};
  e.code = t.code;
  e.action = t.action;
  e.value = t.value;
  e.limit = t.limit;
  emit(e);
  held_ = false;
  set_state(StationState::fault, at);
}

bool Supervisor::feedbacks_valid() const noexcept {
  for (const auto& c : channels_) {
    for (std::size_t s = 0; s < kSignalCount; ++s) {
      if (c.config.uses(static_cast<Signal>(s)) && c.fault[s] != Fault::none) return false;
    }
  }
  return true;
}

Conditions Supervisor::conditions(bool outputs_revoked) const noexcept {
  Conditions c;
  c.estop_closed = estop_closed_;
  c.feedbacks_valid = feedbacks_valid();
  c.held = held_;
  c.trip_conditions_clear = !outputs_revoked && c.feedbacks_valid;
  for (const auto& ch : channels_) {
    for (const auto& d : ch.detectors) {
      if (d.latched() && faults(d.spec().action)) c.trip_conditions_clear = false;
    }
  }
  return c;
}

Decision Supervisor::request(Command command, Stamp at, bool outputs_revoked) noexcept {
  const StationState from = state_;
  const Decision d = decide(state_, command, conditions(outputs_revoked));
  Event e{at.t_s, at.cycle, d.accepted ? EventKind::command_accepted : EventKind::command_refused};
  e.command = command;
  e.from = from;
  e.to = d.accepted ? d.next : from;
  e.reason = d.accepted ? nullptr : d.reason.data();
  emit(e);
  if (!d.accepted) return d;
  if (command == Command::reset) interlock_.reset();
  if (command == Command::hold) held_ = true;
  if (command == Command::resume || command == Command::stop || command == Command::start) {
    held_ = false;
  }
  set_state(d.next, at);
  return d;
}

void Supervisor::stop_finished(Stamp at) noexcept {
  if (state_ == StationState::stopping) set_state(StationState::hydraulics_high, at);
}

void Supervisor::set_state(StationState next, Stamp at) noexcept {
  if (next == state_) return;
  Event e{at.t_s, at.cycle, EventKind::state_changed};
  e.from = state_;
  e.to = next;
  state_ = next;
  if (!loop_closed(next)) held_ = false;
  emit(e);
}

}  // namespace rig::safety
