#pragma once
// metrics.json of a run (format: telemetry/metrics_json.hpp), from the run's result.

#include "app/rig_setup.hpp"
#include "app/run.hpp"
#include "telemetry/metrics_json.hpp"

namespace rig::app {

telemetry::RunReport make_report(const RunResult& result, const RigSetup& setup);
SetupResult write_metrics_json(const RunResult& result, const RigSetup& setup);

}  // namespace rig::app
