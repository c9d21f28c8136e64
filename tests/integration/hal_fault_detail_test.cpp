// A HAL that fails says why, all the way to the operator: run_rig() carries
// Backend::fault_detail() into RunResult::hal_detail, the summary prints it on the line after the
// FAULT line, and metrics.json has it as the fault's "detail". The default job (config/sim.yaml)
// runs with its backend wrapped in one whose read() starts failing mid-run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/exit_codes.hpp"
#include "app/run.hpp"
#include "app/summary.hpp"

namespace rig {
namespace {

constexpr const char* kDetail = "node 1: heartbeat lost (none for 0.58 s, limit 0.50 s)";

// The simulated rig, until its read() fails from `fail_at_s` on (loop time).
class FailingBackend final : public hal::Backend {
 public:
  FailingBackend(std::unique_ptr<hal::Backend> inner, double fail_at_s)
      : inner_(std::move(inner)), fail_at_s_(fail_at_s) {}
  SetupResult open() override { return inner_->open(); }
  void close() noexcept override { inner_->close(); }
  StepStatus read(Sample& s) noexcept override {
    const StepStatus st = inner_->read(s);
    if (s.t_s >= fail_at_s_) failed_ = true;
    return failed_ ? StepStatus::error : st;
  }
  StepStatus write(const CommandSet& c) noexcept override { return inner_->write(c); }
  void safe() noexcept override { inner_->safe(); }
  std::string fault_detail() const override { return failed_ ? kDetail : ""; }
  std::string_view name() const noexcept override { return "failing"; }

 private:
  std::unique_ptr<hal::Backend> inner_;
  double fail_at_s_;
  bool failed_ = false;
};

app::RigSetup job(const std::string& name) {
  const auto out = std::filesystem::temp_directory_path() / ("rigd_it_" + name);
  return app::load_rig(RIG_SOURCE_DIR "/config/sim.yaml",
                       {"run.out_dir=" + out.string(), "run.duration_s=0.5"});
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(HalFaultDetail, TheBackendsReasonFollowsTheFaultLineAndLandsInMetricsJson) {
  app::RigSetup setup = job("hal_detail");
  ASSERT_TRUE(setup.ok()) << setup.errors.front().str();
  setup.backend = std::make_unique<FailingBackend>(std::move(setup.backend), 0.2);
  const app::RunResult r = app::run_rig(setup);
  EXPECT_EQ(r.exit_code, app::kExitHal) << r.error;
  ASSERT_EQ(r.trip.code, safety::FaultCode::hal_read);
  EXPECT_EQ(r.hal_detail, kDetail);

  const std::string text = app::summary_text(r, setup);
  const auto fault = text.find("FAULT at t = ");
  ASSERT_NE(fault, std::string::npos) << text;
  const auto next = text.find('\n', fault) + 1;
  EXPECT_EQ(text.substr(next, text.find('\n', next) - next), std::string("  failing: ") + kDetail)
      << text;

  const std::string json = slurp(r.metrics_json);
  EXPECT_NE(json.find(std::string("\"detail\": \"") + kDetail + "\""), std::string::npos) << json;
}

TEST(HalFaultDetail, ACleanRunHasNoDetail) {
  app::RigSetup setup = job("hal_detail_clean");
  ASSERT_TRUE(setup.ok()) << setup.errors.front().str();
  setup.backend = std::make_unique<FailingBackend>(std::move(setup.backend), 1e9);
  const app::RunResult r = app::run_rig(setup);
  ASSERT_EQ(r.exit_code, 0) << r.error;
  EXPECT_EQ(r.hal_detail, "");
  EXPECT_EQ(slurp(r.metrics_json).find("\"detail\""), std::string::npos);
}

}  // namespace
}  // namespace rig
