// The card model against the manual's register tables (PCI-1710 series User's Manual,
// Appendix C), with counts computed by hand from counts = round((V - min) / (max - min) * 65536)
// clamped to 0..65535. A driver tested against the model is only as right as the model; these
// tests pin the model to the manual without going through any driver code.

#include "unit/pci1716/card_model.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rig::pci1716::test {
namespace {

using M = CardModel;

// Range codes from the manual's table (BASE+2).
constexpr std::uint16_t kBip5 = 0x00;
constexpr std::uint16_t kBip2p5 = 0x01;
constexpr std::uint16_t kBip1p25 = 0x02;
constexpr std::uint16_t kBip0p625 = 0x03;
constexpr std::uint16_t kBip10 = 0x04;
constexpr std::uint16_t kUni10 = 0x10;
constexpr std::uint16_t kUni5 = 0x11;
constexpr std::uint16_t kUni2p5 = 0x12;
constexpr std::uint16_t kUni1p25 = 0x13;
constexpr std::uint16_t kDiff = 0x20;

// Raw register traffic, written here from the register map so the tests share no driver code.
class CardModelTest : public ::testing::Test {
 protected:
  void w16(std::uint16_t offset, std::uint16_t value) { ASSERT_TRUE(card.write16(offset, value)); }
  void w8(std::uint16_t offset, std::uint8_t value) { ASSERT_TRUE(card.write8(offset, value)); }
  std::uint16_t r16(std::uint16_t offset) {
    std::uint16_t value = 0;
    EXPECT_TRUE(card.read16(offset, value));
    return value;
  }
  void select(int start, int stop) {
    w16(M::kMux, static_cast<std::uint16_t>(start | (stop << 8)));
  }
  // Range entry for one channel: point the mux start at it, then write BASE+2.
  void set_range(int channel, std::uint16_t code) {
    select(channel, channel);
    w16(M::kAdRange, code);
  }
  void trigger() { w16(M::kAdData, 0); }
  std::uint16_t status() { return r16(M::kControl); }
  // One software-triggered conversion of the current channel, polled until FE = 0.
  std::uint16_t convert_one() {
    trigger();
    for (int i = 0; i < 100 && (status() & M::kFe) != 0; ++i) {
    }
    return r16(M::kAdData);
  }
  std::uint16_t convert_at(int channel, std::uint16_t code, double volts) {
    card.set_input_V(channel, volts);
    set_range(channel, code);
    return convert_one();
  }
  void SetUp() override { w16(M::kControl, M::kSw); }

