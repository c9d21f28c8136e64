#pragma once
// metrics.json: the summary of one run, written once at the end (non-RT).
//
// {
//   "controller": "tvcrc", "rig": "...", "duration_s": 20, "cycles": 20000, "overruns": 0,
//   "dropped_records": 0,
//   "pe": .., "rmse": .., "mean_abs": .., "std_abs": .., "unit": "N", "samples": ..,
//                                             <- channel 0's indexes (paper 000 / 001 names)
//   "window": {"start_s": .., "end_s": .., "whole_run_fallback": false},
//   "latency_us": {"count", "p50", "p99", "p99_9", "max", "mean"}, "compute_us": {same},
//   "channels": [{"name", "controller", "unit", "samples", "non_finite", "pe", "rmse",
//                 "mean_abs", "std_abs", "t_pe_s"}, ...],
//   "faults": [{"t_s", "code", "message", "detail"}, ...],  <- "detail" only when the backend
//                                             said why it failed (Backend::fault_detail())
//   "info": {"key": "value", ...}             <- free-form (config hash, versions)
// }
// Numbers that are NaN or infinite (no sample in the window, an unbounded window end) are null.

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "rig/status.hpp"
#include "telemetry/histogram.hpp"
#include "telemetry/metrics.hpp"
#include "telemetry/window.hpp"

namespace rig::telemetry {

struct DurationSummary {
  std::uint64_t count = 0;
  double p50 = 0.0;
  double p99 = 0.0;
  double p99_9 = 0.0;
  double max = 0.0;
  double mean = 0.0;
};
[[nodiscard]] DurationSummary summarize(const Histogram& h) noexcept;

struct ChannelReport {
  std::string name;
  std::string controller;
  std::string unit;  // of the controlled variable: "N" or "m"
  Metrics metrics;
};

struct FaultReport {
  // Not an aggregate, so that {t_s, code, message} without a detail stays warning-free.
  FaultReport() = default;
  FaultReport(double t, std::string c, std::string m, std::string d = {})
      : t_s(t), code(std::move(c)), message(std::move(m)), detail(std::move(d)) {}

  double t_s = 0.0;
  std::string code;  // the fault code's name, e.g. "force_limit"
  std::string message;
  std::string detail;  // the backend's reason (RunResult::hal_detail); not written when empty
};

struct RunReport {
  std::string controller;  // channel 0's controller type
  std::string rig;
  double duration_s = 0.0;
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;
  std::uint64_t dropped_records = 0;
  Window window;
  DurationSummary latency_us;
  DurationSummary compute_us;
  std::vector<ChannelReport> channels;
  std::vector<FaultReport> faults;
  std::vector<std::pair<std::string, std::string>> info;
};

[[nodiscard]] std::string to_json(const RunReport& report);
// Writes to `path` through a temporary file in the same folder and a rename, so that a reader
// never sees a half-written report.
SetupResult write_json(const std::filesystem::path& path, const RunReport& report);

}  // namespace rig::telemetry
