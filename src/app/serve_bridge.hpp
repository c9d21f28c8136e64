#pragma once
// The RT side of `rigd serve`: what crosses between the control socket's thread and the RT
// cycle, and nothing else.
//
//   socket thread --OperatorRequest--> SPSC queue --> RT: before_step() drains one per cycle and
//                                                      calls Cycle::command()
//   RT: the supervisor's command_accepted/command_refused event for it --> SPSC outcome queue
//   RT: every status_every cycles, after_step() publishes a StatusSnapshot through a seqlock
//   RT: while someone subscribes, every tap_every-th Record --> SPSC tap ring (decimated to at
//       most kTapRate_Hz, so the copy costs the RT thread ~nothing). The tap is fed here, not
//       from the telemetry writer's thread, because the writer has no consumer hook yet.
//   RT: the telemetry file's records: every cycle outside SAFE, one a second in SAFE (a daemon
//       idles in SAFE for days; at ~300 bytes a row, 1 kHz would be 1 GB an hour of nothing).
//
// The bridge is also the cycle's EventSink: it forwards every event to the event log and reads
// the decision of the operator command in flight from the supervisor's own report of it, so a
// refusal carries the supervisor's reason. Every RT member is noexcept, lock- and allocation-free.

#include <atomic>
#include <cstdint>

#include "app/seqlock.hpp"
#include "rig/signals.hpp"
#include "rt/cycle.hpp"
#include "rt/cycle_hook.hpp"
#include "rt/loop.hpp"
#include "safety/event.hpp"
#include "safety/interlock.hpp"
#include "telemetry/record.hpp"
#include "telemetry/spsc_ring.hpp"
#include "telemetry/writer.hpp"

namespace rig::app {

struct OperatorRequest {
  std::uint64_t token = 0;
  safety::Command command = safety::Command::stop;
  std::size_t test = rt::Cycle::kChannelReferences;  // start: the plan.tests index to run
};

struct CommandOutcome {
  std::uint64_t token = 0;
  safety::Command command = safety::Command::stop;
  bool accepted = false;
  safety::StationState from = safety::StationState::safe;
  safety::StationState to = safety::StationState::safe;
  const char* reason = nullptr;  // a string literal (the supervisor's), null when accepted
};

struct ChannelStatus {
  double reference = 0.0;  // target of the controlled variable (N or m)
  double measured = 0.0;   // the controlled variable
  double error = 0.0;
  double valve_V = 0.0;
  double drive_speed_radps = 0.0;
};

struct StatusSnapshot {
  safety::StationState state = safety::StationState::safe;
  bool held = false;
  bool faulted = false;
  safety::Trip trip;  // the latched first trip (code none when not faulted)
  double test_time_s = 0.0;
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;
  std::uint64_t skipped_ticks = 0;
  double latency_p50_us = 0.0;
  double latency_p99_us = 0.0;
  double latency_max_us = 0.0;
  double compute_p99_us = 0.0;
  double compute_max_us = 0.0;
  std::uint32_t channels = 0;
  std::size_t test = rt::Cycle::kChannelReferences;  // Cycle::test(): the last start's test
  std::array<ChannelStatus, kMaxChannels> ch{};
};

class ServeBridge final : public rt::CycleHook, public safety::EventSink {
 public:
  static constexpr double kTapRate_Hz = 200.0;

  // Non-RT. `forward` receives every event (the event log); `period_s` is the loop's.
  ServeBridge(safety::EventSink& forward, double period_s, std::size_t channels);

  // Non-RT, before a loop starts (the first, or one that replaces a finished one after a
  // reload in SAFE state): the loop whose stats the snapshots carry, its period and channel
  // count. Clears the RT side's state of the previous loop; queued requests stay queued.
  void attach(const rt::Loop& loop, double period_s, std::size_t channels) noexcept;
  // Non-RT, any time: where the records go (give the Cycle no writer of its own). A live retune
  // switches to a new file; the RT thread picks the new writer up at its next record.
  void set_telemetry(telemetry::Writer* writer) noexcept {
    writer_.store(writer, std::memory_order_release);
  }
  // Non-RT: cycles completed by the attached loop (a writer switched before the count moved on
  // twice is no longer used by the RT thread).
  [[nodiscard]] std::uint64_t steps() const noexcept {
    return steps_.load(std::memory_order_acquire);
  }

  // Non-RT: ends the loop at its next cycle if the station is SAFE, for a reload that needs SAFE
  // state; refused otherwise (the station may have left SAFE since the caller looked).
  enum class Restart : unsigned char { none, requested, accepted, refused };
  void request_restart() noexcept { restart_.store(Restart::requested, std::memory_order_release); }
  [[nodiscard]] Restart restart() const noexcept {
    return restart_.load(std::memory_order_acquire);
  }

  // --- the socket thread (the single producer / consumer of these queues) ---
  // False when the queue is full (a burst of 64 commands within one cycle).
  bool submit(const OperatorRequest& r) noexcept { return requests_.try_push(r); }
  bool poll_outcome(CommandOutcome& out) noexcept { return outcomes_.try_pop(out); }
  [[nodiscard]] StatusSnapshot status() const noexcept { return status_.load(); }
  [[nodiscard]] std::uint64_t status_version() const noexcept { return status_.version(); }
  void enable_tap(bool on) noexcept { tap_on_.store(on, std::memory_order_relaxed); }
  bool poll_tap(telemetry::Record& out) noexcept { return tap_.try_pop(out); }
  [[nodiscard]] std::uint64_t tap_dropped() const noexcept {
    return tap_dropped_.load(std::memory_order_relaxed);
  }

  // Any thread, async-signal-safe: depressurise (hydraulics_off, which the station accepts from
  // every state but FAULT) and end the loop once SAFE or FAULT.
  void request_finish() noexcept { finish_.store(true, std::memory_order_relaxed); }

  // --- RT (CycleHook, EventSink) ---
  void before_step(rt::Cycle& cycle) noexcept override;
  void after_step(const rt::Cycle& cycle, const telemetry::Record& record) noexcept override;
  [[nodiscard]] bool finished() const noexcept override { return finished_; }
  bool push(const safety::Event& e) noexcept override;

 private:
  void publish(const rt::Cycle& cycle, const telemetry::Record& record) noexcept;

  safety::EventSink& forward_;
  const rt::Loop* loop_ = nullptr;
  std::atomic<telemetry::Writer*> writer_{nullptr};
  std::size_t channels_;
  std::uint64_t status_every_ = 1;
  std::uint64_t tap_every_ = 1;
  std::uint64_t idle_every_ = 1;

  telemetry::SpscRing<OperatorRequest> requests_{64};
  telemetry::SpscRing<CommandOutcome> outcomes_{64};
  telemetry::SpscRing<telemetry::Record> tap_{256};
  Seqlock<StatusSnapshot> status_;
  std::atomic<bool> tap_on_{false};
  std::atomic<std::uint64_t> tap_dropped_{0};
  std::atomic<bool> finish_{false};
  std::atomic<Restart> restart_{Restart::none};
  // Written by the RT thread only (a plain load and store, no read-modify-write), reset by
  // attach(); read by steps().
  std::atomic<std::uint64_t> steps_{0};

  // RT thread only.
  bool in_flight_ = false;
  OperatorRequest current_;
  bool off_sent_ = false;
  bool finished_ = false;
  std::uint8_t last_state_ = 0;
};

}  // namespace rig::app
