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
  safety::Trip trip;        // code none = clean run
  double duration_s = 0.0;  // test time covered (s since arm)
  std::uint64_t records_written = 0;
  std::uint64_t dropped_records = 0;
  std::filesystem::path telemetry_csv;
  std::filesystem::path metrics_json;
  CommandSet final_command;  // what the HAL was last told (safe after every run)
};

// Called about every 100 ms on the calling thread while the loop runs (for a status line).
using ProgressFn = std::function<void(double t_s, double total_s)>;

// Called once on the calling thread, as soon as the RT thread is set up, with each real-time
// set-up warning (realtime: ignore), so the operator reads it before the run, not after.
using WarnFn = std::function<void(const std::string&)>;

// Runs `setup` (which must be ok()). `abort` may be set from a signal handler to stop early.
RunResult run_rig(RigSetup& setup, const ProgressFn& progress = {},
                  const std::atomic<bool>* abort = nullptr, const WarnFn& warn = {});

}  // namespace rig::app
