// Issue 5: seeded randomised runs of the whole cycle (sim HAL, supervisor, controller, run
// sequence) with random references, limits, validity checks, controllers and fault injections.
// Whatever the run draws, the HAL must never receive a non-finite or out-of-limit valve
// command, the outputs must be safe whenever the loop is open, and a latched FAULT must stay
// latched (nothing resets in a one-shot run).
//
// Run count: RIG_RANDOM_FAULT_RUNS (default 200 so a developer's ctest stays fast; CI sets
// thousands in scripts/test.sh). Seed: RIG_RANDOM_FAULT_SEED. A failure prints the seed, the
// run index and the generated YAML; RIG_RANDOM_FAULT_ONLY=<index> replays just that run.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "app/rig_setup.hpp"
#include "rig/hal/scaling.hpp"
#include "rt/clock.hpp"
#include "rt/cycle.hpp"
#include "rt/run_sequence.hpp"
#include "safety/event_log.hpp"
#include "safety/output_gate.hpp"
#include "safety/station.hpp"
#include "sim/injection.hpp"
#include "sim/sim_backend.hpp"
#include "sim/sim_config.hpp"
#include "telemetry/flight_recorder.hpp"

namespace rig {
namespace {

using Rng = std::mt19937_64;

constexpr double kPeriod_s = 1e-3;
// The daemon's event ring (src/app/run.cpp); its writer thread drains it every few ms, modelled
// here as a drain every kDrainCycles cycles.
constexpr std::size_t kEventCapacity = 4096;
constexpr int kDrainCycles = 50;

std::uint64_t env_or(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return fallback;
  return std::strtoull(v, nullptr, 10);
}

double uniform(Rng& g, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(g);
}
int uniform_int(Rng& g, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(g);
}
bool chance(Rng& g, double p) {
  return std::bernoulli_distribution(p)(g);
}
template <class T, std::size_t N>
const T& pick(Rng& g, const std::array<T, N>& options) {
  return options[static_cast<std::size_t>(uniform_int(g, 0, static_cast<int>(N) - 1))];
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// One run's draw: the rig file and the faults armed on the sim before arm().
struct RunSpec {
  std::string yaml;
  std::vector<sim::Injection> faults;
  std::string faults_text;  // for the failure report
};

std::string random_reference(Rng& g, double duration_s) {
  const double a = uniform(g, 0.0, 8000.0);
  const std::string soft = chance(g, 0.5) ? "true" : "false";
  switch (uniform_int(g, 0, 4)) {
    case 0:
      return "{type: sine, amplitude: " + num(a) + ", frequency_Hz: " + num(uniform(g, 0.1, 40.0)) +
             ", soft_start: " + soft + "}";
    case 1: {
      std::string c;
      for (int i = uniform_int(g, 1, 4); i > 0; --i) {
        c += (c.empty() ? "" : ", ") + std::string("{amplitude: ") +
             num(a / 4.0 * uniform(g, -1, 1)) + ", frequency_Hz: " + num(uniform(g, 0.1, 40.0)) +
             ", phase_rad: " + num(uniform(g, -3.2, 3.2)) + "}";
      }
      return "{type: multisine, components: [" + c + "], soft_start: " + soft + "}";
    }
    case 2: {
      const double f_lo = uniform(g, 0.6, 10.0);  // the 2 s table holds a period of f_lo
      return "{type: random, amplitude: " + num(a) + ", f_lo_Hz: " + num(f_lo) +
             ", f_hi_Hz: " + num(f_lo + uniform(g, 0.1, 40.0)) +
             ", seed: " + std::to_string(uniform_int(g, 0, 1 << 30)) + ", duration_s: 2}";
    }
    case 3:
      return "{type: tanh_step, amplitude: " + num(uniform(g, -8000.0, 8000.0)) +
             ", tau_s: " + num(uniform(g, 0.001, 0.1)) +
             ", start_s: " + num(uniform(g, 0.0, duration_s)) + "}";
    default:
      return "{type: chirp, amplitude: " + num(a) + ", f0_Hz: " + num(uniform(g, 0.1, 5.0)) +
             ", f1_Hz: " + num(uniform(g, 0.1, 60.0)) + ", duration_s: " + num(duration_s) +
             ", sweep: " + (chance(g, 0.5) ? "linear" : "log") + ", soft_start: " + soft + "}";
  }
}

std::string random_controller(Rng& g, double valve_limit_V) {
  switch (uniform_int(g, 0, 2)) {
    case 0: {
      // config/sim.yaml's gains, scaled: a too-stiff loop rings into the limits, which is the
      // point.
      const double k = std::exp(uniform(g, std::log(0.2), std::log(5.0)));
      return "{type: pid, kp: " + num(0.0012 * k) + ", ki: " + num(0.03 * k) +
             ", kd: " + num(chance(g, 0.3) ? 1e-5 * k : 0.0) + ", kff: " + num(6.0e-5 * k) +
             ", output_limit_V: " + num(valve_limit_V * uniform(g, 0.2, 1.0)) + "}";
    }
    case 1:
      // The waveform may ask for more than the channel allows: the clamp must hold.
      return "{type: open_loop, output_limit_V: " + num(valve_limit_V * uniform(g, 0.2, 1.0)) +
             ", waveform: {type: sine, amplitude: " + num(uniform(g, 0.0, 15.0)) +
             ", frequency_Hz: " + num(uniform(g, 0.5, 50.0)) + "}}";
    default:
      // config/scenarios/paper000-case1.yaml's TVCRC.
      return "{type: tvcrc, kappa1: 190, kappa2: 100, kappa3: 190, lambda1: 0.005, "
             "lambda2: 0.005, disturbance_observers: " +
             std::string(chance(g, 0.5) ? "true" : "false") +
             ", model: {area_m2: 1.88e-3, total_volume_m3: 0.38e-3, bulk_modulus_Pa: 6.9e8, "
             "leakage_m3_per_s_Pa: 4.6e-17, mass_kg: 500, viscous_Ns_per_m: 7500, "
             "sensor_stiffness_N_per_m: 5.0e5}, valve: {rated_flow_L_per_min: 38, "
             "rated_drop_Pa: 7.0e6, supply_Pa: 8.0e6, return_Pa: 1.0e5}, barrier: {kc_N: 3000, "
             "kc_ripple_N: 300, kc_ripple_radps: 1, yd_scale_N: 1000}}";
  }
}

std::string random_level(Rng& g, double lower, double upper) {
  static constexpr std::array<const char*, 5> kActions{"indicate", "hold", "stop", "interlock",
                                                       "power_off"};
  static constexpr std::array<const char*, 4> kWhen{"", "always", "hydraulics_on", "running"};
  const std::string when = pick(g, kWhen);
  return "{lower: " + num(lower) + ", upper: " + num(upper) + ", action: " + pick(g, kActions) +
         ", persistence: " + std::to_string(uniform_int(g, 1, 20)) +
         ", hysteresis: " + num(uniform(g, 0.0, 0.1) * (upper - lower)) +
         (when.empty() ? "" : ", when: " + when) + "}";
}

std::string random_limits(Rng& g, double valve_limit_V) {
  std::string out;
  auto add = [&](const char* key, const std::string& levels) {
    out += (out.empty() ? "" : ", ") + std::string(key) + ": " + levels;
  };
  const double f = uniform(g, 4000.0, 14000.0);
  if (chance(g, 0.3)) {
    // An indicate level inside the trip level.
    add("force_N", "[" + random_level(g, -0.7 * f, 0.7 * f) + ", " + random_level(g, -f, f) + "]");
  } else {
    add("force_N", random_level(g, -f, f));
  }
  if (chance(g, 0.7)) {
    const double p = uniform(g, 0.005, 0.06);
    add("position_m", random_level(g, -p, p));
  }
  if (chance(g, 0.7)) {
    const double e = uniform(g, 100.0, 4000.0);
    add("tracking_error", random_level(g, -e, e));
  }
  if (chance(g, 0.5)) {
    const double v = valve_limit_V * uniform(g, 0.3, 1.0);
    add("valve_V", random_level(g, -v, v));
  }
  if (chance(g, 0.3)) add("supply_Pa", random_level(g, uniform(g, 1e6, 7e6), 2e7));
  return "{" + out + "}";
}

std::string random_validity(Rng& g) {
  std::string out;
  for (const char* key : {"force_N", "position_m", "supply_Pa"}) {
    if (!chance(g, 0.4)) continue;
    const int stuck = chance(g, 0.5) ? uniform_int(g, 2, 500) : 0;
    // Max rates from implausibly tight to loose, in the signal's unit per second.
    const double scale = key[0] == 'f' ? 1e5 : key[0] == 'p' ? 1.0 : 1e8;
    out += (out.empty() ? "" : ", ") + std::string(key) +
           ": {stuck_cycles: " + std::to_string(stuck) +
           ", max_rate: " + num(scale * std::exp(uniform(g, std::log(0.1), std::log(100.0)))) + "}";
  }
  return "{" + out + "}";
}

sim::Injection random_injection(Rng& g, double horizon_s, std::string& text) {
  sim::Injection in;
  do {
    in.kind = pick(g, sim::kInjectionKinds);
  } while (in.kind == sim::InjectionKind::slow_read);  // sleeps in real time
  in.channel = 0;
  in.signal = static_cast<Signal>(uniform_int(g, 0, static_cast<int>(kSignalCount) - 1));
  in.at_s = uniform(g, 0.0, horizon_s);
  in.duration_s = chance(g, 0.3) ? std::numeric_limits<double>::infinity() : uniform(g, 0.001, 0.3);
  // SI scale of the signal: N, m, Pa.
  const double scale = in.signal == Signal::force ? 1e4
                       : (in.signal == Signal::position || in.signal == Signal::far_end_position)
                           ? 0.05
                           : 1e7;
  switch (in.kind) {
    case sim::InjectionKind::open_circuit:
      in.magnitude = uniform(g, 0.0, 30.0);
      break;
    case sim::InjectionKind::spike:
    case sim::InjectionKind::offset_drift:
      in.magnitude = uniform(g, -scale, scale);
      break;
    case sim::InjectionKind::noise_burst:
      in.magnitude = uniform(g, 1e-3, 0.3) * scale;
      break;
    case sim::InjectionKind::valve_null_shift:
      in.magnitude = uniform(g, -1.0, 1.0);
      break;
    case sim::InjectionKind::specimen_failure:
      in.magnitude = uniform(g, 0.0, 1.0);
      break;
    default:
      break;  // the kind reads no magnitude
  }
  text += "  {kind: " + std::string(sim::name(in.kind)) +
          ", signal: " + std::to_string(static_cast<int>(in.signal)) + ", at_s: " + num(in.at_s) +
          ", duration_s: " + num(in.duration_s) + ", magnitude: " + num(in.magnitude) + "}\n";
  return in;
}

RunSpec random_run(std::uint64_t seed) {
  Rng g(seed);
  RunSpec spec;
  const double duration_s = uniform(g, 0.2, 0.6);
  const double valve_limit_V = uniform(g, 1.0, 10.0);
  std::ostringstream y;
  y << "rig: randomised fault run\n"
    << "loop: {period_s: " << num(kPeriod_s) << "}\n"
    << "run:\n"
    << "  duration_s: " << num(duration_s) << "\n"
    << "  fade_s: " << num(uniform(g, 0.0, 0.2)) << "\n"
    << "  post_fault_s: " << num(uniform(g, 0.0, 0.1)) << "\n"
    << "  clock: virtual\n"
    << "  sequence: {low_s: 0.02, high_s: 0.05, hold_timeout_s: " << num(uniform(g, 0.01, 0.3))
    << "}\n"
    << "channels:\n"
    << "  - name: force\n"
    << "    controlled: force\n"
    << "    valve_limit_V: " << num(valve_limit_V) << "\n"
    << "    velocity_filter: {cutoff_Hz: 30, damping: 1.0}\n"
    << "    reference: " << random_reference(g, duration_s) << "\n"
    << "    controller: " << random_controller(g, valve_limit_V) << "\n"
    << "    limits: " << random_limits(g, valve_limit_V) << "\n"
    << "    validity: " << random_validity(g) << "\n";
  if (chance(g, 0.5)) {
    y << "    stop: {target: " << num(uniform(g, -1000.0, 1000.0))
      << ", rate: " << num(uniform(g, 5e4, 5e5)) << "}\n";
  }
  y << "hal:\n"
    << "  backend: sim\n"
    << "  sim:\n"
    << "    seed: " << uniform_int(g, 1, 1 << 30) << "\n"
    << "    hpu: {time_constant_s: " << num(uniform(g, 0.005, 0.05)) << "}\n"
    << "    channels:\n"
    << "      - plant: rigs/paper000.yaml\n";
  spec.yaml = y.str();
  const double horizon_s = 0.02 + 0.05 + duration_s + 0.1;
  for (int i = uniform_int(g, 0, 3); i > 0; --i) {
    spec.faults.push_back(random_injection(g, horizon_s, spec.faults_text));
  }
  return spec;
}

// What one cycle left behind, as the checker sees it.
struct CycleView {
  safety::StationState state = safety::StationState::safe;
  bool faulted_before = false;  // FAULT was seen on an earlier cycle of this run
  CommandSet command;           // Cycle::last_command()
  double dac_V = 0.0;           // the D/A register after the step
  std::uint32_t dac_counts = 0;
  Hydraulics hydraulics_register = Hydraulics::off;
  double reference = 0.0;
};

struct Bounds {
  double valve_limit_V = 10.0;
  std::uint32_t null_counts = 0;  // the D/A code of 0 V
  double lsb_V = 0.0;             // one D/A count: the register's quantisation of the limit
};

// Empty when every invariant holds, else what broke.
std::string violation(const CycleView& v, const Bounds& b) {
  std::ostringstream out;
  const ChannelCommand& u = v.command.ch[0];
  if (!std::isfinite(u.valve_V) || !std::isfinite(u.drive_speed_radps) ||
      !std::isfinite(u.far_end.value)) {
    out << "non-finite command (valve " << u.valve_V << " V, drive " << u.drive_speed_radps
        << ", far end " << u.far_end.value << "); ";
  }
  if (!(std::abs(u.valve_V) <= b.valve_limit_V)) {
    out << "command " << u.valve_V << " V outside +/-" << b.valve_limit_V << " V; ";
  }
  if (!(std::abs(v.dac_V) <= b.valve_limit_V + b.lsb_V)) {
    out << "D/A holds " << v.dac_V << " V outside +/-" << b.valve_limit_V << " V; ";
  }
  if (!safety::loop_closed(v.state)) {
    if (u.valve_V != 0.0) out << "loop open but command " << u.valve_V << " V; ";
    if (v.dac_counts != b.null_counts) {
      out << "loop open but D/A at " << v.dac_V << " V (code " << v.dac_counts << "); ";
    }
    if (v.command.station.hydraulics != Hydraulics::off)
      out << "loop open, hydraulics commanded on; ";
    if (v.hydraulics_register != Hydraulics::off) out << "loop open, HAL hydraulics on; ";
  }
  if (v.faulted_before && v.state != safety::StationState::fault) {
    out << "FAULT left without a reset (now " << safety::name(v.state) << "); ";
  }
  if (!std::isfinite(v.reference)) out << "non-finite reference " << v.reference << "; ";
  return out.str();
}

struct RunResult {
  std::string error;  // setup failure or the first violated invariant, with its cycle
  long cycles = 0;
  bool faulted = false;
  bool ran = false;  // reached RUNNING: the controller drove the valve
};

// Runs one spec through the real cycle; `valve_limit_override_V` replaces the checker's valve
// limit (the self-test feeds it a wrong one).
RunResult run_one(const RunSpec& spec,
                  std::optional<double> valve_limit_override_V = std::nullopt) {
  RunResult result;
  app::RigSetup setup = app::load_rig_text(spec.yaml, RIG_SOURCE_DIR "/config/random.yaml", {});
  if (!setup.ok()) {
    result.error = "setup: " + setup.errors.front().str();
    return result;
  }
  auto& sim = dynamic_cast<sim::SimBackend&>(*setup.backend);
  if (!setup.backend->open().ok) {
    result.error = "open() failed";
    return result;
  }
  for (const auto& f : spec.faults) sim.inject(f);

  const hal::Converter dac = sim::ChannelConfig{}.valve_dac;
  Bounds bounds;
  bounds.valve_limit_V = valve_limit_override_V.value_or(setup.channels[0].valve_limit_V);
  bounds.null_counts = hal::volts_to_counts(0.0, dac);
  bounds.lsb_V = (dac.max_V - dac.min_V) / static_cast<double>(dac.max_count);

  rt::RunSequence sequence(rt::sequence_plan(setup.plan));
  safety::EventLog events(kEventCapacity);
  safety::OutputGate gate;
  telemetry::FlightRecorder recorder(setup.recorder, setup.loop.period_s);
  rt::CycleIo io{nullptr, &events, &gate, nullptr, &recorder, &sequence};
  rt::Cycle cycle(*setup.backend, setup.channels, io, setup.plan, {});

  // Every stage of the sequence at most once, a hold timeout, a stop and the post-fault tail,
  // with a second of slack.
  const double bound_s = 2.0 * setup.plan.low_s + setup.plan.high_s + setup.plan.duration_s +
                         2.0 * setup.plan.fade_s + setup.plan.hold_timeout_s +
                         setup.plan.post_fault_s + 1.0;
  const long max_cycles = static_cast<long>(bound_s / kPeriod_s);
  cycle.arm(0.0);
  bool faulted_before = false;
  bool done = false;
  safety::Event event;
  for (long k = 1; k <= max_cycles && !done; ++k) {
    done = cycle.step(static_cast<double>(k) * kPeriod_s, static_cast<std::uint64_t>(k),
                      rt::monotonic_ns(), 0.0);
    CycleView v;
    v.state = cycle.state();
    v.faulted_before = faulted_before;
    v.command = cycle.last_command();
    v.dac_V = sim.valve_V(0);
    v.dac_counts = sim.valve_counts(0);
    v.hydraulics_register = sim.hydraulics_command();
    v.reference = cycle.last_reference().ch[0].target.value;
    if (const std::string e = violation(v, bounds); !e.empty()) {
      result.error =
          "cycle " + std::to_string(k) + " (" + std::string(safety::name(v.state)) + "): " + e;
      result.cycles = k;
      return result;
    }
    faulted_before = faulted_before || v.state == safety::StationState::fault;
    result.ran = result.ran || v.state == safety::StationState::running;
    if (k % kDrainCycles == 0) {
      while (events.pop(event)) {
      }
    }
    result.cycles = k;
  }
  result.faulted = faulted_before;
  if (!done) {
    result.error = "run sequence not done after " + std::to_string(max_cycles) + " cycles";
  } else if (events.dropped() != 0) {
    result.error = std::to_string(events.dropped()) + " events dropped";
  } else if (cycle.state() != safety::StationState::safe &&
             cycle.state() != safety::StationState::fault) {
    result.error = "ended in " + std::string(safety::name(cycle.state()));
  }
  return result;
}

// The per-run seed: a SplitMix64 step of base + index, so any run replays on its own.
std::uint64_t run_seed(std::uint64_t base, std::uint64_t index) {
  std::uint64_t z = base + 0x9E3779B97F4A7C15ull * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

TEST(RandomisedFaults, NoRunEverSendsANonFiniteOrOutOfLimitCommand) {
  // CI sets RIG_RANDOM_FAULT_RUNS (thousands, scripts/test.sh); 200 keeps a local ctest fast.
  const std::uint64_t runs = env_or("RIG_RANDOM_FAULT_RUNS", 200);
  const std::uint64_t seed = env_or("RIG_RANDOM_FAULT_SEED", 20261213);
  const char* only = std::getenv("RIG_RANDOM_FAULT_ONLY");
  const std::uint64_t first = only != nullptr ? std::strtoull(only, nullptr, 10) : 0;
  const std::uint64_t last = only != nullptr ? first + 1 : runs;

  int failures = 0;
  long cycles = 0;
  int faulted = 0;
  int ran = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t i = first; i < last; ++i) {
    const RunSpec spec = random_run(run_seed(seed, i));
    const std::string where = "RIG_RANDOM_FAULT_SEED=" + std::to_string(seed) +
                              " RIG_RANDOM_FAULT_ONLY=" + std::to_string(i);
    const RunResult r = run_one(spec);
    cycles += r.cycles;
    faulted += r.faulted ? 1 : 0;
    ran += r.ran ? 1 : 0;
    if (r.error.empty()) continue;
    if (++failures <= 5) {
      ADD_FAILURE() << r.error << "\nreplay: RIG_RANDOM_FAULT_SEED=" << seed
                    << " RIG_RANDOM_FAULT_ONLY=" << i << "\n--- generated rig YAML ---\n"
                    << spec.yaml << "--- injections ---\n"
                    << spec.faults_text;
    }
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "[randomised faults] " << (last - first) << " runs, " << cycles << " cycles, " << ran
            << " reached RUNNING, " << faulted << " faulted, " << failures << " failed, " << wall_s
            << " s (seed " << seed << ")\n";
  EXPECT_EQ(failures, 0);
  // The draw must actually exercise both endings, or the faults are not reaching the supervisor.
  if (last - first >= 50) {
    EXPECT_GT(faulted, 0);
    EXPECT_LT(faulted, static_cast<int>(last - first));
    EXPECT_GT(ran, static_cast<int>(last - first) / 2);
  }
}

// The checker itself must be able to fail: each invariant, fed one bad value, is reported; a
// clean view is not.
TEST(RandomisedFaults, CheckerFlagsEachBrokenInvariant) {
  const hal::Converter dac = sim::ChannelConfig{}.valve_dac;
  Bounds b;
  b.valve_limit_V = 5.0;
  b.null_counts = hal::volts_to_counts(0.0, dac);
  b.lsb_V = (dac.max_V - dac.min_V) / static_cast<double>(dac.max_count);

  CycleView running;
  running.state = safety::StationState::running;
  running.command.ch[0].valve_V = 4.0;
  running.command.station.hydraulics = Hydraulics::high;
  running.dac_V = 4.0;
  running.dac_counts = hal::volts_to_counts(4.0, dac);
  running.hydraulics_register = Hydraulics::high;
  EXPECT_EQ(violation(running, b), "");

  CycleView safe;
  safe.state = safety::StationState::safe;
  safe.dac_counts = b.null_counts;
  safe.dac_V = hal::counts_to_volts(b.null_counts, dac);
  EXPECT_EQ(violation(safe, b), "");

  auto bad = running;
  bad.command.ch[0].valve_V = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(violation(bad, b), "");
  bad = running;
  bad.command.ch[0].valve_V = 5.001;
  EXPECT_NE(violation(bad, b), "");
  bad = running;
  bad.dac_V = 5.0 + 2.0 * b.lsb_V;
  EXPECT_NE(violation(bad, b), "");
  bad = running;
  bad.reference = std::numeric_limits<double>::infinity();
  EXPECT_NE(violation(bad, b), "");
  bad = running;
  bad.faulted_before = true;  // running again after a FAULT
  EXPECT_NE(violation(bad, b), "");
  auto open = safe;
  open.command.ch[0].valve_V = 1e-9;
  EXPECT_NE(violation(open, b), "");
  open = safe;
  open.dac_counts = b.null_counts + 1;
  EXPECT_NE(violation(open, b), "");
  open = safe;
  open.command.station.hydraulics = Hydraulics::low;
  EXPECT_NE(violation(open, b), "");
  open = safe;
  open.hydraulics_register = Hydraulics::low;
  EXPECT_NE(violation(open, b), "");
}

// End to end: a real run judged against a valve limit far below the channel's must be caught.
TEST(RandomisedFaults, CheckerCatchesARealRunAgainstAWrongLimit) {
  const RunSpec spec = random_run(run_seed(20261213, 0));
  RunSpec sine = spec;
  // A 2 V open-loop sine is commanded as soon as the loop closes.
  sine.faults.clear();
  const auto at = sine.yaml.find("    controller: ");
  const auto eol = sine.yaml.find('\n', at);
  sine.yaml.replace(at, eol - at,
                    "    controller: {type: open_loop, waveform: {type: sine, amplitude: 2, "
                    "frequency_Hz: 5}}");
  const auto lim = sine.yaml.find("    limits: ");
  sine.yaml.replace(lim, sine.yaml.find('\n', lim) - lim, "    limits: {}");
  const auto val = sine.yaml.find("    validity: ");
  sine.yaml.replace(val, sine.yaml.find('\n', val) - val, "    validity: {}");
  ASSERT_EQ(run_one(sine).error, "") << sine.yaml;
  const RunResult wrong = run_one(sine, 0.5);
  EXPECT_NE(wrong.error.find("outside"), std::string::npos) << wrong.error;
}

}  // namespace
}  // namespace rig
