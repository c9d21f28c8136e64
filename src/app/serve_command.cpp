#include "app/serve_command.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/sinks/systemd_sink.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <thread>

#include "app/control_server.hpp"
#include "app/event_feed.hpp"
#include "app/exit_codes.hpp"
#include "app/rig_host.hpp"
#include "app/rig_setup.hpp"
#include "app/serve_bridge.hpp"
#include "rt/clock.hpp"
#include "safety/event_log.hpp"
#include "safety/heartbeat_monitor.hpp"
#include "safety/systemd_notify.hpp"
#include "telemetry/columns.hpp"
#include "telemetry/header.hpp"
#include "telemetry/json_writer.hpp"
#include "telemetry/writer.hpp"

namespace rig::app {

namespace {

std::atomic<ServeBridge*> g_bridge{nullptr};
static_assert(std::atomic<ServeBridge*>::is_always_lock_free);

extern "C" void on_stop_signal(int) {
  if (ServeBridge* b = g_bridge.load()) b->request_finish();
}

spdlog::level::level_enum spdlog_level(LogLevel l) {
  switch (l) {
    case LogLevel::trace:
      return spdlog::level::trace;
    case LogLevel::debug:
      return spdlog::level::debug;
    case LogLevel::info:
      return spdlog::level::info;
    case LogLevel::warn:
      return spdlog::level::warn;
    case LogLevel::error:
      return spdlog::level::err;
  }
  return spdlog::level::info;
}

// Under systemd (JOURNAL_STREAM names our stderr) records go to the journal with their
// priority as structured fields; elsewhere to stderr with colours.
void set_up_logging(LogLevel level) {
  spdlog::drop("rigd");
  std::shared_ptr<spdlog::logger> logger;
  if (std::getenv("JOURNAL_STREAM") != nullptr) {
    logger = std::make_shared<spdlog::logger>(
        "rigd", std::make_shared<spdlog::sinks::systemd_sink_mt>("rigd"));
  } else {
    logger = spdlog::stderr_color_mt("rigd");
  }
  logger->set_level(spdlog_level(level));
  spdlog::set_default_logger(logger);
}

std::string utc_stamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &tm);
  return buf;
}

void log_event(const safety::Event& e, const std::vector<std::string>& names) {
  using safety::EventKind;
  const bool bad = e.kind == EventKind::limit_tripped || e.kind == EventKind::fault_latched ||
                   e.kind == EventKind::signal_invalid || e.kind == EventKind::command_refused;
  spdlog::log(bad ? spdlog::level::warn : spdlog::level::info, "event: {}",
              safety::event_json(e, names));
}

}  // namespace

std::optional<std::string> parse_serve_options(const std::vector<std::string>& args,
                                               ServeOptions& out) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a != "--config" && a != "--log-level" && a != "--socket") {
      return "unknown option '" + a + "'";
    }
    if (i + 1 >= args.size()) return "option " + a + " needs a value";
    const std::string& v = args[++i];
    if (a == "--config") out.config = v;
    if (a == "--socket") out.socket_path = v;
    if (a == "--log-level") {
      LogLevel l{};
      if (!parse_log_level(v, l)) return "--log-level must be trace, debug, info, warn or error";
      out.log_level = v;
    }
  }
  if (out.config.empty()) return "--config FILE is required";
  return std::nullopt;
}

