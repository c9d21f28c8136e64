#pragma once
#include "app/cli.hpp"

namespace rig::app {

// `rigd run`: load + validate, run, print the summary. Returns the process exit code.
int run_command(const RunOptions& options);

// The options as --set overrides: --duration, --clock and --out are shorthands for run.* keys,
// so they are validated exactly like the file.
std::vector<std::string> overrides_of(const RunOptions& options);

}  // namespace rig::app
