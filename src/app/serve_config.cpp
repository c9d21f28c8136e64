#include "app/serve_config.hpp"

namespace rig::app {

namespace {

// The backing array of a namespace-scope initializer_list lives as long as the list.
const std::initializer_list<std::pair<std::string_view, LogLevel>> kLevels{
    {"trace", LogLevel::trace},
    {"debug", LogLevel::debug},
    {"info", LogLevel::info},
    {"warn", LogLevel::warn},
    {"error", LogLevel::error}};

}  // namespace

bool parse_log_level(const std::string& text, LogLevel& out) {
  for (const auto& [name, level] : kLevels) {
    if (text == name) {
      out = level;
      return true;
    }
  }
  return false;
}

ServeConfig read_serve_config(config::Reader& r) {
  ServeConfig c;
  if (auto s = r.optional_child("socket")) {
    c.socket_path = s->text("path", c.socket_path);
    if (c.socket_path.empty()) s->error("path", "must not be empty");
    // sockaddr_un::sun_path is 108 bytes including the terminating NUL.
    if (c.socket_path.size() > 107) s->error("path", "is longer than a Unix socket path can be");
    const std::string mode = s->text("mode", "0660");
    std::uint32_t bits = 0;
    bool ok = !mode.empty() && mode.size() <= 4;
    for (const char ch : mode) {
      if (ch < '0' || ch > '7') ok = false;
      bits = bits * 8 + static_cast<std::uint32_t>(ch - '0');
    }
    if (!ok || bits > 0777) {
      s->error("mode", "must be octal permission bits such as \"0660\", got '" + mode + "'");
    } else {
      c.socket_mode = bits;
    }
    c.socket_group = s->text("group", "");
    c.operators_group = s->text("operators_group", "");
    s->done();
  }
  c.log_level = r.choice<LogLevel>("log_level", kLevels, LogLevel::info);
  r.done();
  return c;
}

}  // namespace rig::app
