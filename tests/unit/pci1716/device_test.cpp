// The PCI-1716 driver against the register-level model of the card (card_model.hpp, written
// independently from the manual): expected counts, codes and register values are worked out
// here from Appendix C, not read back from the driver.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "card_model.hpp"
#include "fake_sysfs.hpp"
#include "pci1716/pci1716_device.hpp"
#include "rig/config.hpp"

namespace rig::pci1716 {
namespace {

using hal::daq::AnalogLine;
using hal::daq::Aref;
using hal::daq::DigitalLine;
using hal::daq::InputFrame;
using hal::daq::IoPlan;
using hal::daq::OutputFrame;
using hal::daq::Resolved;
using test::CardModel;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double kLsb20V = 20.0 / 65536.0;  // one count of the +/-10 V range

AnalogLine ai(unsigned channel, double min, double max, Aref aref = Aref::ground) {
  AnalogLine line;
  line.channel = channel;
  line.range = {min, max};
  line.aref = aref;
  return line;
}
AnalogLine ao(unsigned channel, double max, double safe_V) {
  AnalogLine line;
  line.channel = channel;
  line.range = {0.0, max};
  line.safe_value = safe_V;
  return line;
}

// The device on a CardModel it owns; `card` stays valid as long as `device`.
struct Bench {
  explicit Bench(Settings settings = {}) {
    auto model = std::make_unique<CardModel>();
    card = model.get();
    device = std::make_unique<Pci1716Device>("daq0", std::move(settings), std::move(model));
  }
  void open() { ASSERT_TRUE(device->open()); }
  void configure(const IoPlan& plan) {
    const auto result = device->configure(plan, resolved);
    ASSERT_TRUE(result) << result.reason;
  }
  CardModel* card = nullptr;
  std::unique_ptr<Pci1716Device> device;
  Resolved resolved;
};

// A PortIo in front of the model that runs a hook once, at the n-th status read.
class Interposer final : public PortIo {
 public:
  explicit Interposer(CardModel& card) : card_(card) {}
  std::function<void(CardModel&)> hook;
  int at_status_read = 1;
  bool read16(std::uint16_t offset, std::uint16_t& value) noexcept override {
    if (offset == CardModel::kControl && hook && --at_status_read == 0) hook(card_);
    return card_.read16(offset, value);
  }
  bool write16(std::uint16_t offset, std::uint16_t value) noexcept override {
    return card_.write16(offset, value);
  }
  bool write8(std::uint16_t offset, std::uint8_t value) noexcept override {
    return card_.write8(offset, value);
  }

