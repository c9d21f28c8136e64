#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "reference/cubic_spline.hpp"
#include "reference_test_support.hpp"

namespace rig::reference {
namespace {

using test::expect_derivatives_match;
using test::random_times;
namespace fs = std::filesystem;

// A scratch directory holding a YAML file and the CSV it names, so that the CSV path is resolved
// relative to the YAML file and not to the working directory.
class CsvFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("rig_csv_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_ / "profiles");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  test::Built load(const std::string& yaml) {
    write("rig.yaml", yaml);
    auto doc = config::load((dir_ / "rig.yaml").string(), {});
    EXPECT_TRUE(doc.root.has_value()) << config::report(*doc.context);
    auto r = doc.root->child("ref");
    auto trajectory = make(r);
    return {std::move(trajectory), doc.context};
  }
  fs::path dir_;
};

constexpr const char* kKnotsCsv =
    "# knots of a test profile\nt_s, other, force_N\n0, 9, 0\n0.5, 9, 40\n1.5, 9, -20\n"
    "2, 9, 10\n\n3, 9, 0\n";
constexpr double kKnotT[] = {0, 0.5, 1.5, 2, 3};
constexpr double kKnotY[] = {0, 40, -20, 10, 0};

TEST_F(CsvFixture, PassesThroughEveryKnotFromAFileBesideTheYaml) {
  write("profiles/p.csv", kKnotsCsv);
  auto b = load("ref: {type: csv, file: profiles/p.csv, value_column: force_N}\n");
  ASSERT_TRUE(b.context->errors.empty()) << b.errors();
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(b.trajectory->at(kKnotT[i]).value, kKnotY[i], 1e-12);
  EXPECT_EQ(b.trajectory->period_s(), 0.0);
}

TEST_F(CsvFixture, SplineIsTwiceContinuouslyDifferentiableAndNaturalAtTheEnds) {
  write("p.csv", kKnotsCsv);
  auto b = load("ref: {type: csv, file: p.csv, value_column: force_N}\n");
  ASSERT_TRUE(b.context->errors.empty()) << b.errors();
  const auto& f = *b.trajectory;
  for (double t : {0.5, 1.5, 2.0}) {
    const auto lo = f.at(t - 1e-9), hi = f.at(t + 1e-9);
    EXPECT_NEAR(lo.d1, hi.d1, 1e-5) << t;
    EXPECT_NEAR(lo.d2, hi.d2, 1e-4) << t;
  }
  EXPECT_NEAR(f.at(1e-12).d2, 0.0, 1e-6);
  EXPECT_NEAR(f.at(3.0 - 1e-12).d2, 0.0, 1e-6);
  // Between and right beside the knots (d3 steps at a knot, so the d2 difference must not straddle
  // one); d1 and d2 also at the knots themselves.
  std::vector<double> ts = random_times(0.01, 2.99, 200);
  for (double t : {0.5, 1.5, 2.0}) {
    ts.push_back(t - 1e-4);
    ts.push_back(t + 1e-4);
  }
  ts.erase(std::remove_if(ts.begin(), ts.end(),
                          [](double t) {
                            for (double k : kKnotT)
                              if (std::abs(t - k) < 2e-5) return true;
                            return false;
                          }),
           ts.end());
  expect_derivatives_match(f, ts, 1e-5);
  for (double t : {0.5, 1.5, 2.0}) {
    const double h = 1e-6;
    EXPECT_NEAR(f.at(t).d1, (f.at(t + h).value - f.at(t - h).value) / (2 * h), 1e-4);
    EXPECT_NEAR(f.at(t).d2, (f.at(t + h).d1 - f.at(t - h).d1) / (2 * h), 1e-3);
  }
  EXPECT_EQ(f.at(-1.0).value, 0.0);
  EXPECT_EQ(f.at(5.0).d1, 0.0);
}

TEST(CubicSpline, ReproducesAStraightLineExactly) {
  const CubicSpline s({0.0, 0.3, 1.0, 1.1, 2.0}, {1.0, 1.9, 4.0, 4.3, 7.0});  // y = 3 t + 1
  for (double t : random_times(0.0, 2.0, 50)) {
    const auto y = s.at(t);
    EXPECT_NEAR(y.value, 3 * t + 1, 1e-12);
    EXPECT_NEAR(y.d1, 3.0, 1e-12);
    EXPECT_NEAR(y.d2, 0.0, 1e-10);
  }
}

TEST(CubicSpline, ConvergesToASmoothFunctionAsKnotsGetDense) {
  std::vector<double> t, y;
  for (int i = 0; i <= 400; ++i) {
    t.push_back(i * 0.01);
    y.push_back(std::sin(t.back()));
  }
  const CubicSpline s(t, y);
  for (double x : random_times(0.5, 3.5, 50)) {
    EXPECT_NEAR(s.at(x).value, std::sin(x), 1e-8);
    EXPECT_NEAR(s.at(x).d1, std::cos(x), 1e-5);
    EXPECT_NEAR(s.at(x).d2, -std::sin(x), 1e-3);
  }
}

TEST_F(CsvFixture, LoopRepeatsWithTheProfileLengthAsPeriod) {
  write("p.csv", kKnotsCsv);
  auto b = load("ref: {type: csv, file: p.csv, value_column: force_N, loop: true, start_s: 1}\n");
  ASSERT_TRUE(b.context->errors.empty()) << b.errors();
  EXPECT_DOUBLE_EQ(b.trajectory->period_s(), 3.0);
  EXPECT_NEAR(b.trajectory->at(1.0 + 0.5).value, 40.0, 1e-12);
  for (double t : random_times(1.0, 4.0, 30)) {
    EXPECT_NEAR(b.trajectory->at(t).value, b.trajectory->at(t + 3.0).value, 1e-9);
    EXPECT_NEAR(b.trajectory->at(t).value, b.trajectory->at(t + 30.0).value, 1e-9);
  }
}

TEST_F(CsvFixture, LoopThatDoesNotEndOnItsFirstValueIsAnError) {
  write("p.csv", "t_s,force_N\n0,0\n1,5\n");
  auto b = load("ref: {type: csv, file: p.csv, value_column: force_N, loop: true}\n");
  ASSERT_EQ(b.context->errors.size(), 1u) << b.errors();
  EXPECT_EQ(b.context->errors[0].key, "ref.loop");
}

TEST_F(CsvFixture, BadFilesAreReportedWithTheCsvLine) {
  write("missing_column.csv", "t_s,position_m\n0,0\n1,1\n");
  write("bad_number.csv", "t_s,force_N\n0,0\n1,x1\n");
  write("backwards.csv", "t_s,force_N\n0,0\n1,1\n0.5,2\n");
  const std::pair<const char*, const char*> cases[] = {
      {"missing_column.csv", "missing_column.csv:1: no column named 'force_N'"},
      {"bad_number.csv", "bad_number.csv:3: bad value 'x1'"},
      {"backwards.csv", "backwards.csv:4: time must increase"},
      {"nowhere.csv", "cannot open"},
  };
  for (const auto& [file, message] : cases) {
    auto b =
        load(std::string("ref:\n  type: csv\n  value_column: force_N\n  file: ") + file + "\n");
    ASSERT_EQ(b.context->errors.size(), 1u) << b.errors();
    EXPECT_NE(b.context->errors[0].message.find(message), std::string::npos) << b.errors();
    EXPECT_NE(b.context->errors[0].where.find("rig.yaml:4:9"), std::string::npos) << b.errors();
    EXPECT_EQ(b.trajectory->at(1.0).value, 0.0);  // the placeholder
  }
}

TEST(CsvProfile, ShippedExampleForceProfileLoadsAndLoops) {
  auto doc = config::load_text(
      "ref: {type: csv, file: config/profiles/example_force.csv, value_column: force_N, "
      "loop: true}\n",
      std::string(RIG_SOURCE_DIR) + "/test.yaml", {});
  auto r = doc.root->child("ref");
  auto f = make(r);
  ASSERT_TRUE(doc.context->errors.empty()) << config::report(*doc.context);
  EXPECT_DOUBLE_EQ(f->period_s(), 10.0);
  EXPECT_NEAR(f->at(5.0).value, 2000.0 + 500.0 * std::sin(3.0 * 3.141592653589793), 1e-3);
  EXPECT_NEAR(f->at(0.0).value, 0.0, 1e-12);
}

}  // namespace
}  // namespace rig::reference
