#pragma once
// Shared checks for the trajectory tests: analytic derivatives against central differences, and
// building a trajectory from YAML text.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rig/config.hpp"
#include "rig/reference.hpp"
#include "rig/trajectory.hpp"

namespace rig::reference::test {

// d1 against the central difference of value, d2 of d1, d3 of d2, at every t. The tolerance is
// rel times the largest magnitude of that derivative over the sample (a wrong term shows up at
// that scale; central-difference truncation is (w h)^2 / 6 of it).
inline void expect_derivatives_match(const Trajectory& f, const std::vector<double>& ts, double h,
                                     double rel = 1e-6) {
  double scale[3] = {0.0, 0.0, 0.0};
  for (double t : ts) {
    const auto y = f.at(t);
    scale[0] = std::max(scale[0], std::abs(y.d1));
    scale[1] = std::max(scale[1], std::abs(y.d2));
    scale[2] = std::max(scale[2], std::abs(y.d3));
  }
  for (double t : ts) {
    const auto y = f.at(t), up = f.at(t + h), down = f.at(t - h);
    EXPECT_NEAR(y.d1, (up.value - down.value) / (2 * h), rel * scale[0] + 1e-12) << "t = " << t;
    EXPECT_NEAR(y.d2, (up.d1 - down.d1) / (2 * h), rel * scale[1] + 1e-12) << "t = " << t;
    EXPECT_NEAR(y.d3, (up.d2 - down.d2) / (2 * h), rel * scale[2] + 1e-12) << "t = " << t;
  }
}

inline std::vector<double> random_times(double lo, double hi, int n, unsigned seed = 7) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> dist(lo, hi);
  std::vector<double> ts;
  for (int i = 0; i < n; ++i) ts.push_back(dist(gen));
  return ts;
}

struct Built {
  std::unique_ptr<Trajectory> trajectory;
  std::shared_ptr<config::LoadContext> context;
  [[nodiscard]] std::string errors() const { return config::report(*context); }
};

// Reads the map under `ref:` of the YAML text.
inline Built from_yaml(const std::string& yaml, const std::string& name = "test.yaml") {
  auto doc = config::load_text(yaml, name, {});
  EXPECT_TRUE(doc.root.has_value()) << config::report(*doc.context);
  auto r = doc.root->child("ref");
  auto trajectory = make(r);
  return {std::move(trajectory), doc.context};
}

inline Built from_yaml_ok(const std::string& yaml) {
  Built b = from_yaml(yaml);
  EXPECT_TRUE(b.context->errors.empty()) << b.errors();
  return b;
}

}  // namespace rig::reference::test
