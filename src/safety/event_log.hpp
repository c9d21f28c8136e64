#pragma once
// The supervisor's event log. RT side: EventLog, an SPSC ring of fixed-size Events the cycle
// push()es into. Non-RT side: EventLogWriter, a thread that drains the ring into events.jsonl
// (one JSON object per line, fflush()ed after every drain so a crash keeps them), keeps the
// first events in memory for the app (see "What is kept"), and hands each to an optional
// callback (the app dumps the flight recorder and prints on a trip).
//
// Line fields: always t_s, cycle, kind, channel (index), channel_name; then by kind
//   limit_tripped     quantity, value, limit, action
//   limit_rearmed     quantity, value
//   signal_invalid    quantity, fault, value
//   signal_valid      quantity
//   fault_latched     code, value, limit, action (quantity for limit and invalid_feedback)
//   state_changed     from, to
//   command_accepted  command, from, to
//   command_refused   command, from, reason
// Identifiers are the vocabulary's names (names.cpp); numbers are written in the shortest form
// that parses back to the same double, NaN and infinities as null.
//
// No loss on stop: stop() makes the thread finish with a drain that finds the ring empty, so
// every event pushed before stop() is written. An event that finds the ring full is counted in
// EventLog::dropped() (size the ring for the worst burst: every detector of every channel
// tripping in one cycle).
//
// What is kept: events.jsonl always has every event; events() is the app's in-memory copy, and
// it holds the first `keep_at_most` events drained (counting the rest in events_not_kept()). The
// first, not the last: its users (the `rigd run` summary counting sub-interlock limit events, the
// fault matrix looking for the first action after a fault's onset) read a run from its start, and a
// trip's cause is at the front, not among a fault storm's later repeats. `rigd run` keeps all
// (kKeepAll): its plan bounds the run, and its results must count every event. `rigd serve`
// keeps none: it runs for months, nobody reads events() there (the callback feeds the control
// socket), and a kept copy would grow without bound.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "rig/status.hpp"
#include "safety/event.hpp"
#include "telemetry/spsc_ring.hpp"

namespace rig::safety {

class EventLog final : public EventSink {
 public:
  // Non-RT. Allocates `capacity` slots (rounded up to a power of two).
  explicit EventLog(std::size_t capacity) : ring_(capacity) {}

  // RT, the one producer thread. False (and counted) when the ring is full.
  bool push(const Event& event) noexcept override {
    if (ring_.try_push(event)) return true;
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  // The one consumer thread (the writer).
  bool pop(Event& out) noexcept { return ring_.try_pop(out); }

  [[nodiscard]] std::uint64_t dropped() const noexcept {
    return dropped_.load(std::memory_order_relaxed);
  }
  [[nodiscard]] std::size_t capacity() const noexcept { return ring_.capacity(); }

 private:
  telemetry::SpscRing<Event> ring_;
  std::atomic<std::uint64_t> dropped_{0};
};

// One events.jsonl line for `e`, without the newline. `channel_names[i]` names channel i; a
// channel without a name gets "".
[[nodiscard]] std::string event_json(const Event& e, const std::vector<std::string>& channel_names);

class EventLogWriter {
 public:
  // Runs on the writer thread for every event, after its line is flushed.
  using Callback = std::function<void(const Event&)>;

  // keep_at_most for a writer whose events() must be every event.
  static constexpr std::size_t kKeepAll = static_cast<std::size_t>(-1);

  EventLogWriter() = default;
  // Keeps at most `keep_at_most` events for events() (see "What is kept"); 0 keeps none.
  explicit EventLogWriter(std::size_t keep_at_most) : keep_at_most_(keep_at_most) {}
  ~EventLogWriter();
  EventLogWriter(const EventLogWriter&) = delete;
  EventLogWriter& operator=(const EventLogWriter&) = delete;

  // Non-RT. Creates the folder if needed, truncates `jsonl` and starts draining `log`, which
  // must outlive stop().
  SetupResult start(EventLog& log, const std::filesystem::path& jsonl,
                    std::vector<std::string> channel_names, Callback on_event = {});
  // Non-RT. Writes everything pushed before the call, closes the file, joins. Idempotent.
  void stop();
  // Non-RT, any thread: a line of the file that is not an RT event (rigd serve's applied
  // reloads), one JSON object without its newline. Written by the writer thread at its next
  // drain, after the events drained with it; not kept for events() nor given to the callback.
  void note(std::string json_line);

  // Any thread: a copy of the kept events (the first keep_at_most drained), in push order.
  [[nodiscard]] std::vector<Event> events() const;
  // Any thread: events drained (and written) but not kept for events().
  [[nodiscard]] std::uint64_t events_not_kept() const;
  [[nodiscard]] std::size_t keep_at_most() const noexcept { return keep_at_most_; }
  [[nodiscard]] bool write_failed() const noexcept {
    return write_failed_.load(std::memory_order_relaxed);
  }
  [[nodiscard]] bool running() const noexcept { return thread_.joinable(); }

 private:
  void run();
  std::size_t drain();

  EventLog* log_ = nullptr;
  std::vector<std::string> channel_names_;
  Callback on_event_;
  std::FILE* file_ = nullptr;
  std::thread thread_;
  std::vector<Event> batch_;  // writer thread only

  std::size_t keep_at_most_ = kKeepAll;
  mutable std::mutex events_mutex_;
  std::vector<Event> events_;   // guarded by events_mutex_
  std::uint64_t not_kept_ = 0;  // guarded by events_mutex_

  std::mutex notes_mutex_;
  std::vector<std::string> notes_;  // guarded by notes_mutex_

  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> write_failed_{false};
};

}  // namespace rig::safety
