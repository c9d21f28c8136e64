#pragma once
// The whole rig file, read and validated in one pass: loop, HAL backend, channels (controller,
// reference, far-end motion, limits), run plan (with the named test profiles of `tests:`,
// app/test_profiles.hpp, built here), telemetry and metrics. Every error of the file
// is collected (file:line:column and key) before anything starts; a setup with errors is never
// run.

#include <memory>
#include <string>
#include <vector>

#include "app/serve_config.hpp"
#include "rig/config.hpp"
#include "rig/hal/backend.hpp"
#include "rt/channel.hpp"
#include "rt/cycle.hpp"
#include "rt/loop.hpp"
#include "safety/heartbeat_monitor.hpp"
#include "telemetry/columns.hpp"
#include "telemetry/flight_recorder.hpp"
#include "telemetry/telemetry_config.hpp"
#include "telemetry/window.hpp"

namespace rig::app {

enum class ClockKind : unsigned char { virtual_time, real_time };

struct RigSetup {
  std::string source;       // the file (or "<embedded>/sim.yaml")
  std::string description;  // `rig:` free text
  std::string config_hash;  // of the file's bytes and the overrides (telemetry/config_hash.hpp)
  rt::LoopConfig loop;
  rt::RunPlan plan;
  ClockKind clock = ClockKind::virtual_time;
  std::string out_dir = "runs/latest";
  telemetry::TelemetryConfig telemetry;
  telemetry::MetricsConfig metrics;
  safety::MonitorConfig watchdog;            // the RT heartbeat's non-RT monitor
  telemetry::FlightRecorderConfig recorder;  // the last seconds before a trip
  ServeConfig serve;                         // `rigd serve`'s socket and logging
  std::vector<rt::Channel> channels;
  std::unique_ptr<hal::Backend> backend;
  std::vector<config::Error> errors;  // empty = valid

  [[nodiscard]] bool ok() const noexcept { return errors.empty(); }
};

// Loads and validates; `overrides` are `--set key.path=value` strings, `node_overrides` whole
// subtrees from another file (a scenario variant's controller), applied before them.
RigSetup load_rig(const std::string& file, const std::vector<std::string>& overrides,
                  const std::vector<config::NodeOverride>& node_overrides = {});
// Loads and validates YAML text as if it were the file `name` (relative includes resolve against
// name's folder). The fuzzer and tests use it.
RigSetup load_rig_text(const std::string& text, const std::string& name,
                       const std::vector<std::string>& overrides = {});
// The configuration compiled into rigd (config/sim.yaml and the plant it names).
RigSetup load_embedded_default(const std::vector<std::string>& overrides);

// The telemetry columns of a setup's channels: each channel's signals and its controller's
// internals (`rigd run` and `rigd serve` record the same table).
telemetry::Columns telemetry_columns(const RigSetup& setup);

}  // namespace rig::app
