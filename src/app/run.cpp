#include "app/run.hpp"

#include <chrono>
#include <memory>
#include <thread>

#include "app/exit_codes.hpp"
#include "app/metrics_report.hpp"
#include "app/telemetry_header.hpp"
#include "rt/clock.hpp"
#include "safety/event_log.hpp"
#include "safety/heartbeat_monitor.hpp"
#include "telemetry/columns.hpp"
#include "telemetry/flight_recorder.hpp"
#include "telemetry/mat_file.hpp"
#include "telemetry/writer.hpp"

namespace rig::app {

namespace {

// What the signal handlers reach while a run is in progress (null otherwise).
struct ActiveRun {
  rt::RunSequence* sequence;
  safety::OutputGate* gate;
  hal::Backend* backend;
  rt::Loop* loop;
};
std::atomic<ActiveRun*> g_active{nullptr};
static_assert(std::atomic<ActiveRun*>::is_always_lock_free);

std::vector<std::string> channel_names(const RigSetup& setup) {
  std::vector<std::string> names;
  for (const auto& c : setup.channels) names.push_back(c.name);
  return names;
}

}  // namespace

void request_finish() noexcept {
  if (ActiveRun* run = g_active.load()) run->sequence->finish();
}

void emergency_stop() noexcept {
  if (ActiveRun* run = g_active.load()) {
    run->gate->revoke(*run->backend, safety::FaultCode::operator_abort);
    run->loop->request_abort();
  }
}

RunResult run_rig(RigSetup& setup, const ProgressFn& progress, const WarnFn& warn) {
  RunResult result;
  const std::filesystem::path out = setup.out_dir;
  result.telemetry_csv = out / "telemetry.csv";
  result.metrics_json = out / "metrics.json";
  result.events_jsonl = out / "events.jsonl";

  if (const auto opened = setup.backend->open(); !opened) {
    setup.backend->close();  // what did open is safe; release it
    result.exit_code = kExitHal;
    result.error =
        "cannot open the " + std::string(setup.backend->name()) + " backend: " + opened.reason;
    return result;
  }

  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  telemetry::Writer writer(telemetry_columns(setup), setup.telemetry.ring_records,
                           setup.telemetry.decimation);
  if (const auto started =
          writer.start(result.telemetry_csv, telemetry_header(setup, writer.columns()));
      !started) {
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
  rt::RunSequence sequence(rt::sequence_plan(setup.plan));
  safety::OutputGate gate;
  safety::Heartbeat heartbeat;
  safety::EventLog events(4096);
  safety::EventLogWriter event_writer(safety::EventLogWriter::kKeepAll);  // results count all
  if (const auto started = event_writer.start(events, result.events_jsonl, channel_names(setup));
      !started) {
    writer.stop();
    setup.backend->close();
    result.exit_code = kExitIo;
    result.error = "cannot write events: " + started.reason;
    return result;
  }
  telemetry::FlightRecorder recorder(setup.recorder, setup.loop.period_s);
  rt::CycleIo io;
  io.telemetry = &writer;
  io.events = &events;
  io.gate = &gate;
  io.heartbeat = &heartbeat;
  io.recorder = &recorder;
  io.sequence = &sequence;
  rt::Cycle cycle(*setup.backend, setup.channels, io, setup.plan, windows);
  std::unique_ptr<rt::Clock> clock;
  if (setup.clock == ClockKind::virtual_time) {
    clock = std::make_unique<rt::VirtualClock>();
  } else {
    clock = std::make_unique<rt::MonotonicClock>();
  }
  rt::Loop loop(setup.loop, *clock, cycle);
  safety::HeartbeatMonitor monitor;
  if (const auto started = monitor.start(heartbeat, gate, *setup.backend, setup.watchdog);
      !started) {
    event_writer.stop();
    writer.stop();
    setup.backend->close();
    result.exit_code = kExitHal;
    result.error = "cannot start the heartbeat watchdog: " + started.reason;
    return result;
  }
  ActiveRun active{&sequence, &gate, setup.backend.get(), &loop};
  g_active.store(&active);
  const auto dump_flight_recording = [&] {
    if (!recorder.frozen() || !result.flight_recording.empty()) return;
    result.flight_recording = out / "flight-recorder.csv";
    if (const auto dumped = recorder.dump(result.flight_recording, writer.columns()); !dumped) {
      result.error = "flight recorder: " + dumped.reason;
    }
  };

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
  const double total_s =
      setup.plan.low_s + setup.plan.high_s + setup.plan.duration_s + setup.plan.fade_s;
  bool warned = false;
  int polls = 0;
  while (!finished.load(std::memory_order_acquire)) {
    if (!warned && configured.load(std::memory_order_acquire)) {
      if (warn) {
        for (const auto& w : outcome.warnings) warn(w);
      }
      warned = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    dump_flight_recording();
    if (progress && ++polls % 5 == 0) progress(loop.progress_t_s(), total_s);
  }
  rt_thread.join();
  g_active.store(nullptr);
  monitor.stop();
  // Before close(): the backend's account of the loop's last cycles, nothing of the shut-down.
  result.hal_detail = setup.backend->fault_detail();
  dump_flight_recording();
  event_writer.stop();
  writer.stop();
  setup.backend->safe();
  setup.backend->close();
  result.events = event_writer.events();
  result.dropped_events = events.dropped();
  result.rt_stalled = monitor.stalled();
  result.final_state = cycle.state();

  result.warnings = outcome.warnings;
  if (!realtime) {
    result.exit_code = kExitRealtime;
    result.error = realtime.reason;
    return result;
  }
  result.stats = loop.stats();
  result.trip = cycle.interlock().first_trip();
  result.duration_s = cycle.test_time_s();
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
  if (setup.telemetry.mat && !writer.write_failed()) {
    // After the loop and the writer stopped: the conversion reads the finished CSV back.
    result.telemetry_mat = out / "telemetry.mat";
    if (const auto converted =
            telemetry::write_mat_from_csv(result.telemetry_csv, result.telemetry_mat);
        !converted) {
      if (result.exit_code == kExitOk) result.exit_code = kExitIo;
      result.error = "telemetry: " + converted.reason;
      result.telemetry_mat.clear();
    }
  }
  if (const auto written = write_metrics_json(result, setup); !written) {
    if (result.exit_code == kExitOk) result.exit_code = kExitIo;
    result.error = written.reason;
  }
  return result;
}

}  // namespace rig::app
