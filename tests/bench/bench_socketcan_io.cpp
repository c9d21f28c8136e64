// The socketcan backend's per-cycle cost above the CAN socket, for 1 and 4 drives: read() drains
// each drive's TPDO1 (statusword, velocity actual) and TPDO2 (position actual) and runs the
// heartbeat consumer; write() sends one SYNC and one RPDO1 per drive through the CiA 402 state
// machine's controlword. "replay": a CanBus that hands out the frames an Operation Enabled drive
// would have sent and counts what is sent (the backend's own work); "sim_drive": the simulated
// CiA 402 drive on the in-process bus answers, its speed loop and motor included.
#if __has_include("socketcan/socketcan_backend.hpp")
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "canopen/cob_id.hpp"
#include "canopen/in_process_bus.hpp"
#include "canopen/profile.hpp"
#include "sim/cia402_drive.hpp"
#include "socketcan/socketcan_backend.hpp"

namespace {

using rig::canopen::CanFrame;

// Operation Enabled, remote, target reached (CiA 402 statusword bits 0-2, 5, 9, 10).
constexpr std::uint64_t kOperationEnabled = 0x0637;

class ReplayBus final : public rig::canopen::CanBus {
 public:
  explicit ReplayBus(std::size_t drives) : drives_(drives) {}
  // The frames of cycle k: each drive's TPDO1 and TPDO2, then a heartbeat every 20th cycle.
  void arm(std::uint64_t k) noexcept {
    count_ = 0;
    next_ = 0;
    for (std::size_t d = 0; d < drives_; ++d) {
      const auto node = static_cast<rig::canopen::NodeId>(d + 1);
      const std::array<std::uint64_t, 2> tpdo1{kOperationEnabled, 1500u + (k & 7u)};
      const std::array<std::uint64_t, 1> tpdo2{static_cast<std::uint32_t>(k * 13u)};
      rig::canopen::pack(rig::canopen::kTpdo1Map, tpdo1.data(),
                         push(rig::canopen::tpdo_id(1, node)));
      rig::canopen::pack(rig::canopen::kTpdo2Map, tpdo2.data(),
                         push(rig::canopen::tpdo_id(2, node)));
      if (k % 20 == 0) {
        CanFrame& hb = push(0x700u + node);
        hb.len = 1;
        hb.data[0] = 0x05;  // operational
      }
    }
  }
  bool send(const CanFrame&) noexcept override {
    ++sent_;
    return true;
  }
  bool receive(CanFrame& frame) noexcept override {
    if (next_ == count_) return false;
    frame = frames_[next_++];
    return true;
  }
  [[nodiscard]] std::uint64_t sent() const noexcept { return sent_; }

 private:
  CanFrame& push(std::uint32_t id) noexcept {
    CanFrame& f = frames_[count_++];
    f = CanFrame{};
    f.id = id;
    return f;
  }
  std::size_t drives_;
  std::array<CanFrame, 3 * rig::kMaxChannels> frames_{};
  std::size_t count_ = 0;
  std::size_t next_ = 0;
  std::uint64_t sent_ = 0;
};

rig::socketcan::SocketCanConfig config(std::size_t drives) {
  rig::socketcan::SocketCanConfig c;
  c.interface = "bench";
  for (std::size_t d = 0; d < drives; ++d) {
    rig::socketcan::DriveEntry e;
    e.drive.node = static_cast<rig::canopen::NodeId>(d + 1);
    e.channel = d;
    e.drive.heartbeat_timeout_s = 0.1;
    c.drives.push_back(e);
  }
  return c;
}

void BM_SocketCanCycle_Replay(benchmark::State& state) {
  const auto drives = static_cast<std::size_t>(state.range(0));
  ReplayBus bus(drives);
  rig::socketcan::SocketCanBackend backend(config(drives), &bus);
  rig::Sample sample;
  rig::CommandSet cmd;
  cmd.station.hydraulics = rig::Hydraulics::high;
  std::uint64_t k = 0;
  for (auto _ : state) {
    bus.arm(k);
    sample.t_s = 1e-3 * static_cast<double>(k);
    benchmark::DoNotOptimize(backend.read(sample));
    for (std::size_t d = 0; d < drives; ++d) {
      cmd.ch[d].drive_speed_radps = 50.0 * std::sin(sample.t_s + static_cast<double>(d));
    }
    benchmark::DoNotOptimize(backend.write(cmd));
    ++k;
  }
  state.counters["frames_sent_per_cycle"] =
      static_cast<double>(bus.sent()) / static_cast<double>(state.iterations());
}

void BM_SocketCanCycle_SimDrive(benchmark::State& state) {
  rig::canopen::InProcessBus bus;
  auto& master_end = bus.attach();
  auto& drive_end = bus.attach();
  rig::sim::ServoDriveParams motor;
  motor.inertia_kg_m2 = 7.75e-3;
  motor.torque_limit_Nm = 71.1;
  motor.speed_limit_radps = 314.16;
  motor.overspeed_radps = 345.6;
  rig::sim::InertiaLoad load(motor);
  rig::sim::Cia402Drive drive(drive_end, load, {});
  double t_s = 0.0;
  const rig::socketcan::Waiter waiter{[&t_s] { return t_s; },
                                      [&] {
                                        drive.step(1e-4);
                                        t_s += 1e-4;
                                      }};
  rig::socketcan::SocketCanBackend backend(config(1), &master_end, waiter);
  if (auto r = backend.open(); !r) {
    state.SkipWithError(r.reason.c_str());
    return;
  }
  rig::Sample sample;
  rig::CommandSet cmd;
  cmd.station.hydraulics = rig::Hydraulics::high;
  for (auto _ : state) {
    sample.t_s = t_s;
    benchmark::DoNotOptimize(backend.read(sample));
    cmd.ch[0].drive_speed_radps = 50.0 * std::sin(t_s);
    benchmark::DoNotOptimize(backend.write(cmd));
    drive.step(1e-3);
    t_s += 1e-3;
  }
  state.counters["enabled"] = backend.drive(0).operation_enabled() ? 1.0 : 0.0;
}

}  // namespace

BENCHMARK(BM_SocketCanCycle_Replay)->Arg(1)->Arg(4);
BENCHMARK(BM_SocketCanCycle_SimDrive);
#else
#include <benchmark/benchmark.h>  // built without hal/socketcan: nothing to time
#endif
BENCHMARK_MAIN();
