#pragma once
#include <string>

#include "app/rig_setup.hpp"
#include "app/run.hpp"

namespace rig::app {

// The human summary of a run: metrics table, loop statistics, faults, where the files went.
// The latched fault in one line: what, which channel (and quantity), value and limit.
std::string describe_trip(const RunResult& r);

std::string summary_text(const RunResult& result, const RigSetup& setup);

}  // namespace rig::app
