// ARCHITECTURE.md: no heap allocation on the RT path after start-up. The global operator new of
// this test binary counts allocations made on the calling thread while counting is switched on;
// thousands of full cycles (sim read, estimate, reference, interlocks, controller, write,
// telemetry push) must not allocate once.
#include <gtest/gtest.h>

#include "app/rig_setup.hpp"
#include "app/scenario.hpp"
#include "app/serve_bridge.hpp"
#include "control/controller_handoff.hpp"
#include "rt/clock.hpp"
#include "rt/cycle.hpp"
#include "safety/event_log.hpp"
#include "support/allocation_counter.hpp"
#include "telemetry/columns.hpp"
#include "telemetry/writer.hpp"

namespace rig {
namespace {

long allocations_over_cycles(app::RigSetup setup, int cycles) {
  EXPECT_TRUE(setup.ok()) << (setup.errors.empty() ? "" : setup.errors.front().str());
  if (!setup.ok()) return -1;
  EXPECT_TRUE(setup.backend->open().ok);

  std::vector<telemetry::ChannelLayout> layout;
  for (const auto& c : setup.channels) layout.push_back({c.name, c.controlled, {}});
  telemetry::Writer writer(telemetry::Columns(layout), 1 << 14, 1);
  const auto csv = std::filesystem::temp_directory_path() / "rigd_alloc_test.csv";
  EXPECT_TRUE(writer.start(csv, {}).ok);

  setup.plan.duration_s = 1e6;  // steady state: no stop within the counted cycles
  // Everything the daemon's cycle reports to: events, the output gate, the heartbeat, the
  // flight recorder and the run sequence.
  rt::RunSequence sequence(rt::sequence_plan(setup.plan));
  safety::EventLog events(4096);
  safety::OutputGate gate;
  safety::Heartbeat heartbeat;
  telemetry::FlightRecorder recorder(setup.recorder, setup.loop.period_s);
  rt::CycleIo io{&writer, &events, &gate, &heartbeat, &recorder, &sequence};
  rt::Cycle cycle(*setup.backend, setup.channels, io, setup.plan,
                  {telemetry::Window{0.0, 1e9, false}});
  cycle.arm(0.0);
  // Warm-up: first-touch work (lazy statics, first cycle) is allowed before steady state; the
  // sequence pressurises and starts the test meanwhile.
  const int warm_up = static_cast<int>((setup.plan.low_s + setup.plan.high_s) / 1e-3) + 100;
  for (int k = 0; k < warm_up; ++k) (void)cycle.step(k * 1e-3, k, rt::monotonic_ns(), 0.0);
  EXPECT_EQ(cycle.state(), safety::StationState::running);

  long allocations = 0;
  {
    const testing::CountAllocations counter;
    for (int k = warm_up; k < warm_up + cycles; ++k) {
      (void)cycle.step(k * 1e-3, static_cast<std::uint64_t>(k), rt::monotonic_ns(), 0.0);
    }
    EXPECT_EQ(cycle.interlock().first_trip().code, safety::FaultCode::none);
    // The fault path too: the trip, its events, the flight recorder's trigger, FAULT cycles.
    cycle.trip({safety::FaultCode::operator_abort, 0, 0.0, 0.0, 0.0});
    for (int k = warm_up + cycles; k < warm_up + cycles + 100; ++k) {
      (void)cycle.step(k * 1e-3, static_cast<std::uint64_t>(k), rt::monotonic_ns(), 0.0);
    }
    allocations = counter.count();
  }
  writer.stop();
  EXPECT_EQ(writer.dropped(), 0u);
  EXPECT_EQ(events.dropped(), 0u);
  EXPECT_EQ(cycle.state(), safety::StationState::fault);
  EXPECT_TRUE(recorder.frozen());
  std::filesystem::remove(csv);
  return allocations;
}

TEST(RealTimePath, FullCycleAllocatesNothingInSteadyState) {
  EXPECT_EQ(allocations_over_cycles(app::load_rig(RIG_SOURCE_DIR "/config/sim.yaml", {}), 10000),
            0);
}

// Every controller of the shipped scenarios, in its scenario's own rig, through the full cycle.
TEST(RealTimePath, EveryShippedControllerAllocatesNothingInSteadyState) {
  for (const char* name : {"paper000-case1", "paper000-experiment", "paper004-step",
                           "paper003-large-load", "paper001-1hz",
                           // the EHA and its coupled load simulator; the drive-command laws
                           "paper002-case2"}) {
    const app::Scenario s =
        app::load_scenario(std::string(RIG_SOURCE_DIR "/config/scenarios/") + name + ".yaml");
    ASSERT_TRUE(s.ok()) << name << ": " << s.errors.front().str();
    for (const auto& v : s.variants) {
      EXPECT_EQ(allocations_over_cycles(app::variant_setup(s, v), 5000), 0)
          << name << " / " << v.name;
    }
  }
}

TEST(RealTimePath, CountingReallyCountsAllocations) {
  // The probe itself must be able to fail: an allocation on this thread while counting shows up.
  long allocations = 0;
  {
    const testing::CountAllocations counter;
    void* p = ::operator new(64);  // a direct call: the compiler may not elide it
    asm volatile("" : : "r"(p) : "memory");
    ::operator delete(p);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 1);
}

}  // namespace
}  // namespace rig

