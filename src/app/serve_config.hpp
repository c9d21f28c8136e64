#pragma once
// The `serve:` map of a rig file: how `rigd serve` exposes its control socket and how much it
// logs. Every key is optional:
//
//   serve:
//     socket:
//       path: /run/rigd/rigd.sock   # --socket overrides it
//       mode: "0660"                # octal permission bits of the socket file
//       group: rigd                 # the socket's group; "" = the daemon's own group
//       operators_group: rigd-operators  # may move the actuator; "" = root and rigd's uid only
//     log_level: info               # trace|debug|info|warn|error; --log-level overrides it
//
// Groups are names here; serve resolves them at start-up and refuses to start on one that does
// not exist (naming it), rather than silently leaving the socket open or closed to everyone.

#include <cstdint>
#include <string>

#include "rig/config.hpp"

namespace rig::app {

enum class LogLevel : std::uint8_t { trace, debug, info, warn, error };

struct ServeConfig {
  std::string socket_path = "/run/rigd/rigd.sock";
  std::uint32_t socket_mode = 0660;
  std::string socket_group;
  std::string operators_group;
  LogLevel log_level = LogLevel::info;
};

// Non-RT. Reads the `serve` map; calls done().
ServeConfig read_serve_config(config::Reader& r);
// "trace" ... "error" -> the level; false for anything else.
bool parse_log_level(const std::string& text, LogLevel& out);

}  // namespace rig::app
