#pragma once
// The YAML header (telemetry/header.hpp) of a setup's telemetry file: `rigd run` and `rigd serve`
// write the same one, so every file names the configuration and hash its rows were made with.

#include <string>
#include <vector>

#include "app/rig_setup.hpp"
#include "telemetry/columns.hpp"

namespace rig::app {

[[nodiscard]] std::vector<std::string> telemetry_header(const RigSetup& setup,
                                                        const telemetry::Columns& columns);

}  // namespace rig::app
