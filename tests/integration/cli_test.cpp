// rigd's command line: each outcome has its own exit code, and check-config reports every error
// of every file with file:line:column.
#include "app/cli.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/exit_codes.hpp"

namespace rig::app {
namespace {

int rigd(std::vector<std::string> args) {
  args.insert(args.begin(), "rigd");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return main_entry(static_cast<int>(argv.size()), argv.data());
}

std::string out_dir(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("rigd_cli_") + name)).string();
}

TEST(Cli, CheckConfigAcceptsTheShippedDefault) {
  EXPECT_EQ(rigd({"check-config", RIG_SOURCE_DIR "/config/sim.yaml"}), kExitOk);
}

TEST(Cli, CheckConfigReportsEveryErrorWithItsPosition) {
  // A copy of the default job next to a copy of its plant file, with two mistakes.
  const auto dir = std::filesystem::temp_directory_path() / "rigd_cli_bad";
  std::filesystem::create_directories(dir / "rigs");
  std::filesystem::copy_file(RIG_SOURCE_DIR "/config/rigs/paper000.yaml",
                             dir / "rigs/paper000.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  const auto file = dir / "sim.yaml";
  {
    std::ifstream in(RIG_SOURCE_DIR "/config/sim.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("kp: 0.0012"), 10, "kp: -0.5  ");
    text.replace(text.find("period_s: 0.001"), 15, "period_sec: 0.1");
    std::ofstream(file) << text;
  }
  ::testing::internal::CaptureStderr();
  const int code = rigd({"check-config", file.string()});
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitConfig);
  EXPECT_NE(err.find(file.string() + ":"), std::string::npos) << err;
  EXPECT_NE(err.find("channels[0].controller.kp"), std::string::npos) << err;
  EXPECT_NE(err.find("loop.period_sec: unknown key"), std::string::npos) << err;
  EXPECT_NE(err.find("2 errors"), std::string::npos) << err;
  std::filesystem::remove_all(dir);
}

TEST(Cli, MissingIncludedFileIsOneErrorNotACascade) {
  ::testing::internal::CaptureStderr();
  const auto file = std::filesystem::temp_directory_path() / "rigd_cli_orphan.yaml";
  std::filesystem::copy_file(RIG_SOURCE_DIR "/config/sim.yaml", file,
                             std::filesystem::copy_options::overwrite_existing);
  const int code = rigd({"check-config", file.string()});
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitConfig);
  EXPECT_NE(err.find("cannot open file"), std::string::npos) << err;
  EXPECT_NE(err.find(": 1 error"), std::string::npos) << err;
  std::filesystem::remove(file);
}

TEST(Cli, UnknownOptionIsAUsageError) {
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(rigd({"run", "--durashun", "3"}), kExitUsage);
  (void)::testing::internal::GetCapturedStderr();
}

TEST(Cli, BadOverrideIsAConfigErrorAndStartsNothing) {
  const std::string out = out_dir("bad_set");
  std::filesystem::remove_all(out);
  ::testing::internal::CaptureStderr();
  const int code = rigd({"run", "--config", RIG_SOURCE_DIR "/config/sim.yaml", "--out", out,
                         "--set", "loop.realtime=sometimes"});
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitConfig);
  EXPECT_NE(err.find("--set loop.realtime=sometimes"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, FaultDuringTheRunHasItsOwnExitCode) {
  ::testing::internal::CaptureStdout();
  const int code = rigd({"run", "--quiet", "--duration", "2", "--out", out_dir("fault"), "--set",
                         "channels.0.limits.force_N.upper=1000"});
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(code, kExitFault);
  EXPECT_NE(out.find("FAULT"), std::string::npos) << out;
}

TEST(Cli, EmbeddedDefaultRunsCleanWithoutAConfigFile) {
  ::testing::internal::CaptureStdout();
  const int code = rigd({"run", "--quiet", "--duration", "1", "--out", out_dir("embedded")});
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(code, kExitOk) << out;
  EXPECT_NE(out.find("<embedded>/sim.yaml"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(out_dir("embedded") + "/metrics.json"));
}

}  // namespace
}  // namespace rig::app

namespace rig::app {
namespace {

TEST(Cli, VelocityFilterAboveNyquistIsAConfigErrorNotACrash) {
  ::testing::internal::CaptureStderr();
  const int code = rigd({"run", "--quiet", "--set", "channels.0.velocity_filter.cutoff_Hz=600"});
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitConfig);
  EXPECT_NE(err.find("--set channels.0.velocity_filter.cutoff_Hz=600"), std::string::npos) << err;
}

}  // namespace
}  // namespace rig::app

namespace rig::app {
namespace {

TEST(Cli, TelemetryThatCannotBeWrittenIsAnIoErrorNotACleanRun) {
  // telemetry.csv is a link to /dev/full: opening works, every write fails (ENOSPC).
  const auto out = std::filesystem::temp_directory_path() / "rigd_cli_full";
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  std::filesystem::create_symlink("/dev/full", out / "telemetry.csv");
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const int code = rigd({"run", "--quiet", "--duration", "0.5", "--out", out.string()});
  (void)::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitIo);
  EXPECT_NE(err.find("telemetry"), std::string::npos) << err;
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace rig::app
