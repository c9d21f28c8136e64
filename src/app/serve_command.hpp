#pragma once
// `rigd serve --config FILE [--log-level L] [--socket PATH]`: the daemon. Loads the rig file
// (errors: exit 2, as run), opens the HAL with its outputs safe, starts the loop on the real
// clock in SAFE with no run sequence, serves the control socket, and tells systemd READY=1 once
// clients can connect; the heartbeat monitor pets the watchdog while the RT loop beats.
// SIGTERM/SIGINT: hydraulics off, the loop ends, outputs safe, exit 0.
//
// Telemetry: one session per daemon start, out_dir/<UTC start time>/ (telemetry.csv,
// events.jsonl): every cycle outside SAFE, one record a second in SAFE (ServeBridge), then the
// configured telemetry.decimation.

#include <optional>
#include <string>
#include <vector>

namespace rig::app {

struct ServeOptions {
  std::string config;
  std::optional<std::string> log_level;
  std::optional<std::string> socket_path;
};

// Parses `rigd serve` arguments (after "serve"); an error message on bad usage.
std::optional<std::string> parse_serve_options(const std::vector<std::string>& args,
                                               ServeOptions& out);
int serve_command(const ServeOptions& options);

}  // namespace rig::app
