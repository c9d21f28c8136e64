#include "canopen/cia402.hpp"

#include <gtest/gtest.h>

#include "canopen/pdo.hpp"
#include "canopen/profile.hpp"

namespace rig::canopen {
namespace {

using cia402::Goal;
using cia402::State;

// Statusword patterns from the profile's state table (x = don't care), with the don't-care bits
// set both ways so that the masks are exercised.
TEST(Cia402, StatuswordDecodesEveryStateWhateverTheDontCareBits) {
  struct Case {
    std::uint16_t value;
    std::uint16_t dont_care;
    State state;
  };
  const Case cases[] = {
      {0x0000, 0xFFB0, State::not_ready_to_switch_on},  // x0xx 0000
      {0x0040, 0xFFB0, State::switch_on_disabled},      // x1xx 0000
      {0x0021, 0xFF90, State::ready_to_switch_on},      // x01x 0001
      {0x0023, 0xFF90, State::switched_on},             // x01x 0011
      {0x0027, 0xFF90, State::operation_enabled},       // x01x 0111
      {0x0007, 0xFF90, State::quick_stop_active},       // x00x 0111
      {0x000F, 0xFFB0, State::fault_reaction_active},   // x0xx 1111
      {0x0008, 0xFFB0, State::fault},                   // x0xx 1000
  };
  for (const Case& c : cases) {
    EXPECT_EQ(cia402::decode_statusword(c.value), c.state) << std::hex << c.value;
    EXPECT_EQ(cia402::decode_statusword(static_cast<std::uint16_t>(c.value | c.dont_care)), c.state)
        << std::hex << c.value;
    EXPECT_EQ(cia402::decode_statusword(cia402::statusword_bits(c.state)), c.state);
  }
  EXPECT_EQ(cia402::decode_statusword(0x0001), State::unknown);  // ready bit without bit 5
}

TEST(Cia402, ControlwordCommandsHaveTheProfileValues) {
  EXPECT_EQ(cia402::cw::kShutdown, 0x06);
  EXPECT_EQ(cia402::cw::kSwitchOn, 0x07);
  EXPECT_EQ(cia402::cw::kEnableOperation, 0x0F);
  EXPECT_EQ(cia402::cw::kDisableVoltage, 0x00);
  EXPECT_EQ(cia402::cw::kQuickStop, 0x02);
  EXPECT_EQ(cia402::cw::kFaultReset, 0x80);
  using cia402::Command;
  EXPECT_EQ(cia402::decode_controlword(0x06), Command::shutdown);
  EXPECT_EQ(cia402::decode_controlword(0x07), Command::switch_on);
  EXPECT_EQ(cia402::decode_controlword(0x0F), Command::enable_operation);
  EXPECT_EQ(cia402::decode_controlword(0x00), Command::disable_voltage);
  EXPECT_EQ(cia402::decode_controlword(0x0D), Command::disable_voltage);  // bit 1 clear
  EXPECT_EQ(cia402::decode_controlword(0x02), Command::quick_stop);
  EXPECT_EQ(cia402::decode_controlword(0x0B), Command::quick_stop);
  EXPECT_EQ(cia402::decode_controlword(0x80), Command::fault_reset);
}

// The master's walk to operation enabled: each state's command is the profile's transition
// out of it (2 shutdown, 3 switch on, 4 enable operation).
TEST(Cia402, MasterControlwordWalksEveryStateTowardsOperationEnabled) {
  const auto cw = [](State s) { return cia402::master_controlword(s, Goal::enabled, false); };
  EXPECT_EQ(cw(State::not_ready_to_switch_on), 0x00);
  EXPECT_EQ(cw(State::switch_on_disabled), 0x06);
  EXPECT_EQ(cw(State::ready_to_switch_on), 0x07);
  EXPECT_EQ(cw(State::switched_on), 0x0F);
  EXPECT_EQ(cw(State::operation_enabled), 0x0F);
  EXPECT_EQ(cw(State::quick_stop_active), 0x00);
  EXPECT_EQ(cw(State::fault_reaction_active), 0x00);
  EXPECT_EQ(cw(State::fault), 0x00);  // no reset unless the operator asks
  EXPECT_EQ(cw(State::unknown), 0x00);
}

TEST(Cia402, FaultResetBitOnlyInFaultAndOnlyOnRequest) {
  for (State s : {State::not_ready_to_switch_on, State::switch_on_disabled,
                  State::ready_to_switch_on, State::switched_on, State::operation_enabled,
                  State::quick_stop_active, State::fault_reaction_active}) {
    EXPECT_EQ(cia402::master_controlword(s, Goal::enabled, true) & 0x80, 0) << int(s);
  }
  EXPECT_EQ(cia402::master_controlword(State::fault, Goal::enabled, true), 0x80);
  EXPECT_EQ(cia402::master_controlword(State::fault, Goal::stopped, true), 0x80);
}

TEST(Cia402, StopGoalQuickStopsAndDisableGoalDropsVoltage) {
  for (State s : {State::switch_on_disabled, State::ready_to_switch_on, State::switched_on,
                  State::operation_enabled, State::quick_stop_active}) {
    EXPECT_EQ(cia402::master_controlword(s, Goal::stopped, false), 0x02) << int(s);
    EXPECT_EQ(cia402::master_controlword(s, Goal::disabled, false), 0x00) << int(s);
  }
}

TEST(Cia402, MappingEntryIsIndexSubBits) {
  EXPECT_EQ(cia402::mapping_entry(0x6040, 0x00, 16), 0x60400010u);
  EXPECT_EQ(cia402::mapping_entry(0x60FF, 0x00, 32), 0x60FF0020u);
  EXPECT_EQ(kRpdo1Map.entries[1].encoded(), 0x60FF0020u);
  const PdoEntry e = PdoEntry::decode(0x606C0120u);
  EXPECT_EQ(e.index, 0x606C);
  EXPECT_EQ(e.sub, 1);
  EXPECT_EQ(e.bits, 32);
}

TEST(Pdo, PackLaysOutControlwordAndVelocityLittleEndian) {
  CanFrame f;
  const std::int32_t velocity = -2;
  const std::uint64_t values[] = {0x000F, static_cast<std::uint32_t>(velocity)};
  pack(kRpdo1Map, values, f);
  EXPECT_EQ(f.len, 6);
  const std::array<std::uint8_t, 8> expected{0x0F, 0x00, 0xFE, 0xFF, 0xFF, 0xFF, 0, 0};
  EXPECT_EQ(f.data, expected);
  std::uint64_t raw = 0;
  ASSERT_TRUE(unpack(kRpdo1Map, f, 1, raw));
  EXPECT_EQ(sign_extend(raw, 32), -2);
  ASSERT_TRUE(unpack(kRpdo1Map, f, 0, raw));
  EXPECT_EQ(raw, 0x0Fu);
}

TEST(Pdo, UnpackRefusesAFrameShorterThanTheMapping) {
  CanFrame f;
  f.len = 4;
  std::uint64_t raw = 0;
  EXPECT_TRUE(unpack(kTpdo1Map, f, 0, raw));
  EXPECT_FALSE(unpack(kTpdo1Map, f, 1, raw));
}

TEST(Pdo, ValidityCountsBytesAgainstEightAndRejectsBitFields) {
  EXPECT_TRUE(kRpdo1Map.valid());
  EXPECT_EQ(kTpdo2Map.bytes(), 4u);
  PdoMap too_long{{{{0x6064, 0, 32}, {0x606C, 0, 32}, {0x6041, 0, 16}}}, 3};
  EXPECT_FALSE(too_long.valid());
  PdoMap bits{{{{0x6041, 0, 3}}}, 1};
  EXPECT_FALSE(bits.valid());
}

}  // namespace
}  // namespace rig::canopen
