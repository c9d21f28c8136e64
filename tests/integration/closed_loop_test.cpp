// The default job (config/sim.yaml) closed on the simulated rig of paper 000, in virtual time,
// checked on every cycle of its telemetry as well as through its metrics.
//
// Error bound: the command feed-forward kff = 6e-5 V/(N/s) inverts the rig's force-rate gain
// to within the valve's square-root load dependence: over the +/-1.6 MPa load-pressure swing of a
// 3000 N sine the per-land drop varies by ~25 %, so the flow gain, and the feed-forward's error,
// by about +/-13 %. That residue, 0.13 * 3000 N * 2 pi/s = 2.5e3 N/s of force rate, is left to
// the PI loop, whose gain kp * 1.6e4 N/s/V = 19 1/s turns it into an error amplitude of about
// 2.5e3 / 19 = 130 N. So |e| < 150 N on every cycle once the soft start has settled (t > 3 s:
// the envelope 1 - exp(-0.5 t^3) is still 2 % short of 1 at t = 2 s),
// and RMSE < 100 N (a sinusoidal error of amplitude 130 N has RMS 92 N).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "app/run.hpp"
#include "sim/sim_backend.hpp"
#include "support/telemetry_table.hpp"

namespace rig {
namespace {

using Csv = testing::TelemetryTable;

app::RigSetup default_job(std::vector<std::string> sets, const std::string& out) {
  sets.push_back("run.out_dir=" + out);
  return app::load_rig(RIG_SOURCE_DIR "/config/sim.yaml", sets);
}

std::string out_dir(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("rigd_it_") + name)).string();
}

TEST(ClosedLoop, DefaultJobTracksTheSineOnEveryCycleAndEndsSafe) {
  const std::string out = out_dir("default");
  app::RigSetup setup = default_job({}, out);
  ASSERT_TRUE(setup.ok()) << setup.errors.front().str();
  const app::RunResult r = app::run_rig(setup);
  ASSERT_EQ(r.exit_code, 0) << r.error;
  EXPECT_EQ(r.trip.code, safety::FaultCode::none);
  EXPECT_EQ(r.dropped_records, 0u);
  EXPECT_EQ(r.records_written, r.stats.cycles);
  EXPECT_EQ(r.final_state, safety::StationState::safe);

  ASSERT_EQ(r.channels.size(), 1u);
  const auto& m = r.channels[0].metrics;
  EXPECT_LT(m.rmse, 100.0);
  EXPECT_LT(m.pe, 150.0);
  EXPECT_GT(m.samples, 4900u);

  const Csv csv = testing::read_telemetry(r.telemetry_csv);
  ASSERT_EQ(csv.rows.size(), r.stats.cycles);
  const auto t = csv.column("t_s");
  const auto e = csv.column("force.error_N");
  const auto ref = csv.column("force.reference_N");
  const auto valve = csv.column("force.valve_V");
  double peak_ref = 0.0;
  for (const auto& row : csv.rows) {
    ASSERT_LE(std::abs(row[valve]), 10.0);
    ASSERT_TRUE(std::isfinite(row[e]));
    peak_ref = std::max(peak_ref, std::abs(row[ref]));
    if (row[t] > 3.0 && row[t] <= 10.0) {
      ASSERT_LT(std::abs(row[e]), 150.0) << "at t = " << row[t];
    }
  }
  EXPECT_NEAR(peak_ref, 3000.0, 1.0);  // the test really asked for 3000 N
  // The station sequence around the test: 0.1 s low, 0.3 s high, then 10 s RUNNING (both ends
  // included), the 0.5 s stop ramp (its last cycle is recorded as HYDRAULICS_HIGH), back down.
  std::map<int, int> in_state;
  for (const auto& row : csv.rows) ++in_state[static_cast<int>(row[csv.column("state")])];
  const auto count = [&](safety::StationState st) { return in_state[static_cast<int>(st)]; };
  EXPECT_EQ(count(safety::StationState::running), 10001);
  EXPECT_EQ(count(safety::StationState::stopping), 499);
  EXPECT_EQ(count(safety::StationState::hydraulics_low), 100 + 100);
  EXPECT_EQ(count(safety::StationState::fault), 0);
  EXPECT_EQ(static_cast<int>(csv.rows.back()[csv.column("state")]),
            static_cast<int>(safety::StationState::safe));
  // The fade ends at zero and the last cycle drove the valve to null.
  EXPECT_NEAR(csv.rows.back()[ref], 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.final_command.ch[0].valve_V, 0.0);
  auto& sim = dynamic_cast<sim::SimBackend&>(*setup.backend);
  EXPECT_DOUBLE_EQ(sim.valve_V(0), 0.0);
}

TEST(ClosedLoop, SameSeedGivesTheSameRunBitForBit) {
  app::RigSetup a = default_job({"run.duration_s=1"}, out_dir("seed_a"));
  app::RigSetup b = default_job({"run.duration_s=1"}, out_dir("seed_b"));
  const auto ra = app::run_rig(a);
  const auto rb = app::run_rig(b);
  ASSERT_EQ(ra.exit_code, 0);
  ASSERT_EQ(rb.exit_code, 0);
  EXPECT_EQ(ra.channels[0].metrics.rmse, rb.channels[0].metrics.rmse);
  EXPECT_EQ(ra.channels[0].metrics.pe, rb.channels[0].metrics.pe);
}

TEST(ClosedLoop, ForceLimitBreachFaultsKeepsTelemetryToTheFaultAndEndsSafe) {
  const std::string out = out_dir("limit");
  // A 3000 N test against a 2000 N limit must trip on the way up.
  app::RigSetup setup = default_job({"channels.0.limits.force_N.upper=2000"}, out);
  ASSERT_TRUE(setup.ok());
  const app::RunResult r = app::run_rig(setup);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.trip.code, safety::FaultCode::limit);
  EXPECT_GT(r.trip.value, 2000.0);
  EXPECT_DOUBLE_EQ(r.final_command.ch[0].valve_V, 0.0);

  const Csv csv = testing::read_telemetry(r.telemetry_csv);
  const auto t = csv.column("t_s");
  const auto fault = csv.column("fault");
  const auto valve = csv.column("force.valve_V");
  bool seen_fault = false;
  for (const auto& row : csv.rows) {
    if (row[fault] != 0.0) {
      // From the detecting cycle on, the valve is at null.
      if (!seen_fault) {
        EXPECT_NEAR(row[t], r.trip.t_s, 1e-9);
      }
      seen_fault = true;
      ASSERT_EQ(row[valve], 0.0) << "at t = " << row[t];
    }
  }
  EXPECT_TRUE(seen_fault);
  EXPECT_GT(csv.rows.size(), 100u);  // the record before the fault is all there
  std::ifstream metrics(r.metrics_json);
  std::stringstream json;
  json << metrics.rdbuf();
  EXPECT_NE(json.str().find("\"limit\""), std::string::npos);
}

TEST(ClosedLoop, BadConfigNeverStartsTheLoop) {
  const std::string out = out_dir("bad");
  std::filesystem::remove_all(out);
  app::RigSetup setup = default_job({"channels.0.controller.kp=-1"}, out);
  ASSERT_FALSE(setup.ok());
  EXPECT_EQ(setup.errors.front().where, "--set channels.0.controller.kp=-1");
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace rig
