#pragma once
#include "app/cli.hpp"

namespace rig::app {

// `rigd run`: load + validate, run, print the summary. Returns the process exit code.
int run_command(const RunOptions& options);

// SIGINT/SIGTERM during a run: the first ends it the orderly way (request_finish), the second
// drives the outputs safe at once (emergency_stop). restore_default_signals undoes it.
void install_stop_signals();
void restore_default_signals();

// The options as --set overrides: --duration, --clock and --out are shorthands for run.* keys,
// so they are validated exactly like the file.
std::vector<std::string> overrides_of(const RunOptions& options);

}  // namespace rig::app