 private:
  CardModel& card_;
};

TEST(Pci1716Device, DescribesTheFiveSubdevicesOfTheCard) {
  Bench b;
  b.open();
  const auto info = b.device->describe();
  ASSERT_EQ(info.subdevices.size(), 5u);
  const auto& in = info.subdevices[0];
  EXPECT_EQ(in.kind, hal::daq::SubdeviceKind::analog_input);
  EXPECT_EQ(in.channels, 16u);
  EXPECT_EQ(in.maxdata, 65535u);
  EXPECT_EQ(in.ranges.size(), 9u);
  EXPECT_EQ(in.arefs, hal::daq::aref_bit(Aref::ground) | hal::daq::aref_bit(Aref::differential));
  const auto& out = info.subdevices[1];
  EXPECT_EQ(out.kind, hal::daq::SubdeviceKind::analog_output);
  EXPECT_EQ(out.channels, 2u);
  ASSERT_EQ(out.ranges.size(), 2u);
  EXPECT_DOUBLE_EQ(out.ranges[0].max, 5.0);
  EXPECT_DOUBLE_EQ(out.ranges[1].max, 10.0);
  EXPECT_EQ(info.subdevices[2].kind, hal::daq::SubdeviceKind::digital_input);
  EXPECT_EQ(info.subdevices[3].kind, hal::daq::SubdeviceKind::digital_output);
  EXPECT_EQ(info.subdevices[4].kind, hal::daq::SubdeviceKind::other);
}

TEST(Pci1716Device, OpenStopsAnyTriggerSourceLeftRunningAndTouchesNoOutput) {
  Bench b;
  ASSERT_TRUE(b.card->write16(CardModel::kControl, CardModel::kPacer));
  ASSERT_TRUE(b.card->write16(CardModel::kDa0, 1234));
  b.open();
  EXPECT_EQ(b.card->control(), 0u);
  EXPECT_EQ(b.card->dac_code(0), 1234u);
}

TEST(Pci1716Device, OpenRefusesACardWithAnotherBoardId) {
  Settings settings;
  settings.board_id = 4;
  Bench b(settings);
  b.card->set_board_id(3);
  const auto result = b.device->open();
  EXPECT_FALSE(result);
  EXPECT_THAT(result.reason, HasSubstr("board ID 4"));
}

TEST(Pci1716Device, ProgramsEachChannelsRangeAndScansLowestToHighest) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.analog_inputs = {ai(3, -10, 10), ai(1, 0, 5), ai(2, -1.25, 1.25)};
  b.configure(plan);
  // Appendix C codes: +/-10 V = B/U 0, G 100; 0..5 V = B/U 1, G 001; +/-1.25 V = B/U 0, G 010.
  EXPECT_EQ(b.card->range_code(3), 0x04u);
  EXPECT_EQ(b.card->range_code(1), 0x11u);
  EXPECT_EQ(b.card->range_code(2), 0x02u);
  EXPECT_EQ(b.card->control(), CardModel::kSw);
  EXPECT_EQ(b.card->mux_start(), 1);
  EXPECT_EQ(b.card->mux_stop(), 3);
  b.card->set_input_V(1, 2.5);
  b.card->set_input_V(2, -0.625);
  b.card->set_input_V(3, 7.0);
  b.card->clear_log();
  InputFrame frame;
  ASSERT_EQ(b.device->read(frame), StepStatus::ok);
  EXPECT_THAT(b.card->last_converted_channels(), ElementsAre(1, 2, 3));
  // Plan order: line 0 is channel 3. counts = (V - min) / (max - min) * 65536.
  EXPECT_EQ(frame.counts[0], static_cast<std::uint32_t>(std::round(17.0 / 20.0 * 65536)));
  EXPECT_EQ(frame.counts[1], 32768u);  // mid-range of 0..5 V
  EXPECT_EQ(frame.counts[2], 16384u);  // a quarter of +/-1.25 V
  EXPECT_NEAR(frame.value[0], 7.0, kLsb20V / 2);
  EXPECT_DOUBLE_EQ(frame.value[1], 2.5);
  EXPECT_DOUBLE_EQ(frame.value[2], -0.625);
  EXPECT_TRUE(b.card->protocol_errors().empty()) << b.card->protocol_errors()[0];
}

TEST(Pci1716Device, RealignsTheScanEveryCycleWhateverTheMultiplexerWasLeftAt) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.analog_inputs = {ai(4, -10, 10), ai(5, -10, 10)};
  b.configure(plan);
  b.card->set_input_V(4, 1.0);
  b.card->set_input_V(5, -3.0);
  InputFrame frame;
  ASSERT_EQ(b.device->read(frame), StepStatus::ok);
  // One stray conversion (another tool, a glitch) leaves the scan pointing at channel 5.
  ASSERT_TRUE(b.card->write16(CardModel::kAdData, 0));
  std::uint16_t status = 0;
  ASSERT_TRUE(b.card->read16(CardModel::kControl, status));  // the stray sample lands
  ASSERT_EQ(b.card->mux_current(), 5);
  b.card->clear_log();
  ASSERT_EQ(b.device->read(frame), StepStatus::ok);
  EXPECT_THAT(b.card->last_converted_channels(), ElementsAre(4, 5));
  EXPECT_NEAR(frame.value[0], 1.0, kLsb20V);
  EXPECT_NEAR(frame.value[1], -3.0, kLsb20V);
}

TEST(Pci1716Device, UnusedChannelsInsideTheSpanAreConvertedAtTheWidestRangeAndDiscarded) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.analog_inputs = {ai(0, -5, 5), ai(1, -5, 5), ai(2, -5, 5), ai(4, -5, 5)};
  b.configure(plan);
  EXPECT_EQ(b.card->range_code(3), 0x04u);  // +/-10 V
  b.card->set_input_V(3, 9.0);
  b.card->set_input_V(4, -4.0);
  b.card->clear_log();
  InputFrame frame;
  ASSERT_EQ(b.device->read(frame), StepStatus::ok);
  EXPECT_THAT(b.card->last_converted_channels(), ElementsAre(0, 1, 2, 3, 4));
  EXPECT_NEAR(frame.value[3], -4.0, 10.0 / 65536);
}

