// The RT calls allocate nothing (ARCHITECTURE.md): read(), write() and safe() over the fake
// board, whose recording is allocation-free too.
#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"
#include "unit/comedi/device_fixture.hpp"

namespace rig::comedi::testing {
namespace {

TEST(ComediRealTime, ReadWriteAndSafeAllocateNothing) {
  Bench b;
  daq::IoPlan plan;
  for (unsigned c = 0; c < 7; ++c) plan.analog_inputs.push_back(analog(c));
  plan.analog_outputs = {analog(0)};
  plan.digital_inputs = {digital(0), digital(1)};
  plan.digital_outputs = {digital(8, -1, true)};
  b.start(plan);
  daq::InputFrame in;
  daq::OutputFrame out;
  long allocations = 0;
  {
    const rig::testing::CountAllocations counter;
    for (int k = 0; k < 1000; ++k) {
      out.value[0] = 0.001 * k;
      out.digital = static_cast<std::uint32_t>(k & 1);
      (void)b.device.read(in);
      (void)b.device.write(out);
    }
    b.device.safe();
    allocations = counter.count();
  }
  EXPECT_EQ(b.board.insnlist_calls, 2000);
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace rig::comedi::testing