namespace {

std::atomic<bool> g_reload{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_hangup(int) {
  g_reload.store(true);
}

StaticStatus static_status(const ServedRig& rig, std::uint64_t generation) {
  const RigSetup& setup = rig.setup();
  StaticStatus info;
  info.config = setup.source;
  info.config_sha256 = setup.config_hash;
  info.sets = rig.source().sets;
  info.generation = generation;
  info.backend = std::string(setup.backend->name());
  info.period_s = setup.loop.period_s;
  info.telemetry_dir = rig.telemetry_file().parent_path().string();
  for (const auto& c : setup.channels) {
    info.channels.push_back(
        {c.name, std::string(c.controller->type()), c.controlled, c.safety.limits});
  }
  info.tests = setup.plan.tests;
  return info;
}

// reload's and set's reply: what was applied, and the message (every error or reason).
ControlServer::HandlerResult reply_of(const ConfigChange& change, const ServedRig& rig) {
  if (!change.ok) return {false, {}, change.code, change.message};
  telemetry::JsonWriter w;
  w.begin_object().field("applied", std::string_view(change.applied));
  w.field("message", std::string_view(change.message));
  w.field("sha256", std::string_view(rig.setup().config_hash));
  w.field("telemetry", rig.telemetry_file().string());
  w.end_object();
  return {true, protocol::members(w), {}, {}};
}

// The events.jsonl (and `events`) line of an applied change: not an RT event, so it has the
// wall-clock time instead of t_s and cycle.
std::string applied_event(const std::string& via, const ConfigChange& change, const RigHost& host) {
  telemetry::JsonWriter w;
  w.begin_object().field("utc", telemetry::utc_iso8601(std::chrono::system_clock::now()));
  w.field("kind", std::string_view("config_applied")).field("via", std::string_view(via));
  w.field("applied", std::string_view(change.applied));
  w.field("sha256", std::string_view(host.rig().setup().config_hash));
  w.field("generation", host.generation());
  w.key("sets").begin_array();
  for (const auto& set : host.rig().source().sets) w.value(std::string_view(set));
  w.end_array().field("telemetry", host.rig().telemetry_file().string());
  w.end_object();
  return protocol::one_line(w);
}

}  // namespace

int serve_command(const ServeOptions& options) {
  std::optional<ConfigSource> read = read_config_source(options.config);
  if (!read) {
    std::cerr << options.config << ": cannot open file\n";
    return kExitConfig;
  }
  ConfigSource source = std::move(*read);
  RigSetup setup = load_rig_text(source.text, source.file);
  if (!setup.ok()) {
    for (const auto& e : setup.errors) std::cerr << e.str() << "\n";
    return kExitConfig;
  }
  LogLevel level = setup.serve.log_level;
  if (options.log_level) (void)parse_log_level(*options.log_level, level);
  set_up_logging(level);
  ServeConfig serve = setup.serve;
  if (options.socket_path) serve.socket_path = *options.socket_path;
  if (setup.clock == ClockKind::virtual_time) {
    // load_rig chose the heartbeat watchdog's default for the clock the file names.
    spdlog::warn(
        "{}: run.clock is virtual, but serve runs on the real clock; the heartbeat "
        "watchdog keeps {} s (set watchdog.heartbeat_timeout_s, or run.clock: real)",
        setup.source, setup.watchdog.timeout_s);
  }
  std::vector<std::string> names;
  for (const auto& c : setup.channels) names.push_back(c.name);

  safety::EventLog events(4096);
  safety::EventLogWriter event_writer(0);  // a daemon keeps no copy (events.jsonl has them all)
  EventFeed feed;
  ServeBridge bridge(events, setup.loop.period_s, setup.channels.size());
  const std::filesystem::path out = std::filesystem::path(setup.out_dir) / utc_stamp();
  RigHost host(bridge, out);
  ControlServer server(
      bridge, feed, {},
      {[&] { return host.rig().records_written(); }, [&] { return host.rig().records_dropped(); },
       [&] { return events.dropped(); }});
  const auto fail = [&](int code, const std::string& what) {
    spdlog::error("{}", what);
    server.close();
    host.stop();
    event_writer.stop();
    return code;
  };
  // The socket first: a missing group or a busy path must not leave an empty session folder.
  if (const auto s = server.open(serve); !s) {
    return fail(kExitConfig, "control socket " + serve.socket_path + ": " + s.reason);
  }
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (const auto s = event_writer.start(events, out / "events.jsonl", names,
                                        [&feed, &names](const safety::Event& e) {
                                          log_event(e, names);
                                          feed.add(safety::event_json(e, names));
                                        });
      !s) {
    return fail(kExitIo, "cannot write events: " + s.reason);
  }

  g_bridge.store(&bridge);
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGTERM, &sa, nullptr);
  ::sigaction(SIGINT, &sa, nullptr);
  struct sigaction hup {};
  hup.sa_handler = on_hangup;
  sigemptyset(&hup.sa_mask);
  ::sigaction(SIGHUP, &hup, nullptr);
  std::signal(SIGPIPE, SIG_IGN);

  std::vector<std::string> warnings;
  const SetupResult up = host.start(std::move(source), std::move(setup), warnings);
  for (const auto& w : warnings) spdlog::warn("real-time: {}", w);
  int code = kExitOk;
  if (!up) {
    code = up.reason.starts_with("real-time") ? kExitRealtime : kExitHal;
    spdlog::error("{}", up.reason);
  } else {
    const ServedRig& rig = host.rig();
    server.set_info(static_status(rig, host.generation()));
    const auto record = [&](const std::string& via, const ConfigChange& change) {
      server.set_info(static_status(host.rig(), host.generation()));
      if (!change.ok || change.applied == "none") return;
      const std::string line = applied_event(via, change, host);
      event_writer.note(line);
      feed.add(line);
    };
    const auto changed = [&](const std::string& via, const ConfigChange& change) {
      record(via, change);
      return reply_of(change, host.rig());
    };
    server.on("reload", [&](const YAML::Node&) { return changed("reload", host.reload()); });
    server.on("set", [&](const YAML::Node& body) -> ControlServer::HandlerResult {
      std::string key, value;
      if (const auto err = protocol::text_arg(body, "key", key, true)) {
        return {false, {}, protocol::ErrorCode::bad_argument, *err};
      }
      if (const auto err = protocol::text_arg(body, "value", value, true)) {
        return {false, {}, protocol::ErrorCode::bad_argument, *err};
      }
      return changed("set", host.set(key, value));
    });
    spdlog::info("serving {} on {} ({} channel(s), {} backend, telemetry in {})",
                 rig.setup().source, serve.socket_path, rig.setup().channels.size(),
                 rig.setup().backend->name(), out.string());
    safety::systemd::notify_ready();
    server.run([&] {
      if (g_reload.exchange(false)) {
        const ConfigChange change = host.reload();
        record("SIGHUP", change);
        spdlog::log(change.ok ? spdlog::level::info : spdlog::level::warn, "SIGHUP: {}",
                    change.message);
      }
      return !host.rig().finished();
    });
  }
  safety::systemd::notify_stopping();
  bridge.request_finish();  // a loop that never started, or one still running, ends here
  host.stop();
  g_bridge.store(nullptr);
  server.close();
  event_writer.stop();
  const rt::Cycle* cycle = host.rig().cycle();
  spdlog::info("stopped in {}; outputs safe",
               cycle != nullptr ? safety::name(cycle->state()) : "SAFE");
  return code;
}

}  // namespace rig::app
