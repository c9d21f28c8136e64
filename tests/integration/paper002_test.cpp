// Paper 002's rig (config/paper002.yaml): the pump-controlled main EHA in position control with a
// drive-speed command, and the load simulator in force control on the EHA's rod, both simulated
// and stepped in the same cycle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "app/compare_command.hpp"
#include "app/exit_codes.hpp"
#include "app/run.hpp"

namespace rig {
namespace {

app::RunResult run_paper002(std::vector<std::string> sets, const char* name) {
  sets.push_back(
      "run.out_dir=" +
      (std::filesystem::temp_directory_path() / (std::string("rigd_p002_") + name)).string());
  app::RigSetup setup = app::load_rig(RIG_SOURCE_DIR "/config/paper002.yaml", sets);
  EXPECT_TRUE(setup.ok()) << (setup.errors.empty() ? "" : setup.errors.front().str());
  return app::run_rig(setup);
}

// The rig file's PID (kp 6545 (rad/s)/m, kd 261.8 (rad/s)/(m/s)) on a pump with D / A_H =
// 1.5915e-6 / 1.9635e-3 m/rad: following at speed v, the P and D terms alone need the error
// e = v (1 + K kd) / (K kp), K = D / A_H (the motor follows its speed command within ms). The
// integrator only shrinks it, so 1.5 x that at the sine's peak speed bounds the peak error.
TEST(Paper002, PidPositionLoopOnTheEhaTracksASlowSine) {
  const double amplitude = 0.05, f = 0.1;
  const auto r = run_paper002(
      {"run.duration_s=12", "channels.0.reference={type: sine, amplitude: 0.05, frequency_Hz: 0.1}",
       "channels.1.far_end={type: sine, amplitude: -0.05, frequency_Hz: 0.1}",
       "metrics.window={from_s: 3}"},
      "pid");
  ASSERT_EQ(r.exit_code, 0) << r.error;
  ASSERT_EQ(r.trip.code, safety::FaultCode::none);
  const auto& m = r.channels[0].metrics;
  const double K = 1.5915e-6 / 1.9635e-3;
  const double v_peak = 2.0 * M_PI * f * amplitude;
  const double bound = 1.5 * v_peak * (1.0 + K * 261.8) / (K * 6545.0);
  ASSERT_GT(m.samples, 8000u);
  EXPECT_LT(m.pe, bound);
  EXPECT_LT(m.pe, 0.2 * amplitude);
  EXPECT_GT(m.rmse, 0.0);
}

// 10 kN from the load simulator, ramped in over 1 s, while the main EHA sweeps 50 mm at 0.1 Hz
// (31 mm/s peak: 160 N/mm of error through the 5e6 N/m specimen if the load piston did not
// follow). The force loop with far-end feed-forward must keep the load within 5 % of 10 kN.
TEST(Paper002, LoadSimulatorHoldsTheCommandedLoadWhileTheEhaMoves) {
  const auto r = run_paper002(
      {"run.duration_s=8", "channels.0.reference={type: sine, amplitude: 0.05, frequency_Hz: 0.1}",
       "channels.1.far_end={type: sine, amplitude: -0.05, frequency_Hz: 0.1}",
       "channels.1.reference={type: ramps, points: [{t_s: 0, value: 0}, {t_s: 1, value: 10000}], "
       "blend_s: 0.2}",
       "metrics.window={from_s: 2}"},
      "load");
  ASSERT_EQ(r.exit_code, 0) << r.error;
  ASSERT_EQ(r.trip.code, safety::FaultCode::none);
  ASSERT_EQ(r.channels.size(), 2u);
  const auto& load = r.channels[1].metrics;
  ASSERT_GT(load.samples, 5000u);
  EXPECT_LT(load.pe, 500.0);
  // The main EHA still tracks under the load (its leakage and the oil column's compression at
  // 5 MPa are what the integrator has to take up).
  EXPECT_LT(r.channels[0].metrics.pe, 0.2 * 0.05);
}

// Peak position error of the scenario's fuzzy PID and PID variants (the adaptive backstepping
// variant is dropped to save run time).
struct FuzzyVsPid {
  double fuzzy = 0.0, pid = 0.0;
};
FuzzyVsPid fuzzy_vs_pid(const std::string& name) {
  app::Scenario s = app::load_scenario(RIG_SOURCE_DIR "/config/scenarios/" + name + ".yaml");
  EXPECT_TRUE(s.ok()) << (s.errors.empty() ? "" : s.errors.front().str());
  std::erase_if(s.variants,
                [](const app::Variant& v) { return v.name != "fuzzy PID" && v.name != "PID"; });
  EXPECT_EQ(s.variants.size(), 2u) << name;
  app::CompareOptions options;
  options.quiet = true;
  options.out_dir = (std::filesystem::temp_directory_path() / ("rigd_p002_fuzzy_" + name)).string();
  const app::CompareResult c = app::run_compare(s, options);
  EXPECT_EQ(c.exit_code, app::kExitOk) << name;
  FuzzyVsPid r;
  for (const auto& v : c.variants) {
    EXPECT_EQ(v.run.trip.code, safety::FaultCode::none) << name << " " << v.variant;
    (v.variant == "fuzzy PID" ? r.fuzzy : r.pid) = v.run.channels.at(0).metrics.pe;
  }
  return r;
}

// Paper 002 sec. IV-C: the fuzzy PID beats the PID in all three case studies. Asserted with a
// 20 % margin on the peak error.
TEST(Paper002, FuzzyPidHasSmallerPeakErrorThanPidInEveryCase) {
  for (const char* name : {"paper002-case1", "paper002-case2", "paper002-case3"}) {
    const FuzzyVsPid r = fuzzy_vs_pid(name);
    ASSERT_GT(r.pid, 0.0) << name;
    EXPECT_LT(r.fuzzy, 0.8 * r.pid) << name;
  }
}

// Case 2's peak error comes at the sine's peak speed, with ec ~ 0 and |e| beyond the 3 mm of
// E = PB, so rule (PB, ZO) holds: Kp = kp + 2 dkp_scale = 6545 + 2 * 4000 (rad/s)/m and
// Kd <= kd = 261.8 (dKd = NB there). The P + D velocity-error bound of the PID test above,
// e = v (1 + K kd) / (K Kp), with 1.25 x margin, then bounds the peak error; with the PID's
// own Kp the same bound would be 2.2 x larger.
TEST(Paper002, FuzzyPidCase2PeakErrorIsBoundedByItsScheduledGain) {
  const double K = 1.5915e-6 / 1.9635e-3;
  const double v_peak = 2.0 * M_PI * 0.5 * 0.05;
  const double bound = 1.25 * v_peak * (1.0 + K * 261.8) / (K * (6545.0 + 2.0 * 4000.0));
  const FuzzyVsPid r = fuzzy_vs_pid("paper002-case2");
  EXPECT_LT(r.fuzzy, bound);
  EXPECT_GT(r.fuzzy, 3e-3);  // the premise: E saturated at PB
}

}  // namespace
}  // namespace rig