TEST(Pci1716Device, SparseChannelsAreAddressedOneByOneInsteadOfScanningTheGap) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.analog_inputs = {ai(15, -10, 10), ai(0, -10, 10)};
  b.configure(plan);
  EXPECT_EQ(b.device->conversions_per_read(), 2u);
  b.card->set_input_V(0, 2.0);
  b.card->set_input_V(15, -6.0);
  b.card->clear_log();
  InputFrame frame;
  ASSERT_EQ(b.device->read(frame), StepStatus::ok);
  EXPECT_THAT(b.card->last_converted_channels(), ElementsAre(0, 15));
  EXPECT_NEAR(frame.value[0], -6.0, kLsb20V);
  EXPECT_NEAR(frame.value[1], 2.0, kLsb20V);
}

TEST(Pci1716Device, SixteenBitBipolarDataIsOffsetBinary) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.analog_inputs = {ai(0, -10, 10), ai(1, -10, 10), ai(2, -10, 10), ai(3, -10, 10)};
  b.configure(plan);
  b.card->set_input_V(0, -10.0);  // -FS = 0x0000
  b.card->set_input_V(1, 0.0);    // 0 V = 0x8000
  b.card->set_input_V(2, 10.0);   // +FS clamps to +FS - 1 LSB = 0xFFFF
  b.card->set_input_V(3, -12.0);  // below -FS clamps to 0
  InputFrame frame;
  ASSERT_EQ(b.device->read(frame), StepStatus::ok);
  EXPECT_EQ(frame.counts[0], 0x0000u);
  EXPECT_EQ(frame.counts[1], 0x8000u);
  EXPECT_EQ(frame.counts[2], 0xFFFFu);
  EXPECT_EQ(frame.counts[3], 0x0000u);
  EXPECT_DOUBLE_EQ(frame.value[0], -10.0);
  EXPECT_DOUBLE_EQ(frame.value[1], 0.0);
  EXPECT_DOUBLE_EQ(frame.value[2], 10.0 - kLsb20V);  // the manual's /65536, not /maxdata
}

TEST(Pci1716Device, SixteenBitUnipolarDataStartsAtZeroVolts) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.analog_inputs = {ai(6, 0, 10), ai(7, 0, 10)};
  b.configure(plan);
  EXPECT_EQ(b.card->range_code(6), 0x10u);  // B/U 1, G 000
  b.card->set_input_V(6, 0.0);
  b.card->set_input_V(7, 7.5);
  InputFrame frame;
  ASSERT_EQ(b.device->read(frame), StepStatus::ok);
  EXPECT_EQ(frame.counts[0], 0u);
  EXPECT_EQ(frame.counts[1], 49152u);  // 3/4 of 65536
  EXPECT_DOUBLE_EQ(frame.value[1], 7.5);
}

TEST(Pci1716Device, ADifferentialPairReadsEvenMinusOddAndNeverConvertsTheOddChannel) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.analog_inputs = {ai(2, -2.5, 2.5, Aref::differential), ai(4, -10, 10)};
  b.configure(plan);
  EXPECT_EQ(b.card->range_code(2), 0x21u);  // S/D 1, B/U 0, G 001
  EXPECT_EQ(b.card->range_code(4), 0x04u);
  b.card->set_input_V(2, 3.0);
  b.card->set_input_V(3, 1.75);
  b.card->set_input_V(4, -1.0);
  b.card->clear_log();
  InputFrame frame;
  ASSERT_EQ(b.device->read(frame), StepStatus::ok);
  EXPECT_THAT(b.card->last_converted_channels(), ElementsAre(2, 4));
  EXPECT_NEAR(frame.value[0], 1.25, 5.0 / 65536);
  EXPECT_NEAR(frame.value[1], -1.0, kLsb20V);
  EXPECT_TRUE(b.card->protocol_errors().empty());
}

TEST(Pci1716Device, DigitalInputsLandInPlanOrder) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.digital_inputs = {{-1, 7, false}, {-1, 0, false}, {-1, 15, false}};
  b.configure(plan);
  InputFrame frame;
  b.card->set_digital_inputs(0x8081);
  ASSERT_EQ(b.device->read(frame), StepStatus::ok);
  EXPECT_EQ(frame.digital, 0b111u);
  b.card->set_digital_inputs(0x0080 | 0x0002);  // DI 7 and DI 1 (not in the plan)
  ASSERT_EQ(b.device->read(frame), StepStatus::ok);
  EXPECT_EQ(frame.digital, 0b001u);
}

