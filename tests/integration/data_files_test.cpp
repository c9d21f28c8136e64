// The files a user opens after a run: the YAML header of telemetry.csv, metrics.json's config
// hash, telemetry.mat, and the PNGs of `rigd plot`.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "app/exit_codes.hpp"
#include "app/plot_command.hpp"
#include "app/rig_setup.hpp"
#include "app/run.hpp"
#include "app/telemetry_csv.hpp"
#include "telemetry/mat_file.hpp"
#include "telemetry/sha256.hpp"

#ifdef RIG_HAVE_MATIO
#include <matio.h>
#endif

namespace rig::app {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class DataFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("rigd_data_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A short run of the shipped default job (PID force loop on the simulated rig).
  RunResult run(std::vector<std::string> sets, RigSetup& setup) {
    sets.push_back("run.duration_s=0.3");
    sets.push_back("run.out_dir=" + (dir_ / "run").string());
    setup = load_rig(RIG_SOURCE_DIR "/config/sim.yaml", sets);
    EXPECT_TRUE(setup.ok()) << (setup.errors.empty() ? "" : setup.errors.front().str());
    return run_rig(setup);
  }
  fs::path dir_;
};

TEST_F(DataFiles, HeaderAndMetricsCarryTheHashOfTheFileAndItsOverrides) {
  RigSetup setup;
  const RunResult r = run({}, setup);
  ASSERT_EQ(r.exit_code, kExitOk) << r.error;
  // Independent of config_hash(): the file's bytes, then NUL + each --set, in order.
  const std::string expected = telemetry::sha256_hex(
      slurp(RIG_SOURCE_DIR "/config/sim.yaml") + std::string(1, '\0') + "run.duration_s=0.3" +
      std::string(1, '\0') + "run.out_dir=" + (dir_ / "run").string());
  EXPECT_EQ(setup.config_hash, expected);

  std::ifstream in(r.telemetry_csv);
  std::string line, yaml;
  while (std::getline(in, line) && line.starts_with("# ")) yaml += line.substr(2) + "\n";
  const YAML::Node h = YAML::Load(yaml)["rigd"];
  EXPECT_EQ(h["config_sha256"].as<std::string>(), expected);
  EXPECT_EQ(h["config"].as<std::string>(), RIG_SOURCE_DIR "/config/sim.yaml");
  EXPECT_EQ(h["channels"][0]["controller"].as<std::string>(), "pid");
  EXPECT_EQ(h["channels"][0]["actuator"].as<std::string>(), "valve");
  // `line` is now the CSV header row: the YAML lists its columns.
  EXPECT_EQ(h["columns"].size(),
            static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1);
  EXPECT_EQ(h["columns"][0]["name"].as<std::string>(), "t_s");

  const YAML::Node metrics = YAML::LoadFile(r.metrics_json.string());  // JSON is YAML
  EXPECT_EQ(metrics["info"]["config_sha256"].as<std::string>(), expected);
}

#ifdef RIG_HAVE_MATIO
TEST_F(DataFiles, MatFileHoldsTheSameValuesAsTheCsv) {
  RigSetup setup;
  const RunResult r = run({"telemetry.format=[csv, mat]"}, setup);
  ASSERT_EQ(r.exit_code, kExitOk) << r.error;
  ASSERT_TRUE(fs::exists(dir_ / "run" / "telemetry.mat"));
  const std::vector<std::string> names{"t_s", "force.reference_N", "force.force_N",
                                       "force.valve_V"};
  const auto csv = read_telemetry_columns(r.telemetry_csv, names);
  ASSERT_TRUE(csv.has_value());
  ASSERT_GT(csv->front().size(), 200u);  // 0.3 s at 1 kHz, plus the ramps

  mat_t* mat = Mat_Open((dir_ / "run" / "telemetry.mat").c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(mat, nullptr);
  const auto mat_names = telemetry::mat_names(names);
  for (std::size_t c = 0; c < names.size(); ++c) {
    matvar_t* v = Mat_VarRead(mat, mat_names[c].c_str());
    ASSERT_NE(v, nullptr) << mat_names[c];
    ASSERT_EQ(v->dims[0], (*csv)[c].size());
    const auto* data = static_cast<const double*>(v->data);
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < v->dims[0]; ++i) mismatches += data[i] != (*csv)[c][i];
    EXPECT_EQ(mismatches, 0u) << names[c];
    Mat_VarFree(v);
  }
  Mat_Close(mat);
}
#endif

bool is_png(const fs::path& p) {
  const std::string bytes = slurp(p);
  return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

TEST_F(DataFiles, PlotWritesTrackingCommandAndInternalsPngs) {
  RigSetup setup;
  const RunResult r = run({}, setup);
  ASSERT_EQ(r.exit_code, kExitOk) << r.error;
  ASSERT_FALSE(plot_script_path().empty());
  const fs::path out = dir_ / "figures";
  ::testing::internal::CaptureStdout();
  const int code = plot_command({(dir_ / "run").string(), "--out", out.string()});
  const std::string printed = ::testing::internal::GetCapturedStdout();
  ASSERT_EQ(code, 0) << printed;
  for (const char* name : {"force-tracking.png", "force-command.png", "force-internals.png"}) {
    const fs::path png = out / name;
    ASSERT_TRUE(fs::exists(png)) << name;
    EXPECT_TRUE(is_png(png)) << name;
    // A 1200 x 420+ px figure with axes, labels and curves; an empty canvas compresses far below.
    EXPECT_GT(fs::file_size(png), 15'000u) << name;
    EXPECT_NE(printed.find(png.string()), std::string::npos);
  }
}

TEST_F(DataFiles, PlotOfAMissingRunFolderSaysSoAndFails) {
  ::testing::internal::CaptureStderr();
  const int code = plot_command({(dir_ / "nowhere").string()});
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(code, 0);
  EXPECT_NE(err.find("no run folder"), std::string::npos) << err;
  EXPECT_NE(err.find("nowhere"), std::string::npos) << err;
}

TEST_F(DataFiles, PlotWithoutARunFolderIsAUsageError) {
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(plot_command({}), kExitUsage);
  EXPECT_EQ(plot_command({"a", "b"}), kExitUsage);
  EXPECT_EQ(plot_command({"a", "--bogus"}), kExitUsage);
  ::testing::internal::GetCapturedStderr();
}

}  // namespace
}  // namespace rig::app
