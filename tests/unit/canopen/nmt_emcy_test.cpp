#include <gtest/gtest.h>

#include <string>

#include "canopen/cob_id.hpp"
#include "canopen/emcy.hpp"
#include "canopen/nmt.hpp"

namespace rig::canopen {
namespace {

TEST(CobId, PredefinedConnectionSetForNodeFive) {
  EXPECT_EQ(emcy_id(5), 0x085u);
  EXPECT_EQ(tpdo_id(1, 5), 0x185u);
  EXPECT_EQ(tpdo_id(2, 5), 0x285u);
  EXPECT_EQ(tpdo_id(4, 5), 0x485u);
  EXPECT_EQ(rpdo_id(1, 5), 0x205u);
  EXPECT_EQ(rpdo_id(4, 5), 0x505u);
  EXPECT_EQ(sdo_tx_id(5), 0x585u);
  EXPECT_EQ(sdo_rx_id(5), 0x605u);
  EXPECT_EQ(heartbeat_id(5), 0x705u);
}

TEST(CobId, ClassifyInvertsTheIdentifiers) {
  for (unsigned pdo = 1; pdo <= 4; ++pdo) {
    const CobInfo t = classify(tpdo_id(pdo, 42));
    EXPECT_EQ(t.function, Function::tpdo);
    EXPECT_EQ(t.node, 42);
    EXPECT_EQ(t.pdo, pdo);
    const CobInfo r = classify(rpdo_id(pdo, 42));
    EXPECT_EQ(r.function, Function::rpdo);
    EXPECT_EQ(r.pdo, pdo);
  }
  EXPECT_EQ(classify(0x080).function, Function::sync);
  EXPECT_EQ(classify(0x081).function, Function::emcy);
  EXPECT_EQ(classify(0x000).function, Function::nmt);
  EXPECT_EQ(classify(0x77F).function, Function::heartbeat);
  EXPECT_EQ(classify(0x77F).node, 127);
  EXPECT_EQ(classify(0x700).function, Function::unknown);  // node 0 has no heartbeat
}

TEST(Nmt, CommandFramesAreTwoBytesOnCobZero) {
  const CanFrame f = encode_nmt(NmtCommand::reset_communication, 3);
  EXPECT_EQ(f.id, 0u);
  EXPECT_EQ(f.len, 2);
  EXPECT_EQ(f.data[0], 0x82);
  EXPECT_EQ(f.data[1], 3);
  EXPECT_EQ(encode_nmt(NmtCommand::start, 0).data[0], 0x01);
  EXPECT_EQ(encode_nmt(NmtCommand::stop, 0).data[0], 0x02);
  EXPECT_EQ(encode_nmt(NmtCommand::enter_pre_operational, 0).data[0], 0x80);
  EXPECT_EQ(encode_nmt(NmtCommand::reset_node, 0).data[0], 0x81);
  const auto m = decode_nmt(f);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->command, NmtCommand::reset_communication);
  EXPECT_EQ(m->node, 3);
  CanFrame bad = f;
  bad.data[0] = 0x55;
  EXPECT_FALSE(decode_nmt(bad));
}

TEST(Nmt, HeartbeatDecodesEveryStateAndIgnoresTheToggleBit) {
  const std::pair<std::uint8_t, NmtState> cases[] = {{0x00, NmtState::boot_up},
                                                     {0x04, NmtState::stopped},
                                                     {0x05, NmtState::operational},
                                                     {0x7F, NmtState::pre_operational}};
  for (const auto& [byte, state] : cases) {
    CanFrame f;
    f.id = 0x701;
    f.len = 1;
    f.data[0] = byte;
    auto hb = decode_heartbeat(f);
    ASSERT_TRUE(hb) << int(byte);
    EXPECT_EQ(hb->state, state);
    EXPECT_EQ(hb->node, 1);
    f.data[0] = static_cast<std::uint8_t>(byte | 0x80);
    hb = decode_heartbeat(f);
    ASSERT_TRUE(hb);
    EXPECT_EQ(hb->state, state);
  }
  CanFrame odd = encode_heartbeat(1, NmtState::operational);
  odd.data[0] = 0x33;
  EXPECT_FALSE(decode_heartbeat(odd));
  EXPECT_EQ(std::string(nmt_state_name(NmtState::pre_operational)), "pre-operational");
}

TEST(Nmt, SyncIsAnEmptyFrameOn0x80) {
  const CanFrame s = encode_sync();
  EXPECT_EQ(s.id, 0x80u);
  EXPECT_EQ(s.len, 0);
  EXPECT_TRUE(is_sync(s));
  EXPECT_FALSE(is_sync(encode_heartbeat(1, NmtState::operational)));
}

TEST(Emcy, DecodesCodeRegisterAndManufacturerBytes) {
  CanFrame f;
  f.id = 0x087;
  f.len = 8;
  const std::uint8_t raw[8] = {0x10, 0x23, 0x03, 0xA1, 0xA2, 0xA3, 0xA4, 0xA5};
  for (int i = 0; i < 8; ++i) f.data[static_cast<std::size_t>(i)] = raw[i];
  const auto e = decode_emcy(f);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->node, 7);
  EXPECT_EQ(e->error_code, 0x2310);
  EXPECT_EQ(e->error_register, error_register::kGeneric | error_register::kCurrent);
  EXPECT_EQ(e->manufacturer[0], 0xA1);
  EXPECT_EQ(e->manufacturer[4], 0xA5);
  EXPECT_FALSE(e->is_reset());
  EXPECT_EQ(encode_emcy(*e).data, f.data);
  EXPECT_EQ(encode_emcy(*e).id, f.id);
}

TEST(Emcy, SyncAndShortFramesAreNotEmergencies) {
  CanFrame sync = encode_sync();
  sync.len = 8;
  EXPECT_FALSE(decode_emcy(sync));
  CanFrame short_frame;
  short_frame.id = 0x081;
  short_frame.len = 2;
  EXPECT_FALSE(decode_emcy(short_frame));
}

TEST(Emcy, TextNamesCommonDriveCodesAndFallsBackToTheClass) {
  EXPECT_EQ(std::string(emcy_text(0x2310)), "continuous over-current");
  EXPECT_EQ(std::string(emcy_text(0x3210)), "DC link over-voltage");
  EXPECT_EQ(std::string(emcy_text(0x8611)), "following error");
  EXPECT_EQ(std::string(emcy_text(0x8130)), "life guard or heartbeat error");
  EXPECT_EQ(std::string(emcy_text(0x0000)), "error reset or no error");
  EXPECT_EQ(std::string(emcy_text(0x4399)), "temperature");
  EXPECT_EQ(std::string(emcy_text(0xFF42)), "device specific");
}

}  // namespace
}  // namespace rig::canopen
