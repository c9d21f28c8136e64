// at() is on the RT path: no heap allocation. Global operator new is counted for this binary.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "reference_test_support.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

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
    const long before = g_allocations.load();
    double sum = 0.0;
    for (int k = 0; k < 20000; ++k) sum += b.trajectory->at(k * 1e-3).d3;
    EXPECT_EQ(g_allocations.load() - before, 0) << yaml;
    EXPECT_TRUE(std::isfinite(sum)) << yaml;
  }
}

}  // namespace
}  // namespace rig::reference
