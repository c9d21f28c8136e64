// The load simulator's own problem (papers 000, 001, 003): a second actuator moves the far end of
// the specimen and so forces an "extraneous force" into the force loop. And a rig with two
// actuator channels stepped in the same cycle.
#include <gtest/gtest.h>

#include <fstream>

#include "app/run.hpp"

namespace rig {
namespace {

std::string out_dir(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("rigd_ls_") + name)).string();
}

app::RunResult run_default(std::vector<std::string> sets, const char* name) {
  sets.push_back("run.out_dir=" + out_dir(name));
  app::RigSetup setup = app::load_rig(RIG_SOURCE_DIR "/config/sim.yaml", sets);
  EXPECT_TRUE(setup.ok()) << (setup.errors.empty() ? "" : setup.errors.front().str());
  return app::run_rig(setup);
}

// Velocity synchronisation (paper 001's VPID): the far end moving at v needs a load flow A_p v
// just to keep the specimen's length, i.e. a valve command A_p v / K_q. For paper 000's rig
// A_p = 1.88e-3 m^2 and K_q = 6.0e-5 m^3/s per volt at the loaded drop (config/sim.yaml), so
// velocity_ff = A_p / K_q = 31 V/(m/s). A 4 mm, 2 Hz far-end motion through the 5e5 N/m specimen
// is a 2000 N extraneous-force amplitude; the feed-forward must remove most of its effect.
TEST(LoadSimulator, VelocityFeedForwardRemovesMostOfTheExtraneousForce) {
  const std::string motion = "channels.0.far_end={type: sine, amplitude: 0.004, frequency_Hz: 2}";
  const auto plain = run_default({motion, "channels.0.controller.velocity_ff=0"}, "plain");
  const double velocity_ff = 1.88e-3 / 6.0e-5;
  const auto synced = run_default(
      {motion, "channels.0.controller.velocity_ff=" + std::to_string(velocity_ff)}, "synced");
  ASSERT_EQ(plain.exit_code, 0) << plain.error;
  ASSERT_EQ(synced.exit_code, 0) << synced.error;
  const double rmse_plain = plain.channels[0].metrics.rmse;
  const double rmse_synced = synced.channels[0].metrics.rmse;
  // The motion really disturbs the loop: far worse than the undisturbed job's < 100 N.
  EXPECT_GT(rmse_plain, 200.0);
  EXPECT_LT(rmse_synced, rmse_plain / 4.0);
}

TEST(LoadSimulator, TwoChannelsAreSteppedTogetherAndEachTracksItsOwnReference) {
  const auto file = std::filesystem::temp_directory_path() / "rigd_two_channels.yaml";
  {
    std::ofstream f(file);
    const std::string rig = RIG_SOURCE_DIR "/config/rigs/paper000.yaml";
    f << "run: {duration_s: 3, fade_s: 0.2, out_dir: " << out_dir("two") << "}\n"
      << "metrics: {window: {from_s: 2}}\n"
      << "channels:\n";
    for (const char* amplitude : {"3000", "1000"}) {
      f << "  - name: f" << amplitude << "\n"
        << "    reference: {type: sine, amplitude: " << amplitude << ", frequency_Hz: 1}\n"
        << "    controller: {type: pid, kp: 0.0012, ki: 0.03, kff: 6.0e-5}\n";
    }
    f << "hal:\n  backend: sim\n  sim:\n    channels:\n"
      << "      - plant: " << rig << "\n      - plant: " << rig << "\n";
  }
  app::RigSetup setup = app::load_rig(file.string(), {});
  ASSERT_TRUE(setup.ok()) << setup.errors.front().str();
  const auto r = app::run_rig(setup);
  ASSERT_EQ(r.exit_code, 0) << r.error;
  ASSERT_EQ(r.channels.size(), 2u);
  EXPECT_EQ(r.channels[0].name, "f3000");
  EXPECT_EQ(r.channels[1].name, "f1000");
  for (const auto& c : r.channels) EXPECT_LT(c.metrics.rmse, 100.0) << c.name;
  // Errors scale with the amplitude on identical plants: each channel follows its own reference.
  EXPECT_GT(r.channels[0].metrics.pe, r.channels[1].metrics.pe);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace rig
