#include "telemetry/window.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "rig/config.hpp"
#include "support/read_section.hpp"

namespace rig::telemetry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Window, LastPeriodsCoversTheFinalPeriodsOfThePeriodicReference) {
  // Paper 001, Table 2: T_d = 5000 sin(0.314 t) N (period 20 s), indexes over the last three
  // cycles.
  const Window w = resolve_window({WindowKind::last_periods, 3}, 100.0, 20.0);
  EXPECT_DOUBLE_EQ(w.start_s, 40.0);
  EXPECT_DOUBLE_EQ(w.end_s, 100.0);
  EXPECT_FALSE(w.whole_run_fallback);
}

TEST(Window, LastPeriodsLongerThanTheRunStartsAtZero) {
  const Window w = resolve_window({WindowKind::last_periods, 10}, 15.0, 2.0);
  EXPECT_DOUBLE_EQ(w.start_s, 0.0);
  EXPECT_DOUBLE_EQ(w.end_s, 15.0);
}

TEST(Window, LastPeriodsFallsBackToWholeRunWithoutAPeriodOrAnEnd) {
  const Window aperiodic = resolve_window({WindowKind::last_periods, 3}, 50.0, 0.0);
  EXPECT_TRUE(aperiodic.whole_run_fallback);
  EXPECT_DOUBLE_EQ(aperiodic.start_s, 0.0);
  EXPECT_DOUBLE_EQ(aperiodic.end_s, 50.0);
  const Window endless = resolve_window({WindowKind::last_periods, 3}, kInf, 2.0);
  EXPECT_TRUE(endless.whole_run_fallback);
  EXPECT_EQ(endless.end_s, kInf);
}

TEST(Window, RangeIsClippedToTheRun) {
  WindowConfig c;
  c.kind = WindowKind::range;
  c.from_s = 5.0;
  c.to_s = 80.0;
  const Window w = resolve_window(c, 60.0, 0.0);
  EXPECT_DOUBLE_EQ(w.start_s, 5.0);
  EXPECT_DOUBLE_EQ(w.end_s, 60.0);
}

TEST(Window, AllIsTheWholeRun) {
  const Window w = resolve_window({}, 12.0, 3.0);
  EXPECT_DOUBLE_EQ(w.start_s, 0.0);
  EXPECT_DOUBLE_EQ(w.end_s, 12.0);
  EXPECT_FALSE(w.whole_run_fallback);
}

auto parse(const std::string& yaml) {
  return testing::read_section(yaml, "metrics",
                               [](config::Reader& r) { return read_metrics_config(r); });
}

TEST(MetricsConfig, ReadsEachWindowForm) {
  const auto all = parse("metrics: {window: all}\n");
  EXPECT_EQ(all.errors, "");
  EXPECT_EQ(all.cfg.window.kind, WindowKind::all);

  const auto last = parse("metrics:\n  window: {last_periods: 5}\n");
  EXPECT_EQ(last.errors, "");
  EXPECT_EQ(last.cfg.window.kind, WindowKind::last_periods);
  EXPECT_EQ(last.cfg.window.periods, 5);

  const auto range = parse("metrics:\n  window: {from_s: 2.5, to_s: 7}\n");
  EXPECT_EQ(range.errors, "");
  EXPECT_EQ(range.cfg.window.kind, WindowKind::range);
  EXPECT_DOUBLE_EQ(range.cfg.window.from_s, 2.5);
  EXPECT_DOUBLE_EQ(range.cfg.window.to_s, 7.0);

  const auto open = parse("metrics:\n  window: {from_s: 3}\n");
  EXPECT_EQ(open.errors, "");
  EXPECT_EQ(open.cfg.window.to_s, kInf);

  const auto absent = parse("metrics: {}\n");
  EXPECT_EQ(absent.errors, "");
  EXPECT_EQ(absent.cfg.window.kind, WindowKind::all);
}

TEST(MetricsConfig, ReportsBadWindowsWithTheKeyPath) {
  const auto both = parse("metrics:\n  window: {last_periods: 3, from_s: 1}\n");
  EXPECT_NE(both.errors.find("metrics.window.last_periods"), std::string::npos) << both.errors;

  const auto reversed = parse("metrics:\n  window: {from_s: 5, to_s: 2}\n");
  EXPECT_NE(reversed.errors.find("metrics.window.to_s"), std::string::npos) << reversed.errors;

  const auto typo = parse("metrics:\n  window: {last_period: 3}\n");
  EXPECT_NE(typo.errors.find("last_period"), std::string::npos) << typo.errors;

  const auto word = parse("metrics: {window: some}\n");
  EXPECT_NE(word.errors.find("metrics.window"), std::string::npos) << word.errors;

  const auto zero = parse("metrics:\n  window: {last_periods: 0}\n");
  EXPECT_NE(zero.errors.find("last_periods"), std::string::npos) << zero.errors;

  const auto unknown = parse("metrics: {window: all, windw: 3}\n");
  EXPECT_NE(unknown.errors.find("windw"), std::string::npos) << unknown.errors;
}

}  // namespace
}  // namespace rig::telemetry
