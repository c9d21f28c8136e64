#include "app/run.hpp"

#include <chrono>
#include <memory>
#include <thread>

#include "app/exit_codes.hpp"
#include "app/metrics_report.hpp"
#include "rt/clock.hpp"
#include "telemetry/columns.hpp"
#include "telemetry/writer.hpp"

namespace rig::app {

namespace {

telemetry::Columns make_columns(const RigSetup& setup) {
  std::vector<telemetry::ChannelLayout> layout;
  for (const auto& c : setup.channels) {
    telemetry::ChannelLayout l{c.name, c.controlled, {}};
    for (const auto name : c.controller->internal_names()) l.internal_names.emplace_back(name);
    layout.push_back(std::move(l));
  }
  return telemetry::Columns(std::move(layout));
}

std::vector<std::string> header_comments(const RigSetup& setup) {
  std::vector<std::string> lines{"rigd " + std::string("0.1.0"), "config: " + setup.source};
  if (!setup.description.empty()) lines.push_back("rig: " + setup.description);
  lines.push_back("backend: " + std::string(setup.backend->name()));
  lines.push_back("period_s: " + std::to_string(setup.loop.period_s));
  for (const auto& c : setup.channels) {
    lines.push_back("channel " + c.name + ": controller " + std::string(c.controller->type()));
  }
  return lines;
}

}  // namespace

RunResult run_rig(RigSetup& setup, const ProgressFn& progress, const std::atomic<bool>* abort,
                  const WarnFn& warn) {
  RunResult result;
  const std::filesystem::path out = setup.out_dir;
  result.telemetry_csv = out / "telemetry.csv";
  result.metrics_json = out / "metrics.json";

  if (const auto opened = setup.backend->open(); !opened) {
    result.exit_code = kExitHal;
    result.error =
        "cannot open the " + std::string(setup.backend->name()) + " backend: " + opened.reason;
    return result;
  }

  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  telemetry::Writer writer(make_columns(setup), setup.telemetry.ring_records,
                           setup.telemetry.decimation);
  if (const auto started = writer.start(result.telemetry_csv, header_comments(setup)); !started) {
    setup.backend->close();
    result.exit_code = kExitIo;
    result.error = "cannot write telemetry: " + started.reason;
    return result;
  }

  std::vector<telemetry::Window> windows;
  for (const auto& c : setup.channels) {
    windows.push_back(telemetry::resolve_window(setup.metrics.window, setup.plan.duration_s,
                                                c.reference->period_s()));
  }
  rt::Cycle cycle(*setup.backend, setup.channels, &writer, setup.plan, windows);
  std::unique_ptr<rt::Clock> clock;
  if (setup.clock == ClockKind::virtual_time) {
    clock = std::make_unique<rt::VirtualClock>();
  } else {
    clock = std::make_unique<rt::MonotonicClock>();
  }
  rt::Loop loop(setup.loop, *clock, cycle);

  std::atomic<bool> configured{false};
  std::atomic<bool> finished{false};
  SetupResult realtime = SetupResult::success();
  rt::RealtimeOutcome outcome;
  std::thread rt_thread([&] {
    // Virtual time runs flat out: taking SCHED_FIFO for it would starve the machine for nothing.
    if (setup.clock == ClockKind::real_time) {
      realtime = rt::apply_realtime(setup.loop.realtime, outcome);
    }
    configured.store(true, std::memory_order_release);  // outcome is final from here on
    if (realtime) loop.run();
    finished.store(true, std::memory_order_release);
  });
  const double total_s = setup.plan.duration_s + setup.plan.fade_s;
  bool warned = false;
  while (!finished.load(std::memory_order_acquire)) {
    if (!warned && configured.load(std::memory_order_acquire)) {
      if (warn) {
        for (const auto& w : outcome.warnings) warn(w);
      }
      warned = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (abort != nullptr && abort->load()) loop.request_abort();
    if (progress) progress(loop.progress_t_s(), total_s);
  }
  rt_thread.join();
  writer.stop();
  setup.backend->safe();
  setup.backend->close();

  result.warnings = outcome.warnings;
  if (!realtime) {
    result.exit_code = kExitRealtime;
    result.error = realtime.reason;
    return result;
  }
  result.stats = loop.stats();
  result.trip = cycle.interlock().first_trip();
  result.duration_s = cycle.last_sample().t_s;
  result.records_written = writer.written();
  result.dropped_records = writer.dropped();
  result.final_command = cycle.last_command();
  for (std::size_t i = 0; i < setup.channels.size(); ++i) {
    const auto& c = setup.channels[i];
    result.channels.push_back({c.name, std::string(c.controller->type()), c.controlled,
                               cycle.metrics(i).result(), cycle.metrics(i).window(),
                               std::string(c.controller->latched_warning())});
  }

  if (result.trip.code == safety::FaultCode::hal_read ||
      result.trip.code == safety::FaultCode::hal_write) {
    result.exit_code = kExitHal;
  } else if (result.trip.code != safety::FaultCode::none) {
    result.exit_code = kExitFault;
  }
  if (writer.write_failed()) {
    // The run itself was fine, but its record is not whole: say so rather than exit 0.
    if (result.exit_code == kExitOk) result.exit_code = kExitIo;
    result.error = "telemetry: writing " + result.telemetry_csv.string() + " failed";
  }
  if (const auto written = write_metrics_json(result, setup); !written) {
    if (result.exit_code == kExitOk) result.exit_code = kExitIo;
    result.error = written.reason;
  }
  return result;
}

}  // namespace rig::app