TEST(Pci1716Device, DigitalOutputsDriveOnlyThePlanBits) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.digital_outputs = {{-1, 4, true}, {-1, 9, false}};
  b.configure(plan);
  EXPECT_EQ(b.card->digital_outputs(), 0u);  // configure writes no output
  ASSERT_TRUE(b.device->write_safe());
  EXPECT_EQ(b.card->digital_outputs(), 1u << 4);
  OutputFrame frame;
  frame.digital = 0b10;  // line 1 = DO 9 on, line 0 = DO 4 off
  ASSERT_EQ(b.device->write(frame), StepStatus::ok);
  EXPECT_EQ(b.card->digital_outputs(), 1u << 9);
  frame.digital = 0xFFFFFFFF;  // bits beyond the plan's lines change nothing else
  ASSERT_EQ(b.device->write(frame), StepStatus::ok);
  EXPECT_EQ(b.card->digital_outputs(), (1u << 4) | (1u << 9));
}

TEST(Pci1716Device, DaCodesAreFractionsOfTheReferenceTheRangeSelects) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.analog_outputs = {ao(1, 5.0, 0.0), ao(0, 10.0, 0.0)};
  b.configure(plan);
  ASSERT_TRUE(b.device->write_safe());
  // Channel 0 on the internal 10 V reference (bit 0), channel 1 on the internal 5 V (bits 2, 3
  // clear); no external source bit.
  EXPECT_EQ(b.card->dac_reference_control(), 0b0001u);
  OutputFrame frame;
  frame.value[0] = 1.25;  // channel 1: 1.25 / 5 * 65536
  frame.value[1] = 2.5;   // channel 0: 2.5 / 10 * 65536
  ASSERT_EQ(b.device->write(frame), StepStatus::ok);
  EXPECT_EQ(b.card->dac_code(1), 16384u);
  EXPECT_EQ(b.card->dac_code(0), 16384u);
  EXPECT_DOUBLE_EQ(*b.card->dac_V(1), 1.25);
  EXPECT_DOUBLE_EQ(*b.card->dac_V(0), 2.5);
  frame.value[0] = 6.0;   // above 0..5 V: clamped to the top code
  frame.value[1] = -1.0;  // below 0 V: clamped to 0
  ASSERT_EQ(b.device->write(frame), StepStatus::ok);
  EXPECT_EQ(b.card->dac_code(1), 65535u);
  EXPECT_EQ(b.card->dac_code(0), 0u);
}

TEST(Pci1716Device, ANonFiniteOutputWritesTheSafeCodeAndReportsAnError) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.analog_outputs = {ao(0, 10.0, 5.0)};
  b.configure(plan);
  OutputFrame frame;
  frame.value[0] = std::nan("");
  EXPECT_EQ(b.device->write(frame), StepStatus::error);
  EXPECT_EQ(b.device->last_fault(), IoFault::not_finite);
  EXPECT_EQ(b.card->dac_code(0), 32768u);  // 5 V of 10 V
}

TEST(Pci1716Device, SafeWritesTheSafeValuesOverWhateverWasWritten) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.analog_outputs = {ao(0, 10.0, 5.0), ao(1, 5.0, 1.0)};
  plan.digital_outputs = {{-1, 0, false}, {-1, 3, true}};
  b.configure(plan);
  OutputFrame frame;
  frame.value = {9.0, 4.0};
  frame.digital = 0b01;
  ASSERT_EQ(b.device->write(frame), StepStatus::ok);
  b.device->safe();
  EXPECT_DOUBLE_EQ(*b.card->dac_V(0), 5.0);
  EXPECT_NEAR(*b.card->dac_V(1), 1.0, 5.0 / 65536);
  EXPECT_EQ(b.card->digital_outputs(), 1u << 3);
}

TEST(Pci1716Device, SafeBeforeConfigureTouchesNothing) {
  Bench b;
  b.open();
  const auto before = b.card->accesses();
  b.device->safe();
  EXPECT_EQ(b.card->accesses(), before);
}

