// at() is on the RT path: no heap allocation. Global operator new is counted for this binary.

#include <gtest/gtest.h>

#include "reference_test_support.hpp"
#include "support/allocation_counter.hpp"

namespace rig::reference {
namespace {

TEST(Trajectories, AtNeverAllocates) {
  const char* configs[] = {
      "ref: {type: constant, value: 1}\n",
      "ref: {type: sine, amplitude: 1, frequency_Hz: 2, soft_start: true, start_s: 0.1}\n",
      "ref: {type: tanh_step, amplitude: 1, tau_s: 0.1, start_s: 1, end_s: 2}\n",
      "ref: {type: chirp, amplitude: 1, f0_Hz: 1, f1_Hz: 9, duration_s: 2, sweep: log}\n",
      "ref: {type: multisine, components: [{amplitude: 1, frequency_Hz: 1}, "
      "{amplitude: 1, frequency_Hz: 3}]}\n",
      "ref: {type: ramps, blend_s: 0.1, points: [{t_s: 0, value: 0}, {t_s: 1, value: 1}]}\n",
      "ref: {type: csv, file: config/profiles/example_force.csv, value_column: force_N, "
      "loop: true}\n",
  };
  for (const char* yaml : configs) {
    auto b = test::from_yaml_ok(yaml);
    double sum = 0.0;
    long allocations = 0;
    {
      const rig::testing::CountAllocations counter;
      for (int k = 0; k < 20000; ++k) sum += b.trajectory->at(k * 1e-3).d3;
      allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0) << yaml;
    EXPECT_TRUE(std::isfinite(sum)) << yaml;
  }
}

}  // namespace
}  // namespace rig::reference
