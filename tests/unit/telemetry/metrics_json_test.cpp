#include "telemetry/metrics_json.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "telemetry/json_writer.hpp"

namespace rig::telemetry {
namespace {

// JSON is a subset of YAML 1.2's flow syntax, so yaml-cpp serves as an independent parser.
YAML::Node parse(const std::string& json) {
  return YAML::Load(json);
}

RunReport sample_report() {
  RunReport r;
  r.controller = "tvcrc";
  r.rig = "bench \"A\"\nline2\x01";
  r.duration_s = 20.0;
  r.cycles = 20000;
  r.overruns = 3;
  r.dropped_records = 7;
  r.window = {14.0, 20.0, false};
  Histogram lat;
  for (int v = 1; v <= 100; ++v) lat.record(v);
  r.latency_us = summarize(lat);
  r.compute_us = summarize(Histogram{});  // nothing recorded: NaN -> null
  Metrics m0;
  m0.samples = 6000;
  m0.pe = 185.9212;
  m0.rmse = 36.7162;
  m0.mean_abs = 30.5;
  m0.std_abs = 0.1 + 0.2;
  m0.t_pe_s = 15.25;
  r.channels.push_back({"force", "tvcrc", "N", m0});
  r.channels.push_back({"ram", "pid", "m", Metrics{}});
  r.faults.push_back({12.5, "force_limit", "force 61000 N > 60000 N"});
  r.info.emplace_back("config_sha256", "deadbeef");
  return r;
}

TEST(MetricsJson, TopLevelCarriesChannelZeroIndexesAndRunCounters) {
  const auto j = parse(to_json(sample_report()));
  EXPECT_EQ(j["controller"].as<std::string>(), "tvcrc");
  EXPECT_EQ(j["cycles"].as<std::uint64_t>(), 20000u);
  EXPECT_EQ(j["overruns"].as<std::uint64_t>(), 3u);
  EXPECT_EQ(j["dropped_records"].as<std::uint64_t>(), 7u);
  EXPECT_EQ(j["pe"].as<double>(), 185.9212);
  EXPECT_EQ(j["rmse"].as<double>(), 36.7162);
  EXPECT_EQ(j["std_abs"].as<double>(), 0.1 + 0.2);  // shortest round-trip form is exact
  EXPECT_EQ(j["unit"].as<std::string>(), "N");
  EXPECT_EQ(j["window"]["start_s"].as<double>(), 14.0);
  EXPECT_EQ(j["window"]["end_s"].as<double>(), 20.0);
  EXPECT_EQ(j["latency_us"]["max"].as<double>(), 100.0);
  EXPECT_EQ(j["latency_us"]["count"].as<std::uint64_t>(), 100u);
  EXPECT_EQ(j["info"]["config_sha256"].as<std::string>(), "deadbeef");
}

TEST(MetricsJson, ListsEveryChannelAndFault) {
  const auto j = parse(to_json(sample_report()));
  ASSERT_EQ(j["channels"].size(), 2u);
  EXPECT_EQ(j["channels"][0]["name"].as<std::string>(), "force");
  EXPECT_EQ(j["channels"][0]["t_pe_s"].as<double>(), 15.25);
  EXPECT_EQ(j["channels"][1]["unit"].as<std::string>(), "m");
  EXPECT_EQ(j["channels"][1]["controller"].as<std::string>(), "pid");
  ASSERT_EQ(j["faults"].size(), 1u);
  EXPECT_EQ(j["faults"][0]["t_s"].as<double>(), 12.5);
  EXPECT_EQ(j["faults"][0]["code"].as<std::string>(), "force_limit");
  EXPECT_EQ(j["faults"][0]["message"].as<std::string>(), "force 61000 N > 60000 N");
}

TEST(MetricsJson, NonFiniteNumbersBecomeNull) {
  RunReport r = sample_report();
  r.window.end_s = std::numeric_limits<double>::infinity();
  const std::string text = to_json(r);
  for (const char* bad : {": nan", ": -nan", ": inf", ": -inf"}) {
    EXPECT_EQ(text.find(bad), std::string::npos) << bad;
  }
  const auto j = parse(text);
  EXPECT_TRUE(j["channels"][1]["pe"].IsNull());
  EXPECT_TRUE(j["channels"][1]["rmse"].IsNull());
  EXPECT_TRUE(j["compute_us"]["p99"].IsNull());
  EXPECT_TRUE(j["window"]["end_s"].IsNull());
  EXPECT_NE(text.find(R"("mean": null)"), std::string::npos);
}

TEST(MetricsJson, StringsAreEscaped) {
  const std::string text = to_json(sample_report());
  EXPECT_NE(text.find(R"("bench \"A\"\nline2\u0001")"), std::string::npos) << text;
  EXPECT_EQ(parse(text)["rig"].as<std::string>(), "bench \"A\"\nline2\x01");
  EXPECT_EQ(json_quote("a\\b\tc"), R"("a\\b\tc")");
}

TEST(MetricsJson, WithoutChannelsTheTopLevelIndexesAreNull) {
  RunReport r;
  const auto j = parse(to_json(r));
  EXPECT_TRUE(j["pe"].IsNull());
  EXPECT_EQ(j["channels"].size(), 0u);
  EXPECT_TRUE(j["faults"].IsSequence());
}

TEST(MetricsJson, WriteJsonStoresExactlyTheSerialisedReport) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("rig_metrics_json_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const RunReport r = sample_report();
  ASSERT_TRUE(write_json(dir / "metrics.json", r));
  std::ifstream in(dir / "metrics.json");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), to_json(r));
  EXPECT_FALSE(std::filesystem::exists(dir / "metrics.json.tmp"));
  EXPECT_FALSE(write_json(dir / "missing" / "metrics.json", r));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rig::telemetry