TEST(Pci1716Device, CloseLeavesTheOutputsSafe) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.analog_outputs = {ao(0, 10.0, 2.5)};
  b.configure(plan);
  OutputFrame frame;
  frame.value[0] = 8.0;
  ASSERT_EQ(b.device->write(frame), StepStatus::ok);
  b.device->close();
  EXPECT_DOUBLE_EQ(*b.card->dac_V(0), 2.5);
}

TEST(Pci1716Device, ASlowConversionWithinThePollLimitIsRead) {
  Settings settings;
  settings.poll_limit = 5;
  Bench b(settings);
  b.open();
  IoPlan plan;
  plan.analog_inputs = {ai(0, -10, 10)};
  b.configure(plan);
  b.card->set_conversion_polls(5);
  b.card->set_input_V(0, 4.0);
  InputFrame frame;
  ASSERT_EQ(b.device->read(frame), StepStatus::ok);
  EXPECT_NEAR(frame.value[0], 4.0, kLsb20V);
}

TEST(Pci1716Device, AConversionSlowerThanThePollLimitIsAnError) {
  Settings settings;
  settings.poll_limit = 5;
  Bench b(settings);
  b.open();
  IoPlan plan;
  plan.analog_inputs = {ai(0, -10, 10)};
  b.configure(plan);
  b.card->set_conversion_polls(6);
  InputFrame frame;
  EXPECT_EQ(b.device->read(frame), StepStatus::error);
  EXPECT_EQ(b.device->last_fault(), IoFault::timeout);
}

TEST(Pci1716Device, ADeadConverterTimesOutInsteadOfHanging) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.analog_inputs = {ai(0, -10, 10)};
  b.configure(plan);
  b.card->freeze_conversions(true);
  const auto before = b.card->accesses();
  InputFrame frame;
  EXPECT_EQ(b.device->read(frame), StepStatus::error);
  EXPECT_EQ(b.device->last_fault(), IoFault::timeout);
  // MUX + clear FIFO + trigger + exactly poll_limit status reads.
  EXPECT_EQ(b.card->accesses() - before, 3u + 200u);
}

TEST(Pci1716Device, AFullFifoIsAnOverrunError) {
  auto card = std::make_unique<CardModel>();
  card->set_conversion_polls(0);  // each trigger lands in the FIFO at once
  auto port = std::make_unique<Interposer>(*card);
  // A runaway trigger source floods the FIFO while the first conversion is polled.
  port->hook = [](CardModel& c) {
    for (int i = 0; i < 1100; ++i) (void)c.write16(CardModel::kAdData, 0);
  };
  port->at_status_read = 1;
  Pci1716Device device("daq0", {}, std::move(port));
  ASSERT_TRUE(device.open());
  IoPlan plan;
  plan.analog_inputs = {ai(0, -10, 10), ai(1, -10, 10)};
  Resolved resolved;
  ASSERT_TRUE(device.configure(plan, resolved));
  InputFrame frame;
  EXPECT_EQ(device.read(frame), StepStatus::error);
  EXPECT_EQ(device.last_fault(), IoFault::overrun);
  EXPECT_GT(card->lost_samples(), 0u);
}

TEST(Pci1716Device, ASampleNobodyAskedForIsCaughtAtTheEndOfTheScan) {
  auto card = std::make_unique<CardModel>();
  card->set_conversion_polls(0);
  auto port = std::make_unique<Interposer>(*card);
  port->hook = [](CardModel& c) { (void)c.write16(CardModel::kAdData, 0); };
  port->at_status_read = 2;
  Pci1716Device device("daq0", {}, std::move(port));
  ASSERT_TRUE(device.open());
  IoPlan plan;
  plan.analog_inputs = {ai(0, -10, 10), ai(1, -10, 10)};
  Resolved resolved;
  ASSERT_TRUE(device.configure(plan, resolved));
  InputFrame frame;
  EXPECT_EQ(device.read(frame), StepStatus::error);
  EXPECT_EQ(device.last_fault(), IoFault::extra_samples);
}

TEST(Pci1716Device, AFailedPortAccessIsAnError) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.analog_inputs = {ai(0, -10, 10)};
  plan.analog_outputs = {ao(0, 10.0, 0.0)};
  b.configure(plan);
  b.card->fail_next_accesses(1);
  InputFrame in;
  EXPECT_EQ(b.device->read(in), StepStatus::error);
  EXPECT_EQ(b.device->last_fault(), IoFault::port);
  b.card->fail_next_accesses(1);
  OutputFrame out;
  EXPECT_EQ(b.device->write(out), StepStatus::error);
  EXPECT_EQ(b.device->last_fault(), IoFault::port);
}