  CardModel card;
};

TEST_F(CardModelTest, BipolarFiveVoltRangeFollowsTheManualsFormula) {
  // (2.5 + 5) / 10 * 65536 = 49152; (0 + 5) / 10 * 65536 = 32768; -5 V is -FS.
  EXPECT_EQ(convert_at(0, kBip5, 2.5), 0xC000);
  EXPECT_EQ(convert_at(0, kBip5, 0.0), 0x8000);
  EXPECT_EQ(convert_at(0, kBip5, -5.0), 0x0000);
  EXPECT_TRUE(card.protocol_errors().empty());
}

TEST_F(CardModelTest, TopOfUnipolarRangeSaturatesAtFfff) {
  // 10 V on 0..10 V is 65536 counts before the clamp; +FS - 1 LSB is the last code.
  EXPECT_EQ(convert_at(3, kUni10, 10.0), 0xFFFF);
  EXPECT_EQ(convert_at(3, kUni10, 12.0), 0xFFFF);
  EXPECT_EQ(convert_at(3, kUni10, -1.0), 0x0000);
  EXPECT_EQ(convert_at(3, kUni10, 10.0 - 10.0 / 65536.0), 0xFFFF);
}

TEST_F(CardModelTest, MinusTenVoltsOnTenVoltRangeIsZero) {
  EXPECT_EQ(convert_at(7, kBip10, -10.0), 0x0000);
  EXPECT_EQ(convert_at(7, kBip10, -11.0), 0x0000);
}

TEST_F(CardModelTest, EveryTableRangeMapsItsQuarterPointToCount4000) {
  // min + (max - min) / 4 is exactly 16384 counts on every range of the table.
  struct Row {
    std::uint16_t code;
    double min_V;
    double max_V;
  };
  const std::vector<Row> table = {
      {kBip5, -5, 5},     {kBip2p5, -2.5, 2.5}, {kBip1p25, -1.25, 1.25}, {kBip0p625, -0.625, 0.625},
      {kBip10, -10, 10},  {kUni10, 0, 10},      {kUni5, 0, 5},           {kUni2p5, 0, 2.5},
      {kUni1p25, 0, 1.25}};
  for (const Row& row : table) {
    const double quarter = row.min_V + (row.max_V - row.min_V) / 4.0;
    EXPECT_EQ(convert_at(5, row.code, quarter), 0x4000) << "code " << row.code;
    EXPECT_EQ(convert_at(5, row.code, row.min_V), 0x0000) << "code " << row.code;
  }
  EXPECT_TRUE(card.protocol_errors().empty());
}

TEST_F(CardModelTest, RoundsToTheNearestCount) {
  // 1 LSB on +/-10 V is 20 / 65536 V.
  const double lsb = 20.0 / 65536.0;
  EXPECT_EQ(convert_at(0, kBip10, 0.4 * lsb), 0x8000);
  EXPECT_EQ(convert_at(0, kBip10, 0.6 * lsb), 0x8001);
  EXPECT_EQ(convert_at(0, kBip10, -0.6 * lsb), 0x7FFF);
  // 1 V on +/-2.5 V: 3.5 / 5 * 65536 = 45875.2.
  EXPECT_EQ(convert_at(0, kBip2p5, 1.0), 45875);
}

TEST_F(CardModelTest, DifferentialPairReadsEvenMinusOddWithTheEvenChannelsRange) {
  card.set_input_V(4, 3.0);
  card.set_input_V(5, 1.0);
  set_range(5, kUni1p25);  // the odd channel's entry must not matter
  set_range(4, kBip5 | kDiff);
  // 3 V - 1 V = 2 V: (2 + 5) / 10 * 65536 = 45875.2.
  EXPECT_EQ(convert_one(), 45875);
  card.set_input_V(5, 4.0);  // 3 - 4 = -1 V: 4 / 10 * 65536 = 26214.4
  set_range(4, kBip5 | kDiff);
  EXPECT_EQ(convert_one(), 26214);
  EXPECT_TRUE(card.protocol_errors().empty());
}

TEST_F(CardModelTest, SingleEndedReadingOfAPairsChannelIgnoresItsPartner) {
  card.set_input_V(4, 3.0);
  card.set_input_V(5, 1.0);
  set_range(4, kBip5);
  EXPECT_EQ(convert_one(), 52429);  // (3 + 5) / 10 * 65536 = 52428.8
}

TEST_F(CardModelTest, OddChannelAsDifferentialInputIsAProtocolError) {
  card.set_input_V(3, 2.0);
  EXPECT_EQ(convert_at(3, kBip5 | kDiff, 2.0), 0x0000);
  ASSERT_EQ(card.protocol_errors().size(), 1u);
  EXPECT_NE(card.protocol_errors()[0].find("odd channel"), std::string::npos);
}

TEST_F(CardModelTest, ReservedRangeCodesAreRecordedAndConvertAsZero) {
  const std::vector<std::uint16_t> reserved = {0x05, 0x06, 0x07, 0x14, 0x15, 0x16, 0x17};
  for (const std::uint16_t code : reserved) {
    card.clear_protocol_errors();
    EXPECT_EQ(convert_at(2, code, 1.0), 0x0000) << "code " << code;
    ASSERT_EQ(card.error_count(), 1u) << "code " << code;
    EXPECT_NE(card.protocol_errors()[0].find("reserved range code"), std::string::npos);
  }
}

TEST_F(CardModelTest, RangeWriteGoesToTheMuxStartChannelAndIsKept) {
  select(6, 9);
  w16(M::kAdRange, kUni5);
  EXPECT_EQ(card.range_code(6), kUni5);
  EXPECT_EQ(card.range_code(7), kBip5);  // power-on entry, untouched
  set_range(7, kBip10);
  EXPECT_EQ(card.range_code(6), kUni5);
  EXPECT_EQ(card.range_code(7), kBip10);
}

TEST_F(CardModelTest, ScanSamplesEachChannelWithItsOwnRangeAndWrapsFromStopToStart) {
  set_range(2, kBip5);
  set_range(3, kUni10);
  set_range(4, kBip10);
  card.set_input_V(2, 2.5);  // 0xC000 on +/-5 V
  card.set_input_V(3, 5.0);  // 0x8000 on 0..10 V
  card.set_input_V(4, 5.0);  // 0xC000 on +/-10 V
  select(2, 4);
  card.clear_log();
  const std::vector<std::uint16_t> expected = {0xC000, 0x8000, 0xC000, 0xC000, 0x8000};
  for (const std::uint16_t counts : expected) EXPECT_EQ(convert_one(), counts);
  EXPECT_EQ(card.last_converted_channels(), (std::vector<int>{2, 3, 4, 2, 3}));
  EXPECT_EQ(card.mux_current(), 4);
}

TEST_F(CardModelTest, MuxWriteRestartsTheScanAtItsStartChannel) {
  select(0, 3);
  (void)convert_one();
  (void)convert_one();
  select(0, 3);
  card.clear_log();
  (void)convert_one();
  EXPECT_EQ(card.last_converted_channels(), (std::vector<int>{0}));
  EXPECT_EQ(card.mux_start(), 0);
  EXPECT_EQ(card.mux_stop(), 3);
}

TEST_F(CardModelTest, ScanWithStartAboveStopRunsThroughFifteenToStop) {
  select(14, 1);
  card.clear_log();
  for (int i = 0; i < 5; ++i) (void)convert_one();
  EXPECT_EQ(card.last_converted_channels(), (std::vector<int>{14, 15, 0, 1, 14}));
}

TEST_F(CardModelTest, MuxChannelAboveFifteenIsRejected) {
  select(0, 3);
  w16(M::kMux, 0x1000);  // stop 16
  EXPECT_EQ(card.error_count(), 1u);
  EXPECT_EQ(card.mux_stop(), 3);
}

TEST_F(CardModelTest, TriggerWithSwDisabledIsRecordedAndConvertsNothing) {
  w16(M::kControl, M::kPacer);
  trigger();
  EXPECT_NE(status() & M::kFe, 0);
  EXPECT_EQ(card.conversions(), 0u);
  ASSERT_EQ(card.protocol_errors().size(), 1u);
  EXPECT_NE(card.protocol_errors()[0].find("trigger with SW disabled"), std::string::npos);
}

TEST_F(CardModelTest, MoreThanOneTriggerSourceIsAProtocolError) {
  w16(M::kControl, M::kSw | M::kExt);
  ASSERT_EQ(card.protocol_errors().size(), 1u);
  EXPECT_NE(card.protocol_errors()[0].find("SW/PACER/EXT"), std::string::npos);
  card.clear_protocol_errors();
  w16(M::kControl, M::kSw | (1u << 3) | (1u << 4) | (1u << 5) | (1u << 6));  // GATE..CNT0
  EXPECT_EQ(card.error_count(), 0u);
  EXPECT_EQ(card.control(), 0x79);
}

TEST_F(CardModelTest, SampleAppearsOnTheConfiguredStatusPoll) {
  card.set_conversion_polls(3);
  trigger();
  EXPECT_TRUE(card.conversion_in_progress());
  EXPECT_NE(status() & M::kFe, 0);
  EXPECT_NE(status() & M::kFe, 0);
  EXPECT_EQ(status() & M::kFe, 0);
  EXPECT_EQ(r16(M::kAdData), 0x8000);
  EXPECT_TRUE(card.protocol_errors().empty());
}

TEST_F(CardModelTest, DefaultConversionIsVisibleOnTheFirstPoll) {
  trigger();
  EXPECT_EQ(status() & M::kFe, 0);
}

TEST_F(CardModelTest, InputIsHeldAtTheTrigger) {
  card.set_input_V(0, 2.5);
  trigger();
  card.set_input_V(0, -5.0);
  (void)status();
  EXPECT_EQ(r16(M::kAdData), 0xC000);
}

TEST_F(CardModelTest, TriggerDuringAConversionIsLostAndRecorded) {
  card.set_conversion_polls(2);
  trigger();
  trigger();
  (void)status();
  (void)status();
  EXPECT_EQ(card.fifo_size(), 1u);
  EXPECT_EQ(card.conversions(), 1u);
  ASSERT_EQ(card.protocol_errors().size(), 1u);
  EXPECT_NE(card.protocol_errors()[0].find("in progress"), std::string::npos);
}

TEST_F(CardModelTest, FifoIsFirstInFirstOut) {
  select(0, 2);
  card.set_input_V(0, -5.0);
  card.set_input_V(1, 0.0);
  card.set_input_V(2, 2.5);
  for (int i = 0; i < 3; ++i) {
    trigger();
    (void)status();
  }
  EXPECT_EQ(r16(M::kAdData), 0x0000);
  EXPECT_EQ(r16(M::kAdData), 0x8000);
  EXPECT_EQ(r16(M::kAdData), 0xC000);
}

TEST_F(CardModelTest, FifoFlagsHalfAtFiveHundredTwelveAndFullAtOneThousandTwentyFour) {
  const auto fill_one = [this] {
    trigger();
    return status();
  };
  for (int i = 1; i < 512; ++i) EXPECT_EQ(fill_one() & (M::kFe | M::kFh | M::kFf), 0) << i;
  EXPECT_EQ(fill_one() & (M::kFe | M::kFh | M::kFf), M::kFh);  // 512
  for (int i = 513; i < 1024; ++i) (void)fill_one();
  EXPECT_EQ(fill_one() & (M::kFh | M::kFf), M::kFh | M::kFf);  // 1024
  EXPECT_EQ(card.fifo_size(), 1024u);
  EXPECT_EQ(card.lost_samples(), 0u);
}

TEST_F(CardModelTest, SampleIntoFullFifoIsLostAndFfLatchesUntilClear) {
  card.set_input_V(0, -5.0);
  for (int i = 0; i < 1024; ++i) {
    trigger();
    (void)status();
  }
  card.set_input_V(0, 2.5);
  trigger();
  EXPECT_NE(status() & M::kFf, 0);
  EXPECT_EQ(card.lost_samples(), 1u);
  EXPECT_EQ(card.conversions(), 1025u);
  EXPECT_EQ(r16(M::kAdData), 0x0000);  // the oldest sample, not the lost one
  EXPECT_NE(status() & M::kFf, 0);     // 1023 left, FF still set: samples were lost
  w8(M::kClearFifo, 0);
  EXPECT_EQ(status() & (M::kFe | M::kFh | M::kFf), M::kFe);
  EXPECT_EQ(card.fifo_size(), 0u);
}

TEST_F(CardModelTest, EmptyFifoReadReturnsTheLastValueAndIsRecorded) {
  card.set_input_V(0, 2.5);
  EXPECT_EQ(convert_one(), 0xC000);
  EXPECT_EQ(r16(M::kAdData), 0xC000);
  ASSERT_EQ(card.protocol_errors().size(), 1u);
  EXPECT_NE(card.protocol_errors()[0].find("empty FIFO"), std::string::npos);
}

TEST_F(CardModelTest, ByteWritesClearInterruptAndFifoSeparately) {
  trigger();
  (void)status();
  w8(M::kClearIrq, 0);
  EXPECT_EQ(card.fifo_size(), 1u);
  EXPECT_EQ(card.irq_clears(), 1u);
  w8(M::kClearFifo, 0xAB);
  EXPECT_EQ(card.fifo_size(), 0u);
  EXPECT_EQ(card.error_count(), 0u);
}

TEST_F(CardModelTest, WordWriteToBasePlusEightClearsBothWithoutError) {
  trigger();
  (void)status();
  w16(M::kClearIrq, 0);
  EXPECT_EQ(card.fifo_size(), 0u);
  EXPECT_EQ(card.irq_clears(), 1u);
  EXPECT_EQ(card.fifo_clears(), 1u);
  EXPECT_EQ(card.error_count(), 0u);
}

TEST_F(CardModelTest, DacVoltageFollowsCodeAndInternalReference) {
  w16(M::kDa0, 0x8000);
  w16(M::kDa1, 0x4000);
  EXPECT_EQ(card.dac_code(0), 0x8000);
  EXPECT_DOUBLE_EQ(*card.dac_V(0), 2.5);   // 32768 / 65536 * 5 V
  EXPECT_DOUBLE_EQ(*card.dac_V(1), 1.25);  // 16384 / 65536 * 5 V
  w16(M::kDaRef, 0b0100);                  // channel 1: bit 2 = 10 V
  EXPECT_DOUBLE_EQ(*card.dac_V(0), 2.5);
  EXPECT_DOUBLE_EQ(*card.dac_V(1), 2.5);
  w16(M::kDaRef, 0b0001);  // channel 0: bit 0 = 10 V
  EXPECT_DOUBLE_EQ(*card.dac_V(0), 5.0);
  EXPECT_DOUBLE_EQ(*card.dac_V(1), 1.25);
}

TEST_F(CardModelTest, DacOnExternalReferenceIsUnknownUntilItsVoltageIsGiven) {
  w16(M::kDa1, 0xC000);
  w16(M::kDaRef, 0b1000);  // channel 1: bit 3 = external
  EXPECT_FALSE(card.dac_V(1).has_value());
  ASSERT_TRUE(card.dac_V(0).has_value());
  card.set_external_reference_V(1, 8.0);
  EXPECT_DOUBLE_EQ(*card.dac_V(1), 6.0);  // 0.75 * 8 V
}

TEST_F(CardModelTest, DigitalInputsOutputsAndBoardId) {
  card.set_digital_inputs(0xA5C3);
  EXPECT_EQ(r16(M::kDio), 0xA5C3);
  w16(M::kDio, 0x1234);
  EXPECT_EQ(card.digital_outputs(), 0x1234);
  EXPECT_EQ(r16(M::kDio), 0xA5C3);  // the same offset reads DI, not DO
  card.set_board_id(11);
  EXPECT_EQ(r16(M::kBoardId), 11);
  EXPECT_THROW(card.set_board_id(16), std::out_of_range);
  EXPECT_EQ(card.error_count(), 0u);
}

TEST_F(CardModelTest, CountersStoreWritesAndReadThemBack) {
  w16(M::kCounter0, 0x0102);
  w16(M::kCounter0 + 2, 0x0304);
  w16(M::kCounter0 + 4, 0x0506);
  w16(M::kCounterCtl, 0x0034);
  EXPECT_EQ(r16(M::kCounter0), 0x0102);
  EXPECT_EQ(r16(M::kCounter0 + 2), 0x0304);
  EXPECT_EQ(r16(M::kCounter0 + 4), 0x0506);
  EXPECT_EQ(card.counter_control(), 0x0034);
  EXPECT_EQ(card.error_count(), 0u);
}

TEST_F(CardModelTest, ReadingWriteOnlyRegistersIsRecordedAndFloats) {
  const std::vector<std::uint16_t> write_only = {2, 4, 8, 10, 12, 14, 30};
  for (const std::uint16_t offset : write_only) EXPECT_EQ(r16(offset), 0xFFFF) << offset;
  EXPECT_EQ(card.error_count(), write_only.size());
  EXPECT_NE(card.protocol_errors()[0].find("write-only"), std::string::npos);
}

TEST_F(CardModelTest, UnknownOffsetsAndWrongWidthsAreRecorded) {
  const std::uint16_t before = card.control();
  EXPECT_EQ(r16(18), 0xFFFF);  // not in the map
  EXPECT_EQ(r16(9), 0xFFFF);   // a byte register read as a word
  EXPECT_EQ(r16(32), 0xFFFF);  // past the 32-byte BAR
  w16(22, 1);                  // not in the map
  w16(9, 1);                   // byte register written as a word
  w16(M::kBoardId, 1);         // read-only
  w8(M::kControl, 0x02);       // byte write where the map says word
  w8(M::kDio, 0xFF);
  EXPECT_EQ(card.error_count(), 8u);
  EXPECT_EQ(card.control(), before);
  EXPECT_EQ(card.digital_outputs(), 0);
}

TEST_F(CardModelTest, FailedAccessesReturnFalseAndHaveNoEffect) {
  card.fail_next_accesses(2);
  EXPECT_FALSE(card.write16(M::kDio, 0x00FF));
  std::uint16_t value = 0x5555;
  card.set_digital_inputs(0x1111);
  EXPECT_FALSE(card.read16(M::kDio, value));
  EXPECT_EQ(card.digital_outputs(), 0);
  EXPECT_TRUE(card.write16(M::kDio, 0x00FF));
  EXPECT_EQ(card.digital_outputs(), 0x00FF);
  // SetUp's control write, the two failures and the success.
  EXPECT_EQ(card.accesses(), 4u);
}

TEST_F(CardModelTest, FrozenConverterKeepsFifoEmptyWithoutProtocolErrors) {
  card.freeze_conversions(true);
  for (int i = 0; i < 10; ++i) {
    trigger();
    for (int j = 0; j < 50; ++j) EXPECT_NE(status() & M::kFe, 0);
  }
  EXPECT_EQ(card.conversions(), 0u);
  EXPECT_EQ(card.error_count(), 0u);
  card.freeze_conversions(false);
  card.set_input_V(0, 2.5);
  EXPECT_EQ(convert_one(), 0xC000);
}

TEST_F(CardModelTest, ConversionLogCountsSinceClear) {
  select(0, 1);
  (void)convert_one();
  card.clear_log();
  (void)convert_one();
  (void)convert_one();
  EXPECT_EQ(card.last_converted_channels(), (std::vector<int>{1, 0}));
  EXPECT_EQ(card.conversions(), 3u);
}

}  // namespace
}  // namespace rig::pci1716::test