namespace rig {
namespace {

// rigd serve's RT side: the operator command queue drained at the top of the cycle, the
// decision read back from the supervisor's event, the status snapshot published through the
// seqlock and the telemetry tap -- none of it may allocate either.
TEST(RealTimePath, ServeCommandDrainAndStatusPublishAllocateNothing) {
  app::RigSetup setup = app::load_rig(RIG_SOURCE_DIR "/config/sim.yaml", {});
  ASSERT_TRUE(setup.ok());
  ASSERT_TRUE(setup.backend->open().ok);
  setup.plan.duration_s = 1e6;
  safety::EventLog events(4096);
  app::ServeBridge bridge(events, setup.loop.period_s, setup.channels.size());
  telemetry::Writer writer(
      telemetry::Columns({{setup.channels[0].name, setup.channels[0].controlled, {}}}), 1 << 14, 1);
  const auto csv = std::filesystem::temp_directory_path() / "rigd_serve_alloc_test.csv";
  ASSERT_TRUE(writer.start(csv, {}).ok);
  bridge.set_telemetry(&writer);
  rt::CycleIo io{nullptr, &bridge, nullptr, nullptr, nullptr, nullptr};
  rt::Cycle cycle(*setup.backend, setup.channels, io, setup.plan,
                  {telemetry::Window{0.0, 1e9, false}});
  cycle.set_hook(&bridge);
  rt::VirtualClock clock;
  rt::Loop loop(setup.loop, clock, cycle);  // only for its stats in the snapshot
  bridge.attach(loop, setup.loop.period_s, setup.channels.size());
  bridge.enable_tap(true);
  cycle.arm(0.0);
  std::uint64_t k = 0;
  const auto steps = [&](int n) {
    for (int i = 0; i < n; ++i, ++k) {
      (void)cycle.step(static_cast<double>(k) * 1e-3, k, rt::monotonic_ns(), 0.0);
    }
  };
  steps(100);  // warm-up
  long allocations = 0;
  int accepted = 0;
  int refused = 0;
  {
    const testing::CountAllocations counter;
    using safety::Command;
    std::uint64_t token = 1;
    for (const Command c : {Command::start /* refused in SAFE */, Command::hydraulics_low,
                            Command::hydraulics_high, Command::start}) {
      EXPECT_TRUE(bridge.submit({token++, c}));
      steps(300);
    }
    steps(2000);  // RUNNING: 40 snapshots, 400 tapped records
    app::CommandOutcome o;
    while (bridge.poll_outcome(o)) (o.accepted ? accepted : refused) += 1;
    telemetry::Record r;
    while (bridge.poll_tap(r)) {
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(accepted, 3);
  EXPECT_EQ(refused, 1);
  const app::StatusSnapshot s = bridge.status();
  EXPECT_EQ(s.state, safety::StationState::running);
  EXPECT_GE(bridge.status_version(), 40u);
  writer.stop();
  // 100 + 300 SAFE cycles at one record a second, then 2900 out of SAFE, every one.
  EXPECT_GE(writer.written(), 2900u);
  EXPECT_LE(writer.written(), 2900u + 2u);
  std::filesystem::remove(csv);
  setup.backend->close();
}

// A live retune's swap happens on the RT thread: the cycle that takes the offered controller
// (and tells it bumpless_from) allocates nothing, nor do the cycles after it.
TEST(RealTimePath, LiveRetuneTakeoverAllocatesNothing) {
  app::RigSetup setup = app::load_rig(RIG_SOURCE_DIR "/config/sim.yaml", {});
  app::RigSetup retuned =
      app::load_rig(RIG_SOURCE_DIR "/config/sim.yaml", {"channels.0.controller.kp=0.0024"});
  ASSERT_TRUE(setup.ok() && retuned.ok());
  ASSERT_TRUE(setup.backend->open().ok);
  setup.plan.duration_s = 1e6;
  control::ControllerHandoff handoff;
  rt::CycleIo io;
  io.handoffs = &handoff;
  rt::Cycle cycle(*setup.backend, setup.channels, io, setup.plan,
                  {telemetry::Window{0.0, 1e9, false}});
  cycle.arm(0.0);
  std::uint64_t k = 0;
  const auto steps = [&](int n) {
    for (int i = 0; i < n; ++i, ++k) {
      (void)cycle.step(static_cast<double>(k) * 1e-3, k, rt::monotonic_ns(), 0.0);
    }
  };
  using safety::Command;
  for (const Command c : {Command::hydraulics_low, Command::hydraulics_high, Command::start}) {
    cycle.command(c);
    steps(300);
  }
  ASSERT_EQ(cycle.state(), safety::StationState::running);
  const control::Controller* next = retuned.channels[0].controller.get();
  ASSERT_TRUE(handoff.offer(retuned.channels[0].controller));
  long allocations = 0;
  {
    const testing::CountAllocations counter;
    steps(500);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(setup.channels[0].controller.get(), next) << "the offered controller took over";
  EXPECT_NE(handoff.collect(), nullptr);
  EXPECT_EQ(cycle.state(), safety::StationState::running);
  setup.backend->close();
}

}  // namespace
}  // namespace rig