TEST(Pci1716Device, ConfigureResolvesTheManualsConversions) {
  Bench b;
  b.open();
  IoPlan plan;
  plan.analog_inputs = {ai(0, 0, 2.5)};
  plan.analog_outputs = {ao(0, 5.0, 0.0)};
  b.configure(plan);
  const auto info = b.device->describe();
  ASSERT_EQ(b.resolved.analog_inputs.size(), 1u);
  const auto& in = b.resolved.analog_inputs[0];
  const auto& range = info.subdevices[0].ranges.at(in.range_index);
  EXPECT_DOUBLE_EQ(range.min, 0.0);
  EXPECT_DOUBLE_EQ(range.max, 2.5);
  EXPECT_EQ(in.calibration, hal::daq::Calibration::nominal);
  ASSERT_EQ(in.conversion.order, 1u);
  // V = min + counts * (max - min) / 65536.
  EXPECT_DOUBLE_EQ(in.conversion.c[0], 0.0);
  EXPECT_DOUBLE_EQ(in.conversion.c[1], 2.5 / 65536);
  const auto& out = b.resolved.analog_outputs.at(0);
  EXPECT_DOUBLE_EQ(info.subdevices[1].ranges.at(out.range_index).max, 5.0);
  EXPECT_DOUBLE_EQ(out.conversion.c[0] + out.conversion.c[1] * 2.5, 32768.0);
}

// configure() refusals: each names the line and the reason.
struct Refusal {
  const char* what;
  IoPlan plan;
  const char* line;
  const char* reason;
};

IoPlan with_ai(std::vector<AnalogLine> lines) {
  IoPlan p;
  p.analog_inputs = std::move(lines);
  return p;
}
IoPlan with_ao(std::vector<AnalogLine> lines) {
  IoPlan p;
  p.analog_outputs = std::move(lines);
  return p;
}

TEST(Pci1716Device, ConfigureRefusesWhatTheCardCannotDo) {
  AnalogLine on_ao_subdevice = ai(0, -10, 10);
  on_ao_subdevice.subdevice = 1;
  AnalogLine milliamps = ao(0, 20.0, 4.0);
  milliamps.range.unit = hal::daq::RangeUnit::milliampere;
  IoPlan duplicate_do;
  duplicate_do.digital_outputs = {{-1, 2, false}, {-1, 2, true}};
  IoPlan di_out_of_range;
  di_out_of_range.digital_inputs = {{-1, 16, false}};
  const std::vector<Refusal> cases = {
      {"channel", with_ai({ai(0, -10, 10), ai(16, -10, 10)}), "analog_inputs[1]", "channel 16"},
      {"odd differential", with_ai({ai(3, -10, 10, Aref::differential)}), "analog_inputs[0]",
       "odd"},
      {"pair's negative input", with_ai({ai(4, -5, 5, Aref::differential), ai(5, -5, 5)}),
       "analog_inputs[1]", "negative input"},
      {"range", with_ai({ai(0, 0, 3)}), "analog_inputs[0]", "not an A/D range"},
      {"aref common", with_ai({ai(0, -10, 10, Aref::common)}), "analog_inputs[0]", "common"},
      {"aref other", with_ai({ai(0, -10, 10, Aref::other)}), "analog_inputs[0]", "other"},
      {"duplicate", with_ai({ai(2, -10, 10), ai(2, -5, 5)}), "analog_inputs[1]", "already"},
      {"subdevice", with_ai({on_ao_subdevice}), "analog_inputs[0]", "analog outputs"},
      {"bipolar D/A", with_ao({[] {
         AnalogLine l = ao(0, 10.0, 0.0);
         l.range.min = -10.0;
         return l;
       }()}),
       "analog_outputs[0]", "not software-selectable on the PCI-1716 (jumpers); unverified"},
      {"D/A range", with_ao({ao(0, 2.0, 0.0)}), "analog_outputs[0]", "0..5 V, 0..10 V"},
      {"D/A channel", with_ao({ao(2, 10.0, 0.0)}), "analog_outputs[0]", "channel 2"},
      {"current output", with_ao({milliamps}), "analog_outputs[0]", "jumpers"},
      {"safe value", with_ao({ao(0, 5.0, 7.0)}), "analog_outputs[0]", "safe_value"},
      {"DO twice", duplicate_do, "digital_outputs[1]", "already"},
      {"DI channel", di_out_of_range, "digital_inputs[0]", "channel 16"},
  };
  for (const auto& c : cases) {
    Bench b;
    b.open();
    const auto result = b.device->configure(c.plan, b.resolved);
    EXPECT_FALSE(result) << c.what;
    EXPECT_THAT(result.reason, HasSubstr(std::string(c.line) + ": ")) << c.what;
    EXPECT_THAT(result.reason, HasSubstr(c.reason)) << c.what;
  }
}

