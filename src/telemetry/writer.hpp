#pragma once
// The telemetry file writer: the RT loop push()es one Record per cycle into an SPSC ring; a
// non-RT thread drains the ring into a CSV file.
//
// File layout: optional comment lines "# key=value" (config hash, rig, controller, ...), then the
// header row (Columns::header()), then one row per written record.
//
// Drain strategy: the thread pops every record available, formats them into a 256 KiB batch
// buffer and fwrite()s the batch when it is full or when the ring runs empty; on empty it also
// fflush()es (so `tail -f` and a crash keep everything up to the last ~2 ms) and sleeps 2 ms.
// At 1 kHz that is ~2 records per wake-up and the ring stays nearly empty; the ring only has to
// absorb disk stalls (65536 records ride out a 65 s stall at 1 kHz).
//
// No loss on stop: stop() tells the thread to finish, and the thread exits only after a final
// drain that finds the ring empty, then flushes and closes the file. Records pushed before
// stop() are therefore all written (call stop() after the RT loop has pushed its last record --
// after a fault too, so the file holds everything up to the fault). Records that find the ring
// full are not written and are counted in dropped(); pushes after stop() count as dropped too.
// Records pushed before start() wait in the ring and are written once the thread runs.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "rig/status.hpp"
#include "telemetry/columns.hpp"
#include "telemetry/record.hpp"
#include "telemetry/spsc_ring.hpp"

namespace rig::telemetry {

class Writer {
 public:
  // Non-RT. Allocates the ring (ring_capacity records, rounded up to a power of two) and the
  // row/batch buffers. decimation n >= 1 keeps the 1st, (n+1)th, ... pushed record.
  Writer(Columns columns, std::size_t ring_capacity, std::size_t decimation = 1);
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Non-RT. Creates the file's folder if needed, writes the comment block and the header, and
  // starts the drain thread. A comment is "key=value"; newlines in it are replaced by spaces.
  SetupResult start(const std::filesystem::path& csv,
                    std::vector<std::string> header_comments = {});
  // RT, producer thread only. Never blocks. Applies decimation (a skipped record returns true);
  // false when the record was dropped because the ring is full or the writer is stopped.
  bool push(const Record& record) noexcept;
  // Non-RT. Drains everything pushed so far, flushes, closes, joins. Idempotent.
  void stop();

  [[nodiscard]] std::uint64_t dropped() const noexcept {
    return dropped_.load(std::memory_order_relaxed);
  }
  [[nodiscard]] std::uint64_t written() const noexcept {
    return written_.load(std::memory_order_relaxed);
  }
  // True once a write to the file failed (disk full...); the thread keeps draining so the RT
  // side never sees a full ring because of it.
  [[nodiscard]] bool write_failed() const noexcept {
    return write_failed_.load(std::memory_order_relaxed);
  }
  [[nodiscard]] bool running() const noexcept { return thread_.joinable(); }
  [[nodiscard]] const Columns& columns() const noexcept { return columns_; }
  [[nodiscard]] std::size_t ring_capacity() const noexcept { return ring_.capacity(); }

 private:
  void run();
  // Pops and formats every available record; returns how many.
  std::size_t drain();
  void flush_batch();

  Columns columns_;
  SpscRing<Record> ring_;
  std::size_t decimation_;
  std::size_t decimation_phase_ = 0;  // RT thread only

  std::vector<char> row_;
  std::vector<char> batch_;
  std::size_t batch_used_ = 0;
  std::size_t batch_rows_ = 0;
  std::FILE* file_ = nullptr;
  std::thread thread_;

  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> accepting_{true};
  std::atomic<bool> write_failed_{false};
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint64_t> written_{0};
};

}  // namespace rig::telemetry
