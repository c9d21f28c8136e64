// rigd compare: every variant runs on the same rig and seed, the table and summary files come
// out in the scenario's order, and a mistake in any variant is reported in the scenario file
// before anything runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/compare_command.hpp"
#include "app/exit_codes.hpp"

namespace rig::app {
namespace {

std::filesystem::path temp(const char* name) {
  return std::filesystem::temp_directory_path() / name;
}

TEST(Compare, RunsEveryVariantInOrderAndWritesTheSummary) {
  const Scenario s =
      load_scenario(RIG_SOURCE_DIR "/config/scenarios/sim-feedforward.yaml", {"run.duration_s=3"});
  ASSERT_TRUE(s.ok()) << s.errors.front().str();
  ASSERT_EQ(s.variants.size(), 4u);
  CompareOptions options;
  options.out_dir = temp("rigd_compare").string();
  options.quiet = true;
  const CompareResult c = run_compare(s, options);
  ASSERT_EQ(c.exit_code, kExitOk);
  ASSERT_EQ(c.variants.size(), 4u);
  EXPECT_EQ(c.variants[0].variant, "PI + command feed-forward");
  EXPECT_EQ(c.variants[1].variant, "PI");
  for (const auto& v : c.variants) {
    EXPECT_EQ(v.run.dropped_records, 0u);
    // Same sequence for every variant: the same number of cycles, each one recorded.
    EXPECT_EQ(v.run.stats.cycles, c.variants[0].run.stats.cycles);
    EXPECT_EQ(v.run.records_written, v.run.stats.cycles);
    EXPECT_TRUE(std::filesystem::exists(options.out_dir + "/" + v.slug + "/telemetry.csv"));
  }
  // What each term buys, on the same plant and seed.
  const auto rmse = [&](std::size_t i) { return c.variants[i].run.channels[0].metrics.rmse; };
  EXPECT_LT(rmse(0), rmse(1) / 3.0);  // command feed-forward
  EXPECT_LT(rmse(3), rmse(2) / 3.0);  // velocity synchronisation against the far-end motion

  std::ifstream json(options.out_dir + "/summary.json");
  std::stringstream text;
  text << json.rdbuf();
  const std::string j = text.str();
  for (const char* key : {"\"variant\"", "\"controller\"", "\"pe\"", "\"rmse\"", "\"mean_abs\"",
                          "\"std_abs\"", "\"cycles\"", "\"dropped_records\""}) {
    EXPECT_NE(j.find(key), std::string::npos) << key;
  }
  EXPECT_LT(j.find("PI + command feed-forward"), j.find("\"PI\""));
  EXPECT_TRUE(std::filesystem::exists(options.out_dir + "/summary.csv"));
}

TEST(Compare, ErrorInALaterVariantPointsIntoTheScenarioFileAndNothingRuns) {
  const auto dir = temp("rigd_compare_bad");
  std::filesystem::create_directories(dir);
  const auto file = dir / "bad.yaml";
  std::ofstream(file) << "scenario: bad gains\n"
                      << "rig: " << RIG_SOURCE_DIR << "/config/sim.yaml\n"
                      << "variants:\n"
                      << "  - name: good\n"
                      << "    controller: {type: pid, kp: 0.001}\n"
                      << "  - name: bad\n"
                      << "    controller:\n"
                      << "      type: pid\n"
                      << "      kp: -3\n";
  const Scenario s = load_scenario(file.string());
  ASSERT_EQ(s.errors.size(), 1u);
  EXPECT_EQ(s.errors[0].where, file.string() + ":9:11");
  EXPECT_EQ(s.errors[0].key, "channels[0].controller.kp");
  EXPECT_NE(s.errors[0].message.find("variant 'bad'"), std::string::npos);
  CompareOptions options;
  options.scenario = file.string();
  options.out_dir = (dir / "out").string();
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(compare_command(options), kExitConfig);
  (void)::testing::internal::GetCapturedStderr();
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rig::app
