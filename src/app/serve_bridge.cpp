#include "app/serve_bridge.hpp"

#include <algorithm>
#include <cmath>

namespace rig::app {

namespace {

// Snapshots at 50 Hz: status and rigctl watch need no more, and a publish walks the latency
// histograms (2201 buckets each) for their percentiles.
constexpr double kStatusRate_Hz = 50.0;

std::uint64_t every(double period_s, double rate_Hz) {
  return static_cast<std::uint64_t>(std::max(1.0, std::round(1.0 / (period_s * rate_Hz))));
}

}  // namespace

ServeBridge::ServeBridge(safety::EventSink& forward, double period_s, std::size_t channels)
    : forward_(forward),
      channels_(channels),
      status_every_(every(period_s, kStatusRate_Hz)),
      tap_every_(every(period_s, kTapRate_Hz)),
      idle_every_(every(period_s, 1.0)) {}

void ServeBridge::attach(const rt::Loop& loop, double period_s, std::size_t channels) noexcept {
  loop_ = &loop;
  channels_ = channels;
  status_every_ = every(period_s, kStatusRate_Hz);
  tap_every_ = every(period_s, kTapRate_Hz);
  idle_every_ = every(period_s, 1.0);
  in_flight_ = false;
  off_sent_ = false;
  finished_ = false;
  steps_.store(0, std::memory_order_release);
  restart_.store(Restart::none, std::memory_order_release);
}

bool ServeBridge::push(const safety::Event& e) noexcept {
  const bool decision =
      e.kind == safety::EventKind::command_accepted || e.kind == safety::EventKind::command_refused;
  // The first decision on the command in flight is its own: Cycle applies the pending command
  // before anything else in the step can issue one (a limit's hold or stop comes later).
  if (in_flight_ && decision && e.command == current_.command) {
    in_flight_ = false;
    const bool accepted = e.kind == safety::EventKind::command_accepted;
    (void)outcomes_.try_push(
        {current_.token, e.command, accepted, e.from, accepted ? e.to : e.from, e.reason});
  }
  return forward_.push(e);
}

void ServeBridge::before_step(rt::Cycle& cycle) noexcept {
  if (finish_.load(std::memory_order_relaxed)) {
    const safety::StationState s = cycle.state();
    if (s == safety::StationState::safe || s == safety::StationState::fault) {
      finished_ = true;
    } else if (!off_sent_) {
      off_sent_ = true;
      cycle.command(safety::Command::hydraulics_off);
    }
    return;
  }
  if (restart_.load(std::memory_order_acquire) == Restart::requested) {
    const bool safe = cycle.state() == safety::StationState::safe;
    finished_ = safe;
    restart_.store(safe ? Restart::accepted : Restart::refused, std::memory_order_release);
    if (safe) return;
  }
  if (!in_flight_ && requests_.try_pop(current_)) {
    in_flight_ = true;
    cycle.command(current_.command, current_.test);
  }
}

void ServeBridge::after_step(const rt::Cycle& cycle, const telemetry::Record& record) noexcept {
  const std::uint64_t steps = steps_.load(std::memory_order_relaxed) + 1;
  steps_.store(steps, std::memory_order_release);
  if (in_flight_) {
    // Every request the supervisor judges is reported; this is a guard, not a path.
    in_flight_ = false;
    (void)outcomes_.try_push({current_.token, current_.command, false, cycle.state(), cycle.state(),
                              "the cycle did not judge the command"});
  }
  telemetry::Writer* writer = writer_.load(std::memory_order_acquire);
  if (writer != nullptr &&
      (cycle.state() != safety::StationState::safe || record.cycle % idle_every_ == 0)) {
    (void)writer->push(record);
  }
  if (tap_on_.load(std::memory_order_relaxed) && record.cycle % tap_every_ == 0) {
    if (!tap_.try_push(record)) tap_dropped_.fetch_add(1, std::memory_order_relaxed);
  }
  const bool changed =
      status_.version() == 0 || static_cast<std::uint8_t>(cycle.state()) != last_state_;
  if (changed || steps % status_every_ == 0) publish(cycle, record);
  last_state_ = static_cast<std::uint8_t>(cycle.state());
}

void ServeBridge::publish(const rt::Cycle& cycle, const telemetry::Record& record) noexcept {
  StatusSnapshot s;
  s.state = cycle.state();
  s.held = cycle.supervisor().held();
  s.faulted = cycle.interlock().faulted();
  s.trip = cycle.interlock().first_trip();
  s.test_time_s = cycle.test_time_s();
  if (loop_ != nullptr) {
    // Read on the thread that writes them: the loop's stats are the RT thread's own.
    const rt::LoopStats& st = loop_->stats();
    s.cycles = st.cycles;
    s.overruns = st.overruns;
    s.skipped_ticks = st.skipped_ticks;
    s.latency_p50_us = st.latency_us.percentile(50.0);
    s.latency_p99_us = st.latency_us.percentile(99.0);
    s.latency_max_us = st.latency_us.max();
    s.compute_p99_us = st.compute_us.percentile(99.0);
    s.compute_max_us = st.compute_us.max();
  }
  s.channels = static_cast<std::uint32_t>(channels_);
  s.test = cycle.test();
  for (std::size_t i = 0; i < channels_; ++i) {
    const telemetry::ChannelRecord& c = record.ch[i];
    s.ch[i] = {c.reference, c.reference - c.error, c.error, c.u.valve_V, c.u.drive_speed_radps};
  }
  status_.store(s);
}

}  // namespace rig::app
