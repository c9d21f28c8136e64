#pragma once
#include <string>

#include "app/rig_setup.hpp"
#include "app/run.hpp"

namespace rig::app {

// The human summary of a run: metrics table, loop statistics, faults, where the files went.
// The latched fault in one line: what, which channel (and quantity), value and limit.
std::string describe_trip(const RunResult& r);

std::string summary_text(const RunResult& result, const RigSetup& setup);

// "1.00..3.00 s" of a metrics window as far as a run that ended at `run_end_s` filled it; a run
// that ended before the window opened says so (its metrics have no samples).
std::string window_text(const telemetry::Window& w, double run_end_s);

}  // namespace rig::app
