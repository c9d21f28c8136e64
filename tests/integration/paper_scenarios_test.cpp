// The shipped paper scenarios keep the papers' orderings on our plant (closed loops against
// error bounds, not golden numbers): paper 000 Table 2 / Table 5 (TVCRC with DOs clearly better
// than without, PI worst in the experiment) and paper 004's step figures (rise time falls as k0
// rises; a C_L mismatch leaves a steady-state error).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>

#include "app/compare_command.hpp"
#include "app/exit_codes.hpp"
#include "app/telemetry_csv.hpp"

namespace rig::app {
namespace {

CompareResult run(const std::string& name) {
  const Scenario s = load_scenario(RIG_SOURCE_DIR "/config/scenarios/" + name + ".yaml");
  EXPECT_TRUE(s.ok()) << (s.errors.empty() ? "" : s.errors.front().str());
  CompareOptions options;
  options.quiet = true;
  options.out_dir = (std::filesystem::temp_directory_path() / ("rigd_paper_" + name)).string();
  CompareResult c = run_compare(s, options);
  EXPECT_EQ(c.exit_code, kExitOk) << name;
  for (const auto& v : c.variants) EXPECT_EQ(v.run.dropped_records, 0u) << v.variant;
  return c;
}

double rmse(const CompareResult& c, std::size_t i) {
  return c.variants.at(i).run.channels.at(0).metrics.rmse;
}
double pe(const CompareResult& c, std::size_t i) {
  return c.variants.at(i).run.channels.at(0).metrics.pe;
}

// |z1| must never reach the barrier k_b(t) in a shipped scenario: the controller latches
// constraint_violated in its telemetry when it does.
void expect_constraint_held(const VariantResult& v) {
  const auto cols = read_telemetry_columns(v.run.telemetry_csv,
                                           {"force.constraint_violated", "force.z1_over_kb"});
  ASSERT_TRUE(cols) << v.variant;
  EXPECT_EQ(*std::max_element((*cols)[0].begin(), (*cols)[0].end()), 0.0) << v.variant;
  for (double ratio : (*cols)[1]) ASSERT_LT(std::abs(ratio), 1.0) << v.variant;
}

class Paper000 : public ::testing::TestWithParam<const char*> {};

TEST_P(Paper000, TvcrcWithObserversIsClearlyBetterThanWithout) {
  const CompareResult c = run(GetParam());
  ASSERT_GE(c.variants.size(), 2u);
  EXPECT_EQ(c.variants[0].variant, "TVCRC with DOs");
  EXPECT_EQ(c.variants[1].variant, "TVCRC without DOs");
  EXPECT_LT(rmse(c, 0), rmse(c, 1) / 2.0);
  EXPECT_LT(pe(c, 0), pe(c, 1));
  for (std::size_t i = 0; i < 2; ++i) expect_constraint_held(c.variants[i]);
  if (c.variants.size() == 3) {  // the experiment's PI baseline comes last and does worst
    EXPECT_EQ(c.variants[2].run.channels[0].controller, "pid");
    EXPECT_GT(rmse(c, 2), rmse(c, 1));
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Paper000,
                         ::testing::Values("paper000-case1", "paper000-case2", "paper000-case3",
                                           "paper000-experiment"));

TEST(Paper004, RiseTimeFallsAsK0Rises) {
  const CompareResult c = run("paper004-k0-sweep");
  std::vector<std::pair<double, double>> k0_rise;  // the variants are named "NLC k0=<k0>"
  for (const auto& v : c.variants) {
    ASSERT_TRUE(v.step.valid) << v.variant;
    k0_rise.emplace_back(std::stod(v.variant.substr(v.variant.find('=') + 1)), v.step.rise_s);
  }
  std::sort(k0_rise.begin(), k0_rise.end());
  ASSERT_GE(k0_rise.size(), 3u);
  for (std::size_t i = 1; i < k0_rise.size(); ++i) {
    EXPECT_LE(k0_rise[i].second, k0_rise[i - 1].second) << "k0 " << k0_rise[i].first;
  }
  EXPECT_LT(k0_rise.back().second, k0_rise.front().second);
}

TEST(Paper004, LeakageMismatchLeavesASteadyStateError) {
  const CompareResult c = run("paper004-robustness");
  const auto step_of = [&](const std::string& name) {
    for (const auto& v : c.variants) {
      if (v.variant == name) return v.step;
    }
    ADD_FAILURE() << "no variant " << name;
    return telemetry::StepResponse{};
  };
  const auto nominal = step_of("NLC nominal");
  const auto leaky = step_of("C_L x3");
  ASSERT_TRUE(nominal.valid && leaky.valid);
  EXPECT_GT(std::abs(leaky.final_error), 10.0 * std::abs(nominal.final_error));
}

// Paper 003: the adaptive NN keeps all three errors far inside their barriers, and on this rig
// it does NOT beat the PID with velocity feed-forward: both sit on the ~650 N floor of a 125 Hz
// oscillation the far-end motion excites through the rig's Stribeck friction (see
// config/scenarios/paper003-large-load.yaml). Asserted as found: the NN within 25 % of the PID
// (large load +5 %, small +15 %).
class Paper003 : public ::testing::TestWithParam<std::pair<const char*, double>> {};

TEST_P(Paper003, AdaptiveNnHoldsItsBarriersAndTracksLikeTheVelocityFeedForwardPid) {
  const auto [name, amplitude_N] = GetParam();
  const CompareResult c = run(name);
  ASSERT_GE(c.variants.size(), 2u);
  EXPECT_EQ(c.variants[0].run.channels[0].controller, "adaptive_nn");
  EXPECT_EQ(c.variants[1].run.channels[0].controller, "pid");
  const auto cols = read_telemetry_columns(
      c.variants[0].run.telemetry_csv,
      {"force.constraint_violated", "force.z1_over_kb", "force.z2_over_kb", "force.z3_over_kb"});
  ASSERT_TRUE(cols);
  EXPECT_EQ(*std::max_element((*cols)[0].begin(), (*cols)[0].end()), 0.0);
  for (std::size_t i = 1; i < cols->size(); ++i) {
    for (double ratio : (*cols)[i]) ASSERT_LT(std::abs(ratio), 0.5) << "z" << i;
  }
  for (std::size_t i = 0; i < 2; ++i) EXPECT_LT(rmse(c, i), 0.01 * amplitude_N) << i;
  EXPECT_LT(rmse(c, 0), 1.25 * rmse(c, 1));
  // The large-load scenario repeats the pair without the rig's Stribeck peak: with the
  // friction-excited oscillation gone, the NN improves clearly on the PID, as the paper reports.
  if (c.variants.size() == 4) {
    EXPECT_EQ(c.variants[2].run.channels[0].controller, "adaptive_nn");
    EXPECT_LT(rmse(c, 2), rmse(c, 3) / 1.5);
    EXPECT_LT(rmse(c, 2), rmse(c, 0) / 5.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Paper003,
                         ::testing::Values(std::pair{"paper003-large-load", 200e3},
                                           std::pair{"paper003-small-load", 100e3}));

// Paper 001 Tables 2-4 on our plant (config/scenarios/paper001-*.yaml, APRISE with m = 4
// harmonics: the scenarios say why). Each index's full ranking, as found; the paper's
// APRISE < ARC < FLC < VPID holds on M_e, mu and sigma at 1 Hz, and APRISE beats every
// variant on all three at every frequency. Not reproduced: at 0.1 Hz VPID (with the exact A/g
// synchronisation gain) beats ARC and FLC, and FLC has a smaller sigma than ARC; at 0.5 Hz VPID
// beats FLC on M_e and mu. APRISE's estimates stay in their bounds, and the learnt
// feed-forward takes over the command from the RISE feedback (|u_s| / |u_a| falls).
class Paper001 : public ::testing::TestWithParam<const char*> {};

double mean_abs(const CompareResult& c, std::size_t i) {
  return c.variants.at(i).run.channels.at(0).metrics.mean_abs;
}
double std_abs(const CompareResult& c, std::size_t i) {
  return c.variants.at(i).run.channels.at(0).metrics.std_abs;
}

double rms(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double sum = 0.0;
  for (std::size_t k = from; k < to; ++k) sum += v[k] * v[k];
  return std::sqrt(sum / static_cast<double>(to - from));
}

// Variant indices in the scenarios' order.
constexpr std::size_t kAprise = 0, kArc = 1, kFlc = 2, kVpid = 3;

struct Ranking001 {
  const char* scenario;
  std::array<std::size_t, 4> pe, mean_abs, std_abs;  // best first
};

void expect_ranked(const CompareResult& c, double (*index)(const CompareResult&, std::size_t),
                   const std::array<std::size_t, 4>& order, const char* what) {
  for (std::size_t k = 0; k + 1 < order.size(); ++k) {
    EXPECT_LT(index(c, order[k]), index(c, order[k + 1]))
        << what << ": " << c.variants[order[k]].variant << " vs "
        << c.variants[order[k + 1]].variant;
  }
}

TEST_P(Paper001, ApriseBeatsEveryBaselineAndItsEstimatesStayBounded) {
  const std::string name = GetParam();
  const CompareResult c = run(name);
  ASSERT_EQ(c.variants.size(), 4u);
  const char* types[] = {"aprise", "arc", "flc", "pid"};
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(c.variants[i].run.channels[0].controller, types[i]);
  const Ranking001 rankings[] = {
      {"paper001-0.1hz",
       {kAprise, kVpid, kArc, kFlc},
       {kAprise, kVpid, kArc, kFlc},
       {kAprise, kVpid, kFlc, kArc}},
      {"paper001-0.5hz",
       {kAprise, kArc, kVpid, kFlc},
       {kAprise, kArc, kVpid, kFlc},
       {kAprise, kArc, kFlc, kVpid}},
      {"paper001-1hz",
       {kAprise, kArc, kFlc, kVpid},
       {kAprise, kArc, kFlc, kVpid},
       {kAprise, kArc, kFlc, kVpid}},
  };
  const auto* ranking = std::find_if(std::begin(rankings), std::end(rankings),
                                     [&](const Ranking001& x) { return name == x.scenario; });
  ASSERT_NE(ranking, std::end(rankings));
  expect_ranked(c, pe, ranking->pe, "M_e");
  expect_ranked(c, mean_abs, ranking->mean_abs, "mu");
  expect_ranked(c, std_abs, ranking->std_abs, "sigma");

  const auto cols = read_telemetry_columns(
      c.variants[0].run.telemetry_csv,
      {"force.theta1", "force.theta2", "force.theta3", "force.theta4", "force.ua_V", "force.us_V"});
  ASSERT_TRUE(cols);
  const double hi[] = {2e-6, 4e-5, 52.0, 0.01};  // the scenarios' theta_max; theta_min = 0
  for (std::size_t i = 0; i < 4; ++i) {
    for (double v : (*cols)[i]) {
      ASSERT_GE(v, 0.0) << "theta" << i + 1;
      ASSERT_LE(v, hi[i]) << "theta" << i + 1;
    }
  }
  // The first fifth of the run against the last quarter before the 0.5 s fade.
  const std::size_t n = (*cols)[4].size();
  const std::size_t fifth = n / 5, late_from = 3 * n / 4, late_to = n - n / 100;
  const double early = rms((*cols)[5], 0, fifth) / rms((*cols)[4], 0, fifth);
  const double late = rms((*cols)[5], late_from, late_to) / rms((*cols)[4], late_from, late_to);
  EXPECT_LT(late, 0.7 * early);
  EXPECT_LT(late, 0.6);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Paper001,
                         ::testing::Values("paper001-0.1hz", "paper001-0.5hz", "paper001-1hz"));

}  // namespace
}  // namespace rig::app
