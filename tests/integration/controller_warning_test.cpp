// A controller's latched condition (TVCRC's |z1| reaching k_b) reaches the run's report: the
// summary, metrics.json and the compare table, not only a telemetry column.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "app/compare_command.hpp"
#include "app/metrics_report.hpp"

namespace rig::app {
namespace {

TEST(ControllerWarning, BarrierReachedIsReportedByTheRun) {
  const Scenario s = load_scenario(RIG_SOURCE_DIR "/config/scenarios/paper000-case1.yaml",
                                   {"run.duration_s=2", "channels.0.controller.barrier.kc_N=40",
                                    "channels.0.controller.barrier.kc_ripple_N=4"});
  ASSERT_TRUE(s.ok()) << s.errors.front().str();
  CompareOptions options;
  options.quiet = true;
  options.out_dir = (std::filesystem::temp_directory_path() / "rigd_barrier").string();
  const CompareResult c = run_compare(s, options);
  ASSERT_EQ(c.variants.size(), 2u);
  // Without its observers the TVCRC's ~100 N error cannot stay inside a 40 N barrier.
  const auto& without = c.variants[1].run;
  EXPECT_EQ(without.trip.code, safety::FaultCode::none);  // a warning, not a fault
  ASSERT_FALSE(without.channels[0].warning.empty());
  EXPECT_NE(without.channels[0].warning.find("k_b"), std::string::npos);
  std::ifstream json(without.metrics_json);
  std::stringstream text;
  text << json.rdbuf();
  EXPECT_NE(text.str().find("warning.force"), std::string::npos) << text.str();
}

TEST(ControllerWarning, ShippedBarrierIsNeverReached) {
  const Scenario s =
      load_scenario(RIG_SOURCE_DIR "/config/scenarios/paper000-case1.yaml", {"run.duration_s=3"});
  ASSERT_TRUE(s.ok());
  CompareOptions options;
  options.quiet = true;
  options.out_dir = (std::filesystem::temp_directory_path() / "rigd_barrier_ok").string();
  for (const auto& v : run_compare(s, options).variants) {
    EXPECT_TRUE(v.run.channels[0].warning.empty()) << v.variant;
  }
}

}  // namespace
}  // namespace rig::app
