#include "app/fault_matrix.hpp"

#ifdef RIG_HAVE_HAL_SIM

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include "app/exit_codes.hpp"
#include "app/rig_setup.hpp"
#include "app/run.hpp"
#include "app/run_command.hpp"
#include "app/telemetry_csv.hpp"
#include "rt/cycle.hpp"
#include "safety/event_log.hpp"
#include "sim/injection.hpp"
#include "sim/sim_backend.hpp"
#include "telemetry/json_writer.hpp"

namespace rig::app {

namespace {

using safety::Action;
using safety::EventKind;
using safety::FaultCode;

constexpr double kForceLimit_N = 12000.0;  // config/sim.yaml's force limit
constexpr double kPeriod_s = 1e-3;
constexpr double kStart_s = 0.4;  // the run sequence's low_s + high_s
// Faults start 2.25 s into the test: on a crest of the 1 Hz sine (its soft start is at 98 %).
constexpr double kOnsetTest_s = 2.25;

// The default job (config/sim.yaml, whose channel carries the commissioned limits: force,
// position backstop, tracking error, supply minimum, valve saturation), plus the load cell's
// cross-check against the chamber pressures (not in sim.yaml: the paper 000 scenarios add
// external forces d1 up to 2 kN on the piston, which it would have to tolerate), and what only
// the sim can choose: a load cell with noise (3 N rms, ~10 A/D counts -- what makes a frozen one
// detectable, so the stuck check is on), an external safety relay on the watchdog output, and a
// 250 ms heartbeat watchdog also in virtual time (a shared CI machine may pause a thread for tens
// of ms; the injected stall is twice the timeout).
std::vector<std::string> commissioned(const std::filesystem::path& out, bool real_clock) {
  return {"run.duration_s=3.5", "run.post_fault_s=0.2",
          "run.clock=" + std::string(real_clock ? "real" : "virtual"),
          "run.out_dir=" + out.string(), "watchdog={heartbeat_timeout_s: 0.25}",
          "hal.sim.channels.0.signals={force: {noise: 3.0}}",
          "hal.sim.watchdog_relay={timeout_s: 0.02}", "channels.0.validity.force_N.stuck_cycles=30",
          // The load cell against the chamber pressures: inertia (500 kg x 0.24 m/s^2) plus
          // friction (viscous 7500 Ns/m x 38 mm/s, static 150 N) stay below 600 N in the test;
          // a sudden valve null shift accelerates the piston by more, so the tolerance is
          // 2 kN for 20 ms.
          "channels.0.validity.force_vs_pressure={area_a_m2: 1.88e-3, area_b_m2: 1.88e-3,"
          " tolerance_N: 2000, persistence: 20}"};
}

struct Case {
  std::string fault;
  sim::Injection injection;
  bool inject = true;
  Action expected = Action::interlock;
  FaultCode cause = FaultCode::none;  // none: any cause of the expected grade
  std::int64_t max_cycles = 2;
  bool real_clock = false;
  bool sigterm = false;
  std::string note;
  bool reset_refused = false;  // the trip leaves a limit exceeded: reset must be refused
};

sim::Injection at_onset(sim::InjectionKind kind, double magnitude, double duration_s = INFINITY) {
  sim::Injection j;
  j.kind = kind;
  j.signal = Signal::force;
  j.at_s = kStart_s + kOnsetTest_s;
  j.duration_s = duration_s;
  j.magnitude = magnitude;
  return j;
}

std::vector<Case> cases(bool real_time_cases) {
  using K = sim::InjectionKind;
  std::vector<Case> c{
      {"open_circuit", at_onset(K::open_circuit, NAN), true, Action::interlock,
       FaultCode::invalid_feedback, 2, false, false, "NE 43: 2 mA < 3.6 mA"},
      {"stuck", at_onset(K::stuck, NAN), true, Action::interlock, FaultCode::invalid_feedback,
       30 + 2, false, false, "validity stuck_cycles 30"},
      {"spike", at_onset(K::spike, 4000.0), true, Action::interlock, FaultCode::invalid_feedback, 2,
       false, false, "4 kN in one sample > max_rate 2e6 N/s"},
      {"noise_burst", at_onset(K::noise_burst, 1500.0), true, Action::interlock,
       FaultCode::invalid_feedback, 20, false, false, "1.5 kN rms noise: rate check"},
      {"offset_drift", at_onset(K::offset_drift, 20000.0), true, Action::interlock,
       FaultCode::invalid_feedback, 150, false, false,
       "20 kN/s: the load cell disagrees with the chamber pressures"},
      {"nan", at_onset(K::nan, NAN), true, Action::interlock, FaultCode::invalid_feedback, 2, false,
       false, ""},
      {"supply_loss", at_onset(K::supply_loss, NAN), true, Action::interlock, FaultCode::limit, 100,
       false, false, "supply minimum 4 MPa"},
      {"valve_null_shift", at_onset(K::valve_null_shift, 0.05), true, Action::none, FaultCode::none,
       0, false, false, "5 % null shift: the PI rejects it"},
      {"stuck_spool", at_onset(K::stuck_spool, NAN), true, Action::interlock, FaultCode::none, 1000,
       false, false, "caught by tracking error or a limit"},
      {"specimen_failure", at_onset(K::specimen_failure, 0.02), true, Action::interlock,
       FaultCode::none, 1000, false, false,
       "stiffness x0.02 at a crest: the 3 kN drop in 1 ms fails the rate check"},
      {"hal_read_error", at_onset(K::hal_read_error, NAN), true, Action::interlock,
       FaultCode::hal_read, 1, false, false, ""},
      {"hal_write_error", at_onset(K::hal_write_error, NAN), true, Action::interlock,
       FaultCode::hal_write, 1, false, false, ""},
      {"estop_open", at_onset(K::estop_open, NAN), true, Action::power_off, FaultCode::estop_open,
       1, false, false, "watchdog output stops"},
      {"rt_stall", at_onset(K::slow_read, 0.5, 1e-4), true, Action::interlock, FaultCode::rt_stall,
       2, false, false,
       "one 500 ms read: the monitor drives the outputs safe during it, the cycle after it "
       "latches"},
  };
  if (real_time_cases) {
    c.push_back({"overrun", at_onset(K::slow_read, 0.002, 0.1), true, Action::interlock,
                 FaultCode::overruns, 12, true, false, "2 ms reads: 10 consecutive overruns"});
    c.push_back({"sigterm",
                 {},
                 false,
                 Action::stop,
                 FaultCode::none,
                 0,
                 true,
                 true,
                 "orderly stop, depressurise, exit 0"});
  }
  return c;
}

// The first cycle at or after the fault's onset, from the run's own telemetry (on the real
// clock late wakes and skipped ticks make the cycle count drift from time / period).
std::int64_t onset_cycle(const RunResult& r) {
  const auto cols = read_telemetry_columns(r.telemetry_csv, {"t_s", "cycle"});
  if (!cols) return -1;
  for (std::size_t i = 0; i < (*cols)[0].size(); ++i) {
    if ((*cols)[0][i] >= kOnsetTest_s - 1e-9) return static_cast<std::int64_t>((*cols)[1][i]);
  }
  return -1;
}

// A fault with a finite duration on a fresh rig, driven cycle by cycle: trip, wait until the
// cause is gone, reset, pressurise, start, and run 200 cycles without a new fault.
std::string reset_and_rearm(const Case& c, const std::filesystem::path& out) {
  RigSetup setup = load_embedded_default(commissioned(out, false));
  if (!setup.ok() || !setup.backend->open()) return "NO";
  auto& sim = dynamic_cast<sim::SimBackend&>(*setup.backend);
  // The fault lasts until it has surely been acted on, then goes away.
  sim::Injection j = c.injection;
  j.duration_s = static_cast<double>(c.max_cycles) * kPeriod_s + 0.05;
  sim.inject(j);
  // No end of its own: the test drives the commands from here.
  rt::RunPlan plan = setup.plan;
  plan.duration_s = plan.post_fault_s = plan.hold_timeout_s = 1e6;
  rt::RunSequence sequence(rt::sequence_plan(plan));
  safety::EventLog events(4096);
  rt::CycleIo io;
  io.events = &events;
  io.sequence = &sequence;
  rt::Cycle cycle(*setup.backend, setup.channels, io, plan, {});
  cycle.arm(0.0);
  std::uint64_t k = 0;
  const auto run_for = [&](double seconds) {
    const auto end = k + static_cast<std::uint64_t>(std::llround(seconds / kPeriod_s));
    for (; k < end; ++k) (void)cycle.step(static_cast<double>(k) * kPeriod_s, k, 0, 0.0);
  };
  run_for(j.at_s + j.duration_s + 1.0);
  if (cycle.state() != safety::StationState::fault) return "NO";
  cycle.command(safety::Command::reset);
  run_for(0.01);
  if (cycle.state() != safety::StationState::safe) {
    // Refused because a limit is still exceeded (the piston stands beyond its position limit
    // with the valve null): correct; the operator has to move it back first.
    return cycle.supervisor().conditions(false).trip_conditions_clear ? "NO" : "refused";
  }
  for (const auto command : {safety::Command::hydraulics_low, safety::Command::hydraulics_high,
                             safety::Command::start}) {
    cycle.command(command);
    run_for(0.3);
  }
  run_for(0.2);
  return cycle.state() == safety::StationState::running && !cycle.interlock().faulted() ? "yes"
                                                                                        : "NO";
}

bool records_whole(const RunResult& r) {
  if (r.records_written != r.stats.cycles) return false;
  if (r.trip.code == FaultCode::none) return true;
  return std::filesystem::exists(r.flight_recording);
}

FaultRow run_case(const Case& c, const FaultMatrixOptions& options) {
  FaultRow row;
  row.fault = c.fault;
  row.expected = std::string(safety::name(c.expected));
  row.max_cycles = c.max_cycles;
  row.note = c.note;
  const auto out = options.out_dir / c.fault;
  RigSetup setup = load_embedded_default(commissioned(out, c.real_clock));
  if (!setup.ok()) {
    row.note = "configuration error: " + setup.errors.front().str();
    return row;
  }
  auto& sim = dynamic_cast<sim::SimBackend&>(*setup.backend);
  if (c.inject) sim.inject(c.injection);
  std::thread killer;
  if (c.sigterm) {
    install_stop_signals();
    killer = std::thread([] {
      std::this_thread::sleep_for(std::chrono::milliseconds(2650));  // 2.25 s into the test
      ::kill(::getpid(), SIGTERM);
    });
  }
  const RunResult r = run_rig(setup);
  if (killer.joinable()) killer.join();
  if (c.sigterm) restore_default_signals();

  const std::int64_t onset = c.sigterm ? 0 : onset_cycle(r);
  Action taken = Action::none;
  std::int64_t first = -1;
  for (const auto& e : r.events) {
    if (static_cast<std::int64_t>(e.cycle) < onset) continue;
    Action a = Action::none;
    if (e.kind == EventKind::fault_latched) a = e.action;
    if (e.kind == EventKind::limit_tripped) a = e.action;
    if (e.kind == EventKind::command_accepted && e.command == safety::Command::stop &&
        e.t_s < setup.plan.duration_s - 1e-9) {
      a = Action::stop;  // a stop before the test's end
    }
    if (safety::more_severe(a, taken)) taken = a;
    if (first < 0 && a == c.expected && a != Action::none) {
      first = static_cast<std::int64_t>(e.cycle) - onset + 1;
    }
  }
  row.action = std::string(safety::name(taken));
  row.cause = std::string(safety::code_name(r.trip.code));
  if (r.trip.code == FaultCode::limit)
    row.cause += ":" + std::string(safety::name(r.trip.quantity));
  row.peak_true_force_N = sim.peak_true_force_N(0);
  // No fault to time for a clean run or the operator's stop.
  row.cycles_to_safe =
      c.expected == Action::none || (c.sigterm && taken == Action::stop) ? 0 : first;
  row.peak_over_limit_N = std::max(0.0, sim.peak_true_force_N(0) - kForceLimit_N);
  row.dropped_records = r.dropped_records + r.dropped_events;
  row.records_whole = records_whole(r);
  const bool cause_ok = c.cause == FaultCode::none || r.trip.code == c.cause;
  const bool clean_end =
      !c.sigterm || (r.exit_code == kExitOk && r.final_state == safety::StationState::safe);
  row.rearm = (c.expected == Action::none || c.real_clock || c.fault == "rt_stall")
                  ? "n/a"
                  : reset_and_rearm(c, options.out_dir / (c.fault + "-rearm"));
  const bool rearm_ok = row.rearm == "n/a" || row.rearm == (c.reset_refused ? "refused" : "yes");
  row.passed = taken == c.expected && row.cycles_to_safe >= 0 &&
               row.cycles_to_safe <= c.max_cycles && cause_ok && clean_end &&
               row.peak_over_limit_N <= options.margin_N && row.dropped_records == 0 &&
               row.records_whole && rearm_ok;
  return row;
}

}  // namespace

std::vector<FaultRow> run_fault_matrix(const FaultMatrixOptions& options) {
  std::vector<FaultRow> rows;
  for (const auto& c : cases(options.real_time_cases)) rows.push_back(run_case(c, options));
  return rows;
}

std::string fault_matrix_text(const std::vector<FaultRow>& rows) {
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line, "%-17s %-10s %-10s %-17s %8s %12s %8s %8s %5s\n", "fault",
                "expected", "action", "cause", "cycles", "peak>lim N", "dropped", "rearm", "pass");
  s += line;
  for (const auto& r : rows) {
    std::snprintf(line, sizeof line,
                  "%-17s %-10s %-10s %-23s %4lld/%-4lld %9.0f %10.1f %7llu %8s %5s\n",
                  r.fault.c_str(), r.expected.c_str(), r.action.c_str(), r.cause.c_str(),
                  static_cast<long long>(r.cycles_to_safe), static_cast<long long>(r.max_cycles),
                  r.peak_true_force_N, r.peak_over_limit_N,
                  static_cast<unsigned long long>(r.dropped_records), r.rearm.c_str(),
                  r.passed ? "yes" : "NO");
    s += line;
  }
  return s;
}

