#pragma once
// One test run of a validated RigSetup: open the HAL, start telemetry, run the loop on its own
// thread (real-time set-up there, when on the real clock), then stop telemetry and collect the
// results. No printing here (run_command.cpp does that), so tests drive exactly this.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "app/rig_setup.hpp"
#include "rt/loop.hpp"
#include "safety/event.hpp"
#include "safety/interlock.hpp"
#include "telemetry/metrics.hpp"

namespace rig::app {

struct ChannelResult {
  std::string name;
  std::string controller;
  ControlledVariable controlled = ControlledVariable::force;
  telemetry::Metrics metrics;
  telemetry::Window window;
  std::string warning;  // the controller's latched warning, empty if none
};

struct RunResult {
  int exit_code = 0;
  std::string error;  // set when the run could not start or finish (HAL, real-time, I/O)
  std::vector<std::string> warnings;
  std::vector<ChannelResult> channels;
  rt::LoopStats stats;
  safety::Trip trip;  // code none = clean run
  // The backend's own account of its failure (Backend::fault_detail(), read after the loop
  // thread joined), e.g. "node 1: heartbeat lost (none for 0.58 s, limit 0.50 s)"; empty when
  // it has none.
  std::string hal_detail;
  double duration_s = 0.0;  // test time covered (s since arm)
  std::uint64_t records_written = 0;
  std::uint64_t dropped_records = 0;
  std::filesystem::path telemetry_csv;
  std::filesystem::path telemetry_mat;  // empty unless telemetry.format lists mat
  std::filesystem::path metrics_json;
  std::filesystem::path events_jsonl;
  std::filesystem::path flight_recording;  // empty when nothing tripped
  std::vector<safety::Event> events;
  std::uint64_t dropped_events = 0;
  safety::StationState final_state = safety::StationState::safe;
  bool rt_stalled = false;   // the heartbeat watchdog took the outputs
  CommandSet final_command;  // what the HAL was last told (safe after every run)
};

// Called about every 100 ms on the calling thread while the loop runs (for a status line).
using ProgressFn = std::function<void(double t_s, double total_s)>;

// Called once on the calling thread, as soon as the RT thread is set up, with each real-time
// set-up warning (realtime: ignore), so the operator reads it before the run, not after.
using WarnFn = std::function<void(const std::string&)>;

// Runs `setup` (which must be ok()).
RunResult run_rig(RigSetup& setup, const ProgressFn& progress = {}, const WarnFn& warn = {});

// Async-signal-safe, for the first SIGINT/SIGTERM: the run in progress (if any) ends the orderly
// way: a running test ramps down (STOPPING), the hydraulics go low and off, telemetry is flushed.
void request_finish() noexcept;
// Async-signal-safe, for the second signal and for the outermost error handler: the outputs of
// the run in progress go safe at once (the RT thread loses them) and the run ends in FAULT.
void emergency_stop() noexcept;

}  // namespace rig::app
