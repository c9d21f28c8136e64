// read(), write(), write_safe(), safe(), close(): one instruction list per call, its instructions,
// the conversions, digital bit order and the error paths.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "unit/comedi/device_fixture.hpp"

namespace rig::comedi::testing {
namespace {

using ::testing::HasSubstr;

// CR_PACK by hand (comedi.h): aref in bits 24-25, range in 16-23, channel in 0-15.
constexpr unsigned chanspec(unsigned chan, unsigned range, unsigned aref) {
  return (aref << 24) | (range << 16) | chan;
}

daq::IoPlan mixed_plan() {
  daq::IoPlan plan;
  plan.analog_inputs = {analog(0), analog(6, {0.0, 10.0}, daq::Aref::differential),
                        analog(3, {-5.0, 5.0})};
  plan.analog_outputs = {analog(1, {-10.0, 10.0}, daq::Aref::ground, -1, -2.0),
                         analog(0, {-10.0, 10.0}, daq::Aref::ground, -1, 0.0)};
  plan.digital_inputs = {digital(5), digital(1), digital(12)};
  plan.digital_outputs = {digital(7, -1, true), digital(3, -1, false)};
  return plan;
}

TEST(ComediRead, OneInstructionListReadsEveryInput) {
  Bench b;
  b.start(mixed_plan());
  daq::InputFrame frame;
  ASSERT_EQ(b.device.read(frame), StepStatus::ok);
  EXPECT_EQ(b.board.insnlist_calls, 1);
  ASSERT_EQ(b.board.last.size, 4u);  // 3 INSN_READ + 1 INSN_BITS (one DIO bank)
  const unsigned expected[] = {chanspec(0, 0, AREF_GROUND), chanspec(6, 2, AREF_DIFF),
                               chanspec(3, 1, AREF_GROUND)};
  for (unsigned k = 0; k < 3; ++k) {
    EXPECT_EQ(b.board.last.insns[k].insn, static_cast<unsigned>(INSN_READ));
    EXPECT_EQ(b.board.last.insns[k].subdev, 0u);
    EXPECT_EQ(b.board.last.insns[k].n, 1u);
    EXPECT_EQ(b.board.last.insns[k].chanspec, expected[k]) << k;
  }
  EXPECT_EQ(b.board.last.insns[3].insn, static_cast<unsigned>(INSN_BITS));
  EXPECT_EQ(b.board.last.insns[3].subdev, 2u);
  EXPECT_EQ(b.board.last.insns[3].data[0], 0u);  // reading changes no line
  ASSERT_EQ(b.device.read(frame), StepStatus::ok);
  EXPECT_EQ(b.board.insnlist_calls, 2);
}

TEST(ComediRead, CountsConvertThroughTheNominalRange) {
  Bench b;
  b.start(mixed_plan());
  b.board.subdevices[0].values[0] = 49152;
  b.board.subdevices[0].values[6] = 65535;
  b.board.subdevices[0].values[3] = 0;
  daq::InputFrame frame;
  ASSERT_EQ(b.device.read(frame), StepStatus::ok);
  EXPECT_EQ(frame.counts[0], 49152u);
  EXPECT_EQ(frame.counts[1], 65535u);
  EXPECT_EQ(frame.counts[2], 0u);
  // comedi_to_phys: min + (max - min) * counts / maxdata.
  EXPECT_NEAR(frame.value[0], -10.0 + 20.0 * 49152.0 / 65535.0, 1e-12);
  EXPECT_NEAR(frame.value[1], 10.0, 1e-12);
  EXPECT_NEAR(frame.value[2], -5.0, 1e-12);
}

TEST(ComediRead, DigitalInputsLandInPlanOrder) {
  Bench b;
  b.start(mixed_plan());  // inputs on DIO channels 5, 1, 12
  b.board.subdevices[2].state = (1u << 1) | (1u << 12) | (1u << 9);
  daq::InputFrame frame;
  frame.digital = 0xffffffffu;  // stale bits must not survive
  ASSERT_EQ(b.device.read(frame), StepStatus::ok);
  EXPECT_EQ(frame.digital, 0b110u);
}

TEST(ComediRead, DigitalLinesAbove32UseTheirBankBase) {
  FakeBoard board = standard_board();
  board.subdevices[2].channels = 48;
  Bench b(board);
  daq::IoPlan plan;
  plan.digital_inputs = {digital(40), digital(2)};
  b.start(plan);
  b.board.subdevices[2].state = std::uint64_t{1} << 40;
  daq::InputFrame frame;
  ASSERT_EQ(b.device.read(frame), StepStatus::ok);
  EXPECT_EQ(frame.digital, 0b01u);
  ASSERT_EQ(b.board.last.size, 2u);  // two banks: channels 32-63 and 0-31
  EXPECT_EQ(b.board.last.insns[0].chanspec, chanspec(32, 0, 0));
  EXPECT_EQ(b.board.last.insns[1].chanspec, chanspec(0, 0, 0));
}

TEST(ComediRead, FailedListIsAnErrorStatus) {
  Bench b;
  b.start(mixed_plan());
  b.board.fail_lists = true;
  daq::InputFrame frame;
  EXPECT_EQ(b.device.read(frame), StepStatus::error);
  b.board.fail_from = 2;  // the list stops after two instructions
  EXPECT_EQ(b.device.read(frame), StepStatus::error);
}

TEST(ComediRead, ReadBeforeConfigureIsAnError) {
  Bench b;
  ASSERT_TRUE(b.device.open().ok);
  daq::InputFrame frame;
  EXPECT_EQ(b.device.read(frame), StepStatus::error);
  daq::OutputFrame out;
  EXPECT_EQ(b.device.write(out), StepStatus::error);
  EXPECT_EQ(b.board.insnlist_calls, 0);
}

TEST(ComediWrite, OneInstructionListWritesEveryOutput) {
  Bench b;
  b.start(mixed_plan());
  daq::OutputFrame frame;
  frame.value[0] = 5.0;
  frame.value[1] = 2.5;
  frame.digital = 0b01;  // channel 7 high, channel 3 low
  ASSERT_EQ(b.device.write(frame), StepStatus::ok);
  EXPECT_EQ(b.board.insnlist_calls, 1);
  ASSERT_EQ(b.board.last.size, 3u);
  EXPECT_EQ(b.board.last.insns[0].insn, static_cast<unsigned>(INSN_WRITE));
  EXPECT_EQ(b.board.last.insns[0].subdev, 1u);
  EXPECT_EQ(b.board.last.insns[0].chanspec, chanspec(1, 0, AREF_GROUND));
  EXPECT_EQ(b.board.last.insns[1].chanspec, chanspec(0, 0, AREF_GROUND));
  EXPECT_EQ(b.board.last.insns[2].insn, static_cast<unsigned>(INSN_BITS));
  EXPECT_EQ(b.board.last.insns[2].data[0], (1u << 7) | (1u << 3));  // mask: only our lines
  EXPECT_EQ(b.board.last.insns[2].data[1], 1u << 7);
  // comedi_from_phys: floor((v - min) / (max - min) * maxdata + 0.5).
  EXPECT_EQ(b.board.subdevices[1].values[1], 49151u);  // 15/20 * 65535 = 49151.25
  EXPECT_EQ(b.board.subdevices[1].values[0], 40959u);  // 12.5/20 * 65535 = 40959.375
  EXPECT_EQ(b.board.subdevices[2].state & ((1u << 7) | (1u << 3)), 1u << 7);
}

TEST(ComediWrite, DigitalWriteLeavesOtherLinesAlone) {
  Bench b;
  b.start(mixed_plan());
  b.board.subdevices[2].state = 1u << 12;  // an input line that is high
  daq::OutputFrame frame;
  frame.digital = 0b10;  // channel 3 high
  ASSERT_EQ(b.device.write(frame), StepStatus::ok);
  EXPECT_EQ(b.board.subdevices[2].state, (1u << 12) | (1u << 3));
}

TEST(ComediWrite, CountsAreClampedToTheConverter) {
  Bench b;
  b.start(mixed_plan());
  daq::OutputFrame frame;
  frame.value[0] = 12.0;
  frame.value[1] = -12.0;
  ASSERT_EQ(b.device.write(frame), StepStatus::ok);
  EXPECT_EQ(b.board.subdevices[1].values[1], 65535u);
  EXPECT_EQ(b.board.subdevices[1].values[0], 0u);
}

TEST(ComediWrite, NonFiniteValueWritesTheSafeValueAndReportsError) {
  Bench b;
  b.start(mixed_plan());
  daq::OutputFrame frame;
  frame.value[0] = std::numeric_limits<double>::quiet_NaN();
  frame.value[1] = 5.0;
  EXPECT_EQ(b.device.write(frame), StepStatus::error);
  EXPECT_EQ(b.board.insnlist_calls, 1);
  EXPECT_EQ(b.board.subdevices[1].values[1], 26214u);  // safe -2 V: 8/20 * 65535 = 26214
  EXPECT_EQ(b.board.subdevices[1].values[0], 49151u);
}

TEST(ComediWrite, FailedListIsAnErrorStatus) {
  Bench b;
  b.start(mixed_plan());
  b.board.fail_lists = true;
  b.board.fail_from = 1;
  daq::OutputFrame frame;
  EXPECT_EQ(b.device.write(frame), StepStatus::error);
}

TEST(ComediWriteSafe, WritesEverySafeValueInOneList) {
  Bench b;
  b.start(mixed_plan());
  b.board.subdevices[2].state = 1u << 3;  // the other way round from safe
  ASSERT_TRUE(b.device.write_safe().ok);
  EXPECT_EQ(b.board.insnlist_calls, 1);
  EXPECT_EQ(b.board.subdevices[1].values[1], 26214u);  // -2 V
  EXPECT_EQ(b.board.subdevices[1].values[0], 32768u);  // 0 V: floor(32767.5 + 0.5)
  EXPECT_EQ(b.board.subdevices[2].state, 1u << 7);     // channel 7 safe high, 3 safe low
}

TEST(ComediWriteSafe, FailureSaysWhatTheDeviceReported) {
  Bench b;
  b.start(mixed_plan());
  b.board.fail_lists = true;
  b.board.fail_errno = EIO;
  const SetupResult r = b.device.write_safe();
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.reason, HasSubstr("/dev/comedi0"));
  EXPECT_THAT(r.reason, HasSubstr(std::strerror(EIO)));
}

TEST(ComediSafe, IssuesTheSafeListThroughTheRawIoctl) {
  Bench b;
  b.start(mixed_plan());
  daq::OutputFrame frame;
  frame.value[0] = 9.0;
  frame.value[1] = 9.0;
  frame.digital = 0b10;
  ASSERT_EQ(b.device.write(frame), StepStatus::ok);
  const int lists_before = b.board.insnlist_calls;

  b.device.safe();
  EXPECT_EQ(b.board.raw_calls, 1);
  EXPECT_EQ(b.board.raw_fd, b.board.fd);
  EXPECT_EQ(b.board.insnlist_calls, lists_before);  // comedilib not called
  EXPECT_EQ(b.board.subdevices[1].values[1], 26214u);
  EXPECT_EQ(b.board.subdevices[1].values[0], 32768u);
  EXPECT_EQ(b.board.subdevices[2].state & ((1u << 7) | (1u << 3)), 1u << 7);
}

TEST(ComediSafe, RepeatedSafeCallsSendTheSameList) {
  Bench b;
  b.start(mixed_plan());
  b.board.subdevices[2].state = 0xffff;
  b.device.safe();
  const RecordedList first = b.board.last;
  // The board answered INSN_BITS with its line states (0xfff7); the next call must send the
  // safe bits again, not that answer.
  b.device.safe();
  ASSERT_EQ(b.board.last.size, first.size);
  for (std::size_t k = 0; k < first.size; ++k) {
    EXPECT_EQ(b.board.last.insns[k].data, first.insns[k].data) << k;
  }
  EXPECT_EQ(b.board.subdevices[2].state & ((1u << 7) | (1u << 3)), 1u << 7);
}

TEST(ComediSafe, WriteAfterSafeUsesItsOwnBuffers) {
  Bench b;
  b.start(mixed_plan());
  daq::OutputFrame frame;
  frame.value[0] = 5.0;
  ASSERT_EQ(b.device.write(frame), StepStatus::ok);
  b.device.safe();
  ASSERT_EQ(b.device.write(frame), StepStatus::ok);
  EXPECT_EQ(b.board.subdevices[1].values[1], 49151u);
  b.device.safe();
  EXPECT_EQ(b.board.subdevices[1].values[1], 26214u);
}

TEST(ComediSafe, DoesNothingBeforeConfigure) {
  Bench b;
  b.device.safe();
  ASSERT_TRUE(b.device.open().ok);
  b.device.safe();
  EXPECT_EQ(b.board.raw_calls, 0);
}

TEST(ComediSafe, LeavesErrnoAsItFoundIt) {
  Bench b;
  b.start(mixed_plan());
  b.board.fail_lists = true;
  b.board.fd = 7;  // the raw ioctl now fails with EBADF
  errno = ERANGE;
  b.device.safe();
  EXPECT_EQ(errno, ERANGE);
}

TEST(ComediClose, DrivesOutputsSafeAndReleasesTheDevice) {
  Bench b;
  b.start(mixed_plan());
  daq::OutputFrame frame;
  frame.value[0] = 5.0;
  ASSERT_EQ(b.device.write(frame), StepStatus::ok);
  b.device.close();
  EXPECT_EQ(b.board.raw_calls, 1);
  EXPECT_EQ(b.board.subdevices[1].values[1], 26214u);
  EXPECT_EQ(b.board.closes, 1);
  b.device.safe();  // after close: no descriptor, nothing issued
  b.device.close();
  EXPECT_EQ(b.board.raw_calls, 1);
  EXPECT_EQ(b.board.closes, 1);
}

TEST(ComediClose, DestructorClosesAnOpenDevice) {
  FakeBoard board = standard_board();
  {
    ComediDevice device("io0", {"/dev/comedi0", {}, {}}, std::make_unique<FakeComedi>(board));
    ASSERT_TRUE(device.open().ok);
  }
  EXPECT_EQ(board.closes, 1);
}

}  // namespace
}  // namespace rig::comedi::testing