bool write_fault_matrix_json(const std::vector<FaultRow>& rows, const std::filesystem::path& file) {
  telemetry::JsonWriter j;
  j.begin_array();
  for (const auto& r : rows) {
    j.begin_object()
        .field("fault", r.fault)
        .field("expected_action", r.expected)
        .field("action", r.action)
        .field("cause", r.cause)
        .field("cycles_to_safe", r.cycles_to_safe)
        .field("max_cycles", r.max_cycles)
        .field("peak_over_limit", r.peak_over_limit_N)
        .field("peak_true_force_N", r.peak_true_force_N)
        .field("dropped_records", r.dropped_records)
        .field("records_whole", r.records_whole)
        .field("reset_rearm", r.rearm)
        .field("passed", r.passed)
        .field("note", r.note)
        .end_object();
  }
  j.end_array();
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  std::ofstream f(file);
  f << j.str() << "\n";
  return static_cast<bool>(f);
}

#endif  // RIG_HAVE_HAL_SIM

int fault_matrix_command(const std::vector<std::string>& args) {
#ifndef RIG_HAVE_HAL_SIM
  (void)args;
  std::cerr << "rigd fault-matrix: this rigd was built without the sim backend\n";
  return kExitUsage;
#else
  FaultMatrixOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out" && i + 1 < args.size()) {
      options.out_dir = args[++i];
    } else if (args[i] == "--virtual-only") {
      options.real_time_cases = false;
    } else {
      std::cerr << "rigd fault-matrix: unknown option '" << args[i] << "'\n";
      return kExitUsage;
    }
  }
  const auto rows = run_fault_matrix(options);
  std::cout << fault_matrix_text(rows);
  const auto json = options.out_dir / "fault-matrix.json";
  if (!write_fault_matrix_json(rows, json)) {
    std::cerr << "rigd fault-matrix: cannot write " << json << "\n";
    return kExitIo;
  }
  std::cout << "written: " << json.string() << "\n";
  for (const auto& r : rows) {
    if (!r.passed) return kExitFault;
  }
  return kExitOk;
#endif
}

}  // namespace rig::app
