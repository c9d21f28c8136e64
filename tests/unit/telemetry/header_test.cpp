#include "telemetry/header.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "telemetry/writer.hpp"

namespace rig::telemetry {
namespace {

namespace fs = std::filesystem;

Columns two_channels() {
  return Columns({{"force", ControlledVariable::force, {"p_V", "theta1", "z2_mps"}},
                  {"eha", ControlledVariable::position, {}}});
}

HeaderInfo info() {
  HeaderInfo h;
  h.config = "config/sim.yaml";
  h.config_sha256 = "0123abcd";
  // Characters YAML would misread unquoted, and a line break.
  h.rig = "rig: #1, 'quoted' \"double\"\nsecond line: [x]";
  h.backend = "sim";
  h.start = std::chrono::system_clock::time_point(std::chrono::milliseconds(1'700'000'000'042));
  h.period_s = 0.001;
  h.decimation = 2;
  h.formats = {"csv", "mat"};
  h.channels = {{"force", "force", "valve", "pid"}, {"eha", "position", "drive", "fuzzy_pid"}};
  return h;
}

// The '#' lines of a file with their "# " removed, as `sed -n 's/^# //p'` would give them.
std::string stripped_header(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line, yaml;
  while (std::getline(in, line) && line.starts_with("#")) {
    yaml += (line.starts_with("# ") ? line.substr(2) : line.substr(1)) + "\n";
  }
  return yaml;
}

TEST(Header, UtcTimeIsIso8601WithMilliseconds) {
  // 1700000000 s = 2023-11-14 22:13:20 UTC (date -u -d @1700000000).
  EXPECT_EQ(utc_iso8601(std::chrono::system_clock::time_point(
                std::chrono::milliseconds(1'700'000'000'042))),
            "2023-11-14T22:13:20.042Z");
}

TEST(Header, UnitsComeFromTheColumnNameSuffix) {
  EXPECT_EQ(column_unit("t_s"), "s");
  EXPECT_EQ(column_unit("latency_us"), "us");
  EXPECT_EQ(column_unit("cycle"), "1");
  EXPECT_EQ(column_unit("force.invalid_mask"), "1");
  EXPECT_EQ(column_unit("force.reference_N"), "N");
  EXPECT_EQ(column_unit("force.velocity_mps"), "m/s");
  EXPECT_EQ(column_unit("force.supply_Pa"), "Pa");
  EXPECT_EQ(column_unit("eha.drive_speed_radps"), "rad/s");
  EXPECT_EQ(column_unit("eha.z34_mps2"), "m/s^2");
  EXPECT_EQ(column_unit("eha.load_flow_m3ps"), "m^3/s");
  EXPECT_EQ(column_unit("force.p_V"), "V");
  EXPECT_EQ(column_unit("force.theta1"), "");
}

class HeaderFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rig_header_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(HeaderFile, StrippedCommentBlockIsYamlWithEveryField) {
  const Columns columns = two_channels();
  Writer w(columns, 16);
  ASSERT_TRUE(w.start(dir_ / "t.csv", header_lines(info(), columns)));
  w.stop();

  const YAML::Node doc = YAML::Load(stripped_header(dir_ / "t.csv"));
  const YAML::Node r = doc["rigd"];
  ASSERT_TRUE(r.IsMap());
  EXPECT_EQ(r["version"].as<std::string>(), rigd_version());
  EXPECT_EQ(r["config"].as<std::string>(), "config/sim.yaml");
  EXPECT_EQ(r["config_sha256"].as<std::string>(), "0123abcd");
  EXPECT_EQ(r["rig"].as<std::string>(), info().rig);
  EXPECT_EQ(r["backend"].as<std::string>(), "sim");
  EXPECT_EQ(r["start_utc"].as<std::string>(), "2023-11-14T22:13:20.042Z");
  EXPECT_DOUBLE_EQ(r["period_s"].as<double>(), 0.001);
  EXPECT_EQ(r["decimation"].as<int>(), 2);
  EXPECT_EQ(r["formats"].as<std::vector<std::string>>(), (std::vector<std::string>{"csv", "mat"}));
  ASSERT_EQ(r["channels"].size(), 2u);
  EXPECT_EQ(r["channels"][1]["name"].as<std::string>(), "eha");
  EXPECT_EQ(r["channels"][1]["controlled"].as<std::string>(), "position");
  EXPECT_EQ(r["channels"][1]["actuator"].as<std::string>(), "drive");
  EXPECT_EQ(r["channels"][1]["controller"].as<std::string>(), "fuzzy_pid");

  // The column list is the CSV header row, in order, each with its unit.
  const YAML::Node cols = r["columns"];
  ASSERT_EQ(cols.size(), columns.count());
  for (std::size_t i = 0; i < columns.count(); ++i) {
    EXPECT_EQ(cols[i]["name"].as<std::string>(), columns.names()[i]);
    EXPECT_EQ(cols[i]["unit"].as<std::string>(), column_unit(columns.names()[i]));
  }
}

TEST_F(HeaderFile, CsvHeaderRowFollowsTheCommentBlockUnchanged) {
  const Columns columns = two_channels();
  Writer w(columns, 16);
  ASSERT_TRUE(w.start(dir_ / "t.csv", header_lines(info(), columns)));
  w.stop();
  std::ifstream in(dir_ / "t.csv");
  std::string line;
  while (std::getline(in, line) && line.starts_with("#")) {
  }
  EXPECT_EQ(line, columns.header());
}

}  // namespace
}  // namespace rig::telemetry
