#pragma once
// rigd's command line: `rigd run ...`, `rigd check-config FILE...`, `rigd --help`.

#include <optional>
#include <string>
#include <vector>

namespace rig::app {

struct RunOptions {
  std::optional<std::string> config;  // absent: the embedded default
  std::optional<double> duration_s;
  std::optional<std::string> clock;  // virtual | real
  std::optional<std::string> out_dir;
  std::vector<std::string> overrides;  // --set key.path=value
  bool quiet = false;                  // no status line
};

// Parses `rigd run` arguments (after "run"). Returns an error message on bad usage.
std::optional<std::string> parse_run_options(const std::vector<std::string>& args, RunOptions& out);

int main_entry(int argc, char** argv);
std::string usage();

}  // namespace rig::app
