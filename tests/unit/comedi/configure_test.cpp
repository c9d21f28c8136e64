// configure(): subdevice discovery, channel, range and aref checks, and their error texts.
#include <gtest/gtest.h>

#include "unit/comedi/device_fixture.hpp"

namespace rig::comedi::testing {
namespace {

using ::testing::HasSubstr;

TEST(ComediConfigure, FindsTheFirstSubdeviceOfEachKindByType) {
  Bench b;
  daq::IoPlan plan;
  plan.analog_inputs = {analog(0)};
  plan.analog_outputs = {analog(1)};
  b.start(plan);
  EXPECT_EQ(b.resolved.analog_inputs.at(0).subdevice, 0u);
  EXPECT_EQ(b.resolved.analog_outputs.at(0).subdevice, 1u);
  EXPECT_EQ(b.resolved.analog_inputs.at(0).maxdata, 65535u);
}

TEST(ComediConfigure, DigitalLinesFallBackToTheDioSubdevice) {
  Bench b;  // no DI or DO subdevice, a DIO at index 2
  daq::IoPlan plan;
  plan.digital_inputs = {digital(0)};
  plan.digital_outputs = {digital(1)};
  b.start(plan);
  ASSERT_TRUE(b.device.write_safe().ok);
  EXPECT_EQ(b.board.last.size, 1u);
  EXPECT_EQ(b.board.last.insns[0].subdev, 2u);  // the output bank of the safe list
}

TEST(ComediConfigure, DigitalOutputsPreferADoSubdeviceOverDio) {
  FakeBoard board = standard_board();
  FakeSubdevice dout;
  dout.type = COMEDI_SUBD_DO;
  dout.flags = SDF_WRITABLE;
  dout.channels = 8;
  dout.maxdata = 1;
  board.subdevices.push_back(dout);  // index 3, after the DIO at 2
  Bench b(board);
  daq::IoPlan plan;
  plan.digital_outputs = {digital(4)};
  b.start(plan);
  ASSERT_TRUE(b.device.write_safe().ok);
  EXPECT_EQ(b.board.last.insns[0].subdev, 3u);
  EXPECT_TRUE(b.board.dio_configs.empty());  // a DO has no direction to set
}

TEST(ComediConfigure, ExplicitSubdeviceOfTheWrongKindIsRefused) {
  Bench b;
  daq::IoPlan plan;
  plan.analog_inputs = {analog(0), analog(0, {-10.0, 10.0}, daq::Aref::ground, 1)};
  const std::string e = b.configure_error(plan);
  EXPECT_THAT(e, HasSubstr("analog_inputs[1]"));
  EXPECT_THAT(e, HasSubstr("subdevice 1 is analog output, not analog input"));
}

TEST(ComediConfigure, ExplicitDioSubdeviceServesDigitalOutputsButNotAnalogOnes) {
  Bench b;
  daq::IoPlan plan;
  plan.digital_outputs = {digital(3, 2)};
  b.start(plan);

  daq::IoPlan wrong;
  wrong.digital_outputs = {digital(3, 0)};
  EXPECT_THAT(b.configure_error(wrong),
              HasSubstr("digital_outputs[0]: subdevice 0 is analog input, not digital output or "
                        "digital I/O"));
}

TEST(ComediConfigure, MissingSubdeviceIndexIsNamed) {
  Bench b;
  daq::IoPlan plan;
  plan.analog_outputs = {analog(0, {-10.0, 10.0}, daq::Aref::ground, 7)};
  EXPECT_THAT(b.configure_error(plan),
              HasSubstr("analog_outputs[0]: subdevice 7 does not exist (/dev/comedi0 has 3"));
}

TEST(ComediConfigure, BoardWithoutTheKindSaysSo) {
  FakeBoard board = standard_board();
  board.subdevices.resize(2);  // no DIO
  Bench b(board);
  daq::IoPlan plan;
  plan.digital_inputs = {digital(0)};
  EXPECT_THAT(b.configure_error(plan),
              HasSubstr("digital_inputs[0]: no digital input or digital I/O subdevice on "
                        "/dev/comedi0"));
}

TEST(ComediConfigure, ChannelOutOfRangeNamesTheLineAndTheChannelCount) {
  Bench b;
  daq::IoPlan plan;
  plan.analog_inputs = {analog(0), analog(1), analog(9)};
  EXPECT_EQ(b.configure_error(plan),
            "analog_inputs[2]: channel 9 out of range (subdevice 0 has 8 channels)");
}

TEST(ComediConfigure, DigitalChannelOutOfRangeIsRefused) {
  Bench b;
  daq::IoPlan plan;
  plan.digital_outputs = {digital(16)};
  EXPECT_EQ(b.configure_error(plan),
            "digital_outputs[0]: channel 16 out of range (subdevice 2 has 16 channels)");
}

TEST(ComediConfigure, RangeIsChosenByItsLimits) {
  Bench b;
  daq::IoPlan plan;
  plan.analog_inputs = {analog(0, {0.0, 10.0}), analog(1, {-5.0, 5.0}),
                        analog(2, {-10.0 + 5e-7, 10.0 - 5e-7})};  // within 1e-6
  plan.analog_outputs = {
      analog(0, {4.0, 20.0, daq::RangeUnit::milliampere}, daq::Aref::ground, -1, 4.0)};
  b.start(plan);
  EXPECT_EQ(b.resolved.analog_inputs[0].range_index, 2u);
  EXPECT_EQ(b.resolved.analog_inputs[1].range_index, 1u);
  EXPECT_EQ(b.resolved.analog_inputs[2].range_index, 0u);
  EXPECT_EQ(b.resolved.analog_outputs[0].range_index, 1u);
}

TEST(ComediConfigure, UnknownRangeErrorListsTheAvailableOnes) {
  Bench b;
  daq::IoPlan plan;
  plan.analog_inputs = {analog(3, {-7.0, 7.0})};
  EXPECT_EQ(b.configure_error(plan),
            "analog_inputs[0]: no range -7..7 V on subdevice 0 channel 3 (available: -10..10 V, "
            "-5..5 V, 0..10 V)");
}

TEST(ComediConfigure, RangeMustMatchInUnitAsWellAsLimits) {
  Bench b;
  daq::IoPlan plan;
  plan.analog_outputs = {analog(0, {-10.0, 10.0, daq::RangeUnit::milliampere})};
  EXPECT_THAT(b.configure_error(plan),
              HasSubstr("no range -10..10 mA on subdevice 1 channel 0 (available: -10..10 V, "
                        "4..20 mA)"));
}

TEST(ComediConfigure, RangeOffByMoreThanTheToleranceIsRefused) {
  Bench b;
  daq::IoPlan plan;
  plan.analog_inputs = {analog(0, {-5.0, 5.00001})};
  EXPECT_THAT(b.configure_error(plan), HasSubstr("no range"));
}

TEST(ComediConfigure, UnsupportedArefSaysWhichAreSupported) {
  Bench b;
  daq::IoPlan plan;
  plan.analog_inputs = {analog(0), analog(1, {-10.0, 10.0}, daq::Aref::common)};
  EXPECT_EQ(b.configure_error(plan),
            "analog_inputs[1]: aref common not supported by subdevice 0 (supports ground, "
            "differential)");
}

TEST(ComediConfigure, OutputArefIsCheckedToo) {
  Bench b;
  daq::IoPlan plan;
  plan.analog_outputs = {analog(0, {-10.0, 10.0}, daq::Aref::differential)};
  EXPECT_EQ(b.configure_error(plan),
            "analog_outputs[0]: aref differential not supported by subdevice 1 (supports "
            "ground)");
}

TEST(ComediConfigure, DioLinesGetTheirDirection) {
  Bench b;
  daq::IoPlan plan;
  plan.digital_inputs = {digital(5), digital(1)};
  plan.digital_outputs = {digital(7)};
  b.start(plan);
  ASSERT_EQ(b.board.dio_configs.size(), 3u);
  EXPECT_EQ(b.board.dio_configs[0].channel, 5u);
  EXPECT_EQ(b.board.dio_configs[0].direction, static_cast<unsigned>(COMEDI_INPUT));
  EXPECT_EQ(b.board.dio_configs[1].channel, 1u);
  EXPECT_EQ(b.board.dio_configs[1].direction, static_cast<unsigned>(COMEDI_INPUT));
  EXPECT_EQ(b.board.dio_configs[2].channel, 7u);
  EXPECT_EQ(b.board.dio_configs[2].direction, static_cast<unsigned>(COMEDI_OUTPUT));
  EXPECT_EQ(b.board.subdevices[2].output, std::uint64_t{1} << 7);
}

TEST(ComediConfigure, ADigitalLineCannotBeBothInputAndOutput) {
  Bench b;
  daq::IoPlan plan;
  plan.digital_inputs = {digital(4)};
  plan.digital_outputs = {digital(4)};
  EXPECT_EQ(b.configure_error(plan),
            "digital_outputs[0]: subdevice 2 channel 4 is already used by digital_inputs[0]");
  EXPECT_TRUE(b.board.dio_configs.empty());  // nothing reconfigured by a refused plan
}

TEST(ComediConfigure, AnAnalogOutputCannotBeWrittenTwice) {
  Bench b;
  daq::IoPlan plan;
  plan.analog_outputs = {analog(1), analog(1)};
  EXPECT_EQ(b.configure_error(plan),
            "analog_outputs[1]: subdevice 1 channel 1 is already written by analog_outputs[0]");
}

TEST(ComediConfigure, TooManyLinesAreRefused) {
  Bench b;
  daq::IoPlan plan;
  plan.analog_inputs.assign(daq::kMaxAnalogLines + 1, analog(0));
  EXPECT_THAT(b.configure_error(plan), HasSubstr("analog_inputs: 33 lines, at most 32"));
}

TEST(ComediConfigure, ConfigureBeforeOpenFails) {
  Bench b;
  daq::Resolved r;
  EXPECT_FALSE(b.device.configure({}, r).ok);
}

TEST(ComediConfigure, ConfigureWritesNoOutput) {
  Bench b;
  daq::IoPlan plan;
  plan.analog_outputs = {analog(0, {-10.0, 10.0}, daq::Aref::ground, -1, 2.0)};
  plan.digital_outputs = {digital(2, -1, true)};
  b.start(plan);
  EXPECT_EQ(b.board.insnlist_calls, 0);
  EXPECT_EQ(b.board.raw_calls, 0);
}

}  // namespace
}  // namespace rig::comedi::testing
