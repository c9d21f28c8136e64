// rigd-sim-drive: the simulated CiA 402 drive (sim/cia402_drive.hpp) as a CANopen node on a real
// SocketCAN interface, for testing rigd's SocketCAN master against a separate process (issue 7,
// the VM test on vcan0):
//
//   rigd-sim-drive --interface vcan0 --node 1 [--rig config/rigs/paper002.yaml]
//                  [--velocity-unit rpm|counts_per_s] [--counts-per-rev N]
//                  [--position-counts-per-m N] [--sync-loss-periods N]
//
// With --rig the motor turns the pump of that EHA (read by rig::sim::read_eha) and 0x6064
// reports its piston position; without, a bare inertia on a 1 mm/rad screw. Runs the node at
// 1 kHz on CLOCK_MONOTONIC (clock_nanosleep to absolute deadlines, so the average rate holds
// even when single wake-ups are late) until SIGTERM or SIGINT. Exit status: 0 after a signal,
// 2 on a usage or configuration error, 1 when the interface cannot be opened.

#include <time.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

#include "rig/config.hpp"
#include "sim/cia402_drive.hpp"
#include "sim/eha_params.hpp"
#include "sim/eha_plant.hpp"
#include "socketcan/socketcan_bus.hpp"

namespace {

std::atomic<bool> g_stop{false};

void on_signal(int) {
  g_stop.store(true);
}

constexpr long kPeriodNs = 1000000;  // 1 kHz
constexpr double kPeriodS = 1.0e-3;
// Behind by more than this, the schedule restarts from now instead of stepping in a burst
// (a stopped process, a debugger): sim time then lags wall time, the SYNC monitor decides.
constexpr long kMaxLagNs = 100 * kPeriodNs;

struct Options {
  std::string interface;
  int node = 1;
  std::string rig;
  rig::sim::DriveVelocityUnit unit = rig::sim::DriveVelocityUnit::rpm;
  long counts_per_rev = 10000;
  long position_counts_per_m = 1000000;
  long sync_loss_periods = 3;
};

int usage(const char* why) {
  std::fprintf(stderr,
               "rigd-sim-drive: %s\nusage: rigd-sim-drive --interface IF [--node 1..127] "
               "[--rig EHA.yaml] [--velocity-unit rpm|counts_per_s] [--counts-per-rev N] "
               "[--position-counts-per-m N] [--sync-loss-periods N]\n",
               why);
  return 2;
}

std::optional<long> positive(const char* text) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v <= 0) return std::nullopt;
  return v;
}

timespec add_ns(timespec t, long ns) {
  t.tv_nsec += ns;
  while (t.tv_nsec >= 1000000000L) {
    t.tv_nsec -= 1000000000L;
    ++t.tv_sec;
  }
  return t;
}

long diff_ns(const timespec& a, const timespec& b) {
  return (a.tv_sec - b.tv_sec) * 1000000000L + (a.tv_nsec - b.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage(("missing value after " + a).c_str());
    const char* v = argv[++i];
    if (a == "--interface") {
      o.interface = v;
    } else if (a == "--node") {
      const auto n = positive(v);
      if (!n || *n > rig::canopen::kMaxNodeId) return usage("--node must be 1..127");
      o.node = static_cast<int>(*n);
    } else if (a == "--rig") {
      o.rig = v;
    } else if (a == "--velocity-unit") {
      const std::string u = v;
      if (u == "rpm") {
        o.unit = rig::sim::DriveVelocityUnit::rpm;
      } else if (u == "counts_per_s") {
        o.unit = rig::sim::DriveVelocityUnit::counts_per_s;
      } else {
        return usage("--velocity-unit must be rpm or counts_per_s");
      }
    } else if (a == "--sync-loss-periods") {
      // An emulated or loaded host delivers SYNC late and in bursts; the default (3 periods)
      // is a real drive's.
      const auto n = positive(v);
      if (!n || *n > 100000) return usage("--sync-loss-periods must be 1..100000");
      o.sync_loss_periods = *n;
    } else if (a == "--counts-per-rev" || a == "--position-counts-per-m") {
      const auto n = positive(v);
      if (!n || *n > 0x7FFFFFFFL) return usage((a + " must be a positive integer").c_str());
      (a == "--counts-per-rev" ? o.counts_per_rev : o.position_counts_per_m) = *n;
    } else {
      return usage(("unknown option " + a).c_str());
    }
  }
  if (o.interface.empty()) return usage("--interface is required");

  std::unique_ptr<rig::sim::EhaPlant> plant;
  std::unique_ptr<rig::sim::MotorLoad> load;
  if (!o.rig.empty()) {
    auto doc = rig::config::load(o.rig, {});
    std::optional<rig::sim::EhaParams> params;
    if (doc.root) params = rig::sim::read_eha(*doc.root);
    if (!doc.context->errors.empty() || !params) {
      std::fprintf(stderr, "rigd-sim-drive: %s\n", rig::config::report(*doc.context).c_str());
      return 2;
    }
    plant = std::make_unique<rig::sim::EhaPlant>(*params);
    load = std::make_unique<rig::sim::EhaLoad>(*plant);
  } else {
    rig::sim::ServoDriveParams motor;
    motor.inertia_kg_m2 = 7.75e-3;  // paper 002's motor + pump (config/rigs/paper002.yaml)
    motor.torque_limit_Nm = 71.1;
    motor.speed_limit_radps = 314.16;
    motor.overspeed_radps = 345.6;
    load = std::make_unique<rig::sim::InertiaLoad>(motor);
  }

  rig::socketcan::SocketCanBus bus;
  if (auto r = bus.open(o.interface); !r) {
    std::fprintf(stderr, "rigd-sim-drive: %s\n", r.reason.c_str());
    return 1;
  }
  rig::sim::Cia402DriveConfig config;
  config.node = static_cast<rig::canopen::NodeId>(o.node);
  config.velocity_unit = o.unit;
  config.counts_per_rev = static_cast<std::uint32_t>(o.counts_per_rev);
  config.position_counts_per_m = static_cast<std::uint32_t>(o.position_counts_per_m);
  config.sync_loss_periods = static_cast<std::uint32_t>(o.sync_loss_periods);
  rig::sim::Cia402Drive drive(bus, *load, config);

  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  std::fprintf(stderr, "rigd-sim-drive: node %d on %s, load %s\n", o.node, o.interface.c_str(),
               o.rig.empty() ? "inertia" : o.rig.c_str());

  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  unsigned long steps = 0;
  while (!g_stop.load()) {
    drive.step(kPeriodS);
    ++steps;
    next = add_ns(next, kPeriodNs);
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (diff_ns(now, next) > kMaxLagNs) next = now;
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr) != 0) {
      if (g_stop.load()) break;  // EINTR from the signal
    }
  }
  std::fprintf(stderr, "rigd-sim-drive: stopped after %lu steps (%.3f s), state %s, NMT %s\n",
               steps, drive.time_s(), rig::canopen::cia402::state_name(drive.state()),
               rig::canopen::nmt_state_name(drive.nmt_state()));
  return 0;
}
