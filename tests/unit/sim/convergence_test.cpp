// Integrator accuracy: a closed-loop force trajectory must not depend on the step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "rig/config.hpp"
#include "sim/sim_backend.hpp"
#include "sim_test_util.hpp"

namespace rig::sim {
namespace {

// 1 s of paper 000's rig at 1 kHz: a 3000 N, 1 Hz sine tracked by valve_V = kp (F_ref - F)
// (F the true load-cell force, so that only the integrator differs between runs), while the
// far end moves 6 mm at 0.5 Hz (paper 000's disturbance test). Returns the force per cycle.
std::vector<double> closed_loop_force(double step_s) {
  std::ostringstream yaml;
  yaml.precision(17);
  yaml << "step_s: " << step_s << "\nchannels:\n  - plant: config/rigs/paper000.yaml\n";
  auto doc = config::load_text(yaml.str(), "test.yaml", {});
  auto backend = make_backend(*doc.root, 1, 1.0e-3);
  EXPECT_TRUE(doc.context->errors.empty()) << config::report(*doc.context);
  auto& sim = static_cast<SimBackend&>(*backend);
  EXPECT_DOUBLE_EQ(sim.step_s(0), step_s);
  const double kp = 0.002;  // V/N
  std::vector<double> force;
  Sample sample;
  CommandSet cmd;
  cmd.station.hydraulics = Hydraulics::high;  // the supply rises with the HPU's lag meanwhile
  for (int k = 0; k <= 1000; ++k) {
    const double t = 1.0e-3 * k;
    sample.t_s = t;
    EXPECT_EQ(backend->read(sample), StepStatus::ok);
    const double f = sim.plant(0).force_N();
    force.push_back(f);
    const double w = 2.0 * M_PI;
    cmd.ch[0].valve_V = std::clamp(kp * (3000.0 * std::sin(w * t) - f), -10.0, 10.0);
    const double wf = M_PI;
    cmd.ch[0].far_end = {0.006 * std::sin(wf * t), 0.006 * wf * std::cos(wf * t),
                         -0.006 * wf * wf * std::sin(wf * t), 0.0};
    EXPECT_EQ(backend->write(cmd), StepStatus::ok);
  }
  return force;
}

TEST(Integrator, HalvingTheStepChangesAClosedLoopForceByUnderHalfAPercent) {
  const auto p = testing::load_rig("paper000");
  const double h = suggested_step_s(p);
  const auto coarse = closed_loop_force(h);
  const auto fine = closed_loop_force(0.5 * h);
  ASSERT_EQ(coarse.size(), fine.size());
  double max_diff = 0.0, peak = 0.0;
  for (std::size_t i = 0; i < coarse.size(); ++i) {
    max_diff = std::max(max_diff, std::abs(coarse[i] - fine[i]));
    peak = std::max(peak, std::abs(fine[i]));
  }
  // Metric: max |F_h - F_h/2| over the run, relative to the 3000 N amplitude.
  EXPECT_LT(max_diff / 3000.0, 0.005) << "h = " << h << ", max diff " << max_diff << " N";
  // The loop really tracked the sine (the test would be empty on a dead plant).
  EXPECT_GT(peak, 2000.0);
  std::ostringstream rel;
  rel << max_diff / 3000.0;
  RecordProperty("max_relative_difference", rel.str());
}

}  // namespace
}  // namespace rig::sim