TEST(Pci1716Device, ConfigureBeforeOpenIsAnError) {
  Bench b;
  EXPECT_FALSE(b.device->configure({}, b.resolved));
}

TEST(Pci1716Settings, ReadsEveryKeyAndDefaultsToSysfs) {
  auto doc = config::load_text(
      "slot: '03:00.0'\nboard_id: 7\naccess: ioport\nsysfs_root: /tmp/x\npoll_limit: 50\n",
      "test.yaml", {});
  const Settings s = read_settings(*doc.root);
  EXPECT_TRUE(doc.context->errors.empty()) << config::report(*doc.context);
  EXPECT_EQ(s.slot, "03:00.0");
  EXPECT_EQ(s.board_id, 7u);
  EXPECT_EQ(s.access, Access::ioport);
  EXPECT_EQ(s.sysfs_root, "/tmp/x");
  EXPECT_EQ(s.poll_limit, 50u);
  auto empty = config::load_text("{}", "test.yaml", {});
  const Settings d = read_settings(*empty.root);
  EXPECT_EQ(d.access, Access::sysfs);
  EXPECT_EQ(d.sysfs_root, "/sys");
  EXPECT_FALSE(d.board_id.has_value());
  EXPECT_EQ(d.poll_limit, 200u);
}

TEST(Pci1716Settings, ReportsUnknownKeysAndOutOfRangeValues) {
  auto doc = config::load_text("board_id: 16\naccess: mmio\npoll_limt: 3\n", "test.yaml", {});
  (void)read_settings(*doc.root);
  const std::string report = config::report(*doc.context);
  EXPECT_THAT(report, HasSubstr("board_id"));
  EXPECT_THAT(report, HasSubstr("access"));
  EXPECT_THAT(report, HasSubstr("poll_limt"));
}

// The production path end to end on a fake sysfs: the factory, discovery, the sysfs PortIo on
// a regular file standing in for resource2, and register writes landing at their offsets.
TEST(Pci1716Factory, FindsTheCardInSysfsAndProgramsItThroughTheResourceFile) {
  test::FakeSysfs sys;
  sys.add_card("0000:03:00.0", 0xe000);
  sys.add_card("0000:05:00.0", 0xd000);
  sys.add_register_file("0000:03:00.0", 1);
  sys.add_register_file("0000:05:00.0", 2);
  auto doc =
      config::load_text("board_id: 2\nsysfs_root: " + sys.root().string() + "\n", "test.yaml", {});
  auto device = make_pci1716_device("daq0", *doc.root);
  ASSERT_TRUE(doc.context->errors.empty()) << config::report(*doc.context);
  const auto opened = device->open();
  ASSERT_TRUE(opened) << opened.reason;
  EXPECT_THAT(device->describe().location, HasSubstr("0000:05:00.0 (I/O 0xd000, board ID 2"));
  IoPlan plan;
  plan.analog_outputs = {ao(1, 10.0, 5.0)};
  Resolved resolved;
  ASSERT_TRUE(device->configure(plan, resolved));
  EXPECT_EQ(sys.register_word("0000:05:00.0", 6), kControlSoftwareTrigger);
  ASSERT_TRUE(device->write_safe());
  EXPECT_EQ(sys.register_word("0000:05:00.0", 12), 32768u);   // D/A 1: 5 V of 10 V
  EXPECT_EQ(sys.register_word("0000:05:00.0", 14), 1u << 2);  // D/A 1 on the 10 V reference
  EXPECT_EQ(sys.register_word("0000:03:00.0", 12), 0u);       // the other card untouched
}

}  // namespace
}  // namespace rig::pci1716
