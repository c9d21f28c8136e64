#pragma once
// `rigd plot RUN_DIR [--out DIR]`: PNG figures of one run (reference and response, error,
// command, controller internals) drawn by rigd_plot.py with Debian's python3-matplotlib.

#include <string>
#include <vector>

namespace rig::app {

// `args` are the words after "plot". Runs /usr/bin/python3 rigd_plot.py run ARGS... in a child
// and returns its exit code (0 plots written, 2 bad input, 3 matplotlib missing), kExitUsage for
// a bad command line, or kExitIo when the script or the interpreter cannot be found or run.
int plot_command(const std::vector<std::string>& args);

// The rigd_plot.py this binary uses: beside the sources in a build tree, else where `cmake
// --install` put it (share/rigd); empty when neither exists.
std::string plot_script_path();

}  // namespace rig::app
