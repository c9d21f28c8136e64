// The operator's signals during a run, through the same entry points the SIGINT/SIGTERM handler
// calls: the first ends the test the orderly way, the second drives the outputs safe at once.
// (The orderly SIGTERM path through a real signal is a row of the fault matrix.)
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "app/rig_setup.hpp"
#include "app/run.hpp"
#include "sim/sim_backend.hpp"

namespace rig {
namespace {

app::RigSetup real_time_job(const char* name) {
  const auto out = std::filesystem::temp_directory_path() / name;
  return app::load_rig(RIG_SOURCE_DIR "/config/sim.yaml",
                       {"run.duration_s=3", "run.clock=real", "run.out_dir=" + out.string(),
                        // a shared test machine may pause the thread: no spurious stall trip
                        "watchdog={heartbeat_timeout_s: 1.0}"});
}

TEST(Signals, FirstStopsTheTestOrderlyAndEndsInSafeWithExitZero) {
  app::RigSetup setup = real_time_job("rigd_signal_finish");
  ASSERT_TRUE(setup.ok());
  // The operator stops the test 0.6 s after it started, in test time: a wall-clock delay would
  // race the set-up on a loaded machine and could land before the start (a depressurise then,
  // not a stop).
  bool requested = false;
  const double stop_at_s = setup.plan.low_s + setup.plan.high_s + 0.6;  // loop time
  const app::ProgressFn operator_ = [&](double t, double) {
    if (!requested && t >= stop_at_s) {
      requested = true;
      app::request_finish();
    }
  };
  const auto r = app::run_rig(setup, operator_);
  EXPECT_TRUE(requested);
  EXPECT_EQ(r.exit_code, 0) << r.error;
  EXPECT_EQ(r.trip.code, safety::FaultCode::none);
  EXPECT_EQ(r.final_state, safety::StationState::safe);
  EXPECT_LT(r.duration_s, 2.5);  // it did not run its 3 s
  bool stopped_early = false;
  for (const auto& e : r.events) {
    if (e.kind == safety::EventKind::command_accepted && e.command == safety::Command::stop) {
      stopped_early = e.t_s < 2.5;
    }
  }
  EXPECT_TRUE(stopped_early);
  EXPECT_EQ(r.records_written, r.stats.cycles);
  EXPECT_EQ(r.dropped_records, 0u);
}

TEST(Signals, SecondDrivesTheOutputsSafeAtOnceAndLatchesAnOperatorAbort) {
  app::RigSetup setup = real_time_job("rigd_signal_abort");
  ASSERT_TRUE(setup.ok());
  auto& sim = dynamic_cast<sim::SimBackend&>(*setup.backend);
  bool safe_at_once = false;
  std::thread operator_([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    app::request_finish();
    app::emergency_stop();
    // Right after the call, whatever the RT thread is doing: valve null, hydraulics off.
    safe_at_once = sim.valve_V(0) == 0.0 && sim.hydraulics_command() == Hydraulics::off;
  });
  const auto r = app::run_rig(setup);
  operator_.join();
  EXPECT_TRUE(safe_at_once);
  EXPECT_EQ(r.trip.code, safety::FaultCode::operator_abort);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_DOUBLE_EQ(sim.valve_V(0), 0.0);
  EXPECT_EQ(r.records_written, r.stats.cycles);  // the telemetry up to the end is whole
  EXPECT_EQ(r.dropped_records, 0u);
}

}  // namespace
}  // namespace rig
