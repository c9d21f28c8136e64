// The fault-injection suite: every fault kind of the sim injected into the commissioned default
// job (src/app/fault_matrix.cpp), each judged on the action, the cycles to it, the true force
// beyond its limit, the records kept and reset/re-arm; and the JSON the tool writes.
#include "app/fault_matrix.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

namespace rig::app {
namespace {

TEST(FaultMatrix, EveryInjectedFaultGetsItsActionInTimeAndKeepsEveryRecord) {
  FaultMatrixOptions options;
  options.out_dir = std::filesystem::temp_directory_path() / "rigd_fault_matrix";
  const auto rows = run_fault_matrix(options);
  ASSERT_GE(rows.size(), 16u);  // 14 sim injections + overrun + SIGTERM
  for (const auto& r : rows) {
    SCOPED_TRACE(r.fault + " (" + r.note + ")");
    EXPECT_EQ(r.action, r.expected);
    EXPECT_GE(r.cycles_to_safe, 0);
    EXPECT_LE(r.cycles_to_safe, r.max_cycles);
    EXPECT_LE(r.peak_over_limit_N, options.margin_N);
    EXPECT_EQ(r.dropped_records, 0u);
    EXPECT_TRUE(r.records_whole);
    EXPECT_NE(r.rearm, "NO");
    EXPECT_TRUE(r.passed);
  }
  // Invalid signals and NaN: safe within 2 cycles, as the issue demands.
  for (const auto& r : rows) {
    if (r.fault == "open_circuit" || r.fault == "nan" || r.fault == "spike") {
      EXPECT_LE(r.cycles_to_safe, 2) << r.fault;
    }
  }

  const auto json = options.out_dir / "fault-matrix.json";
  ASSERT_TRUE(write_fault_matrix_json(rows, json));
  const YAML::Node list = YAML::LoadFile(json.string());  // JSON is YAML
  ASSERT_TRUE(list.IsSequence());
  ASSERT_EQ(list.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(list[i]["fault"].as<std::string>(), rows[i].fault);
    EXPECT_EQ(list[i]["action"].as<std::string>(), rows[i].action);
    EXPECT_EQ(list[i]["cycles_to_safe"].as<long>(), rows[i].cycles_to_safe);
    EXPECT_DOUBLE_EQ(list[i]["peak_over_limit"].as<double>(), rows[i].peak_over_limit_N);
    EXPECT_EQ(list[i]["dropped_records"].as<unsigned long>(), rows[i].dropped_records);
    EXPECT_EQ(list[i]["passed"].as<bool>(), rows[i].passed);
  }
}

}  // namespace
}  // namespace rig::app
