#pragma once
// metrics.json of a run: the performance indexes of every channel (the first channel's also at
// the top level, for the one-channel tests the papers report), loop statistics and faults.

#include "app/rig_setup.hpp"
#include "app/run.hpp"
#include "rig/status.hpp"

namespace rig::app {

std::string metrics_json(const RunResult& result, const RigSetup& setup);
SetupResult write_metrics_json(const RunResult& result, const RigSetup& setup);

}  // namespace rig::app
