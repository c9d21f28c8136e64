#pragma once
// The flight recorder: the last N full-rate telemetry Records kept in memory, frozen shortly
// after a trip so the run's last seconds before the fault can be dumped at full rate even when
// the telemetry file is decimated.
//
// RT: record() every cycle copies the record into a pre-allocated ring. trigger() on a trip:
// the recorder keeps recording post_trigger records more, then freezes (stops overwriting).
// The frozen window is therefore the N - post records up to the trigger and the post records
// after it. A trigger while post-triggering or frozen is ignored: the first trip's window is
// the one kept (later trips are usually its consequences; the telemetry file has everything).
// Non-RT: frozen(), dump() the window as CSV, then rearm().
//
// Memory ordering: phase_ is the hand-over. While not frozen only the RT thread writes the ring
// and phase_; it publishes frozen with a release store after its last ring write, and the
// dumper reads phase_ with acquire before reading the ring, so it sees every slot complete.
// While frozen only the dumper writes phase_: rearm() is the only way back, a release store
// after its last ring read, and record() loads phase_ with acquire, so the RT's next writes
// cannot overtake the dump's reads. Records arriving while frozen are not kept; after a rearm
// the window restarts empty, so it never spans the gap.
//
// YAML:
//   flight_recorder:
//     seconds: 10           # window length (N = seconds / loop period records, ~1 kB each)
//     post_trigger_s: 0.2   # kept after the trigger; less than seconds

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "rig/config.hpp"
#include "rig/status.hpp"
#include "telemetry/columns.hpp"
#include "telemetry/record.hpp"

namespace rig::telemetry {

struct FlightRecorderConfig {
  double seconds = 10.0;
  double post_trigger_s = 0.05;  // must fit in run.post_fault_s (checked at load)
};

// Non-RT. `r` is the flight_recorder map; calls r.done().
FlightRecorderConfig read_flight_recorder_config(config::Reader& r);

class FlightRecorder {
 public:
  // Non-RT. Allocates (and touches) capacity records; throws std::invalid_argument unless
  // 0 <= post_trigger_records < capacity.
  FlightRecorder(std::size_t capacity, std::size_t post_trigger_records);
  // N = round(seconds / period_s), post = round(post_trigger_s / period_s).
  FlightRecorder(const FlightRecorderConfig& config, double period_s);

  // RT thread only.
  void record(const Record& r) noexcept;
  void trigger() noexcept;

  // Any thread.
  [[nodiscard]] bool frozen() const noexcept {
    return phase_.load(std::memory_order_acquire) == Phase::frozen;
  }
  // Non-RT, while frozen: the window oldest first (a copy; allocates).
  [[nodiscard]] std::vector<Record> window() const;
  // Non-RT, while frozen: writes the window as CSV (a "# flight_recorder ..." comment line, the
  // telemetry header, one row per record oldest first). Fails when not frozen or on I/O errors.
  SetupResult dump(const std::filesystem::path& csv, const Columns& columns) const;
  // Non-RT. Hands a frozen recorder back to the RT thread; false when it was not frozen.
  bool rearm() noexcept;

  [[nodiscard]] std::size_t capacity() const noexcept { return slots_.size(); }
  [[nodiscard]] std::size_t post_trigger_records() const noexcept { return post_; }

 private:
  enum class Phase : std::uint8_t { armed, post_trigger, frozen };
  static_assert(std::atomic<Phase>::is_always_lock_free);

  void freeze() noexcept;

  std::vector<Record> slots_;
  std::size_t post_;
  std::atomic<Phase> phase_{Phase::armed};

  // RT-owned; read by the dumper only while frozen (published by the release of frozen).
  std::size_t next_ = 0;                   // slot the next record goes to
  std::size_t filled_ = 0;                 // valid slots, at most capacity
  std::size_t post_left_ = 0;              // records still to keep after the trigger
  bool rearmed_ = false;                   // RT saw frozen last time: restart the window on armed
  bool trigger_after_record_ = false;      // the trigger came after at least one record
  std::uint64_t trigger_after_cycle_ = 0;  // cycle of the last record before the trigger
};

}  // namespace rig::telemetry
