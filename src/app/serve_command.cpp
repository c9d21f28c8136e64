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
#include "app/rig_setup.hpp"
#include "app/serve_bridge.hpp"
#include "rt/clock.hpp"
#include "safety/event_log.hpp"
#include "safety/heartbeat_monitor.hpp"
#include "safety/systemd_notify.hpp"
#include "telemetry/columns.hpp"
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

int serve_command(const ServeOptions& options) {
  RigSetup setup = load_rig(options.config, {});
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
  setup.clock = ClockKind::real_time;  // a daemon drives a rig in real time, whatever run says

  if (const auto opened = setup.backend->open(); !opened) {
    setup.backend->close();
    spdlog::error("cannot open the {} backend: {}", setup.backend->name(), opened.reason);
    return kExitHal;
  }
  setup.backend->safe();

  const std::filesystem::path out = std::filesystem::path(setup.out_dir) / utc_stamp();
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  std::vector<std::string> names;
  for (const auto& c : setup.channels) names.push_back(c.name);

  telemetry::Writer writer(telemetry_columns(setup), setup.telemetry.ring_records,
                           setup.telemetry.decimation);
  safety::EventLog events(4096);
  safety::EventLogWriter event_writer(0);  // a daemon keeps no copy (events.jsonl has them all)
  EventFeed feed;
  ServeBridge bridge(events, setup.loop.period_s, setup.channels.size());
  StaticStatus info{
      setup.source, std::string(setup.backend->name()), setup.loop.period_s, out.string(), {}};
  for (const auto& c : setup.channels) {
    info.channels.push_back(
        {c.name, std::string(c.controller->type()), c.controlled, c.safety.limits});
  }
  info.tests = setup.plan.tests;
  ControlServer server(bridge, feed, info,
                       {[&] { return writer.written(); }, [&] { return writer.dropped(); },
                        [&] { return events.dropped(); }});
  const auto fail = [&](int code, const std::string& what) {
    spdlog::error("{}", what);
    server.close();
    event_writer.stop();
    writer.stop();
    setup.backend->safe();
    setup.backend->close();
    return code;
  };
  if (const auto s = writer.start(out / "telemetry.csv", {"rigd serve", "config: " + setup.source});
      !s) {
    return fail(kExitIo, "cannot write telemetry: " + s.reason);
  }
  if (const auto s = event_writer.start(events, out / "events.jsonl", names,
                                        [&feed, &names](const safety::Event& e) {
                                          log_event(e, names);
                                          feed.add(safety::event_json(e, names));
                                        });
      !s) {
    return fail(kExitIo, "cannot write events: " + s.reason);
  }
  if (const auto s = server.open(serve); !s) {
    return fail(kExitConfig, "control socket " + serve.socket_path + ": " + s.reason);
  }

  rt::RunPlan plan = setup.plan;
  plan.duration_s = 1e300;  // a served test runs until the operator stops it
  safety::OutputGate gate;
  safety::Heartbeat heartbeat;
  rt::CycleIo io;
  io.events = &bridge;  // the bridge forwards to the event log and feeds the writer
  bridge.set_telemetry(&writer);
  io.gate = &gate;
  io.heartbeat = &heartbeat;
  rt::Cycle cycle(
      *setup.backend, setup.channels, io, plan,
      std::vector<telemetry::Window>(setup.channels.size(), telemetry::Window{0.0, 1e300, false}));
  cycle.set_hook(&bridge);
  rt::MonotonicClock clock;
  rt::Loop loop(setup.loop, clock, cycle);
  bridge.set_loop(loop);
  safety::HeartbeatMonitor monitor;
  if (const auto s = monitor.start(
          heartbeat, gate, *setup.backend, setup.watchdog,
          [](const safety::StallInfo& st) {
            spdlog::critical("RT loop stalled for {:.3f} s: outputs revoked (safe)", st.silent_s);
          });
      !s) {
    return fail(kExitHal, "cannot start the heartbeat watchdog: " + s.reason);
  }

  g_bridge.store(&bridge);
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGTERM, &sa, nullptr);
  ::sigaction(SIGINT, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);

  std::atomic<bool> configured{false};
  std::atomic<bool> finished{false};
  SetupResult realtime = SetupResult::success();
  rt::RealtimeOutcome outcome;
  std::thread rt_thread([&] {
    realtime = rt::apply_realtime(setup.loop.realtime, outcome);
    configured.store(true, std::memory_order_release);
    if (realtime) loop.run();
    finished.store(true, std::memory_order_release);
  });
  while (!configured.load(std::memory_order_acquire)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  for (const auto& w : outcome.warnings) spdlog::warn("real-time: {}", w);
  // READY once the loop holds the outputs in SAFE and the socket takes clients.
  while (realtime && bridge.status_version() == 0 && !finished.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  int code = kExitOk;
  if (!realtime) {
    spdlog::error("real-time set-up refused: {}", realtime.reason);
    code = kExitRealtime;
  } else {
    spdlog::info("serving {} on {} ({} channel(s), {} backend, telemetry in {})", setup.source,
                 serve.socket_path, setup.channels.size(), setup.backend->name(), out.string());
    safety::systemd::notify_ready();
    server.run([&] { return !finished.load(std::memory_order_acquire); });
  }
  safety::systemd::notify_stopping();
  rt_thread.join();
  g_bridge.store(nullptr);
  monitor.stop();
  server.close();
  event_writer.stop();
  writer.stop();
  setup.backend->safe();
  setup.backend->close();
  spdlog::info("stopped in {}; outputs safe", safety::name(cycle.state()));
  return code;
}

}  // namespace rig::app
