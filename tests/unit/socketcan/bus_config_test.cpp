#include <gtest/gtest.h>

#include <string>

#include "canopen/in_process_bus.hpp"
#include "rig/config.hpp"
#include "socketcan/socketcan_backend.hpp"
#include "socketcan/socketcan_bus.hpp"

namespace rig::socketcan {
namespace {

TEST(SocketCanBus, OpenFailsWithAReasonThatSaysWhatIsMissing) {
  SocketCanBus bus;
  const auto r = bus.open("rigtest-nocan0");
  if (r) GTEST_SKIP() << "an interface of this name exists";
  // Without AF_CAN the reason names the modules; with AF_CAN but no such interface, the name.
  const bool no_af_can = r.reason.find("no SocketCAN (AF_CAN)") != std::string::npos &&
                         r.reason.find("can-raw") != std::string::npos;
  const bool no_if = r.reason.find("rigtest-nocan0") != std::string::npos;
  EXPECT_TRUE(no_af_can || no_if) << r.reason;
  EXPECT_FALSE(bus.is_open());
  canopen::CanFrame f;
  EXPECT_FALSE(bus.send(f));
  EXPECT_FALSE(bus.receive(f));
}

TEST(SocketCanConfig, ReadsDrivesWithUnitsAndDefaults) {
  auto doc = config::load_text(R"(
interface: vcan0
drives:
  - {node: 3, channel: 1, mode: pv, velocity_unit: counts_per_s, counts_per_rev: 4096,
     position_counts_per_m: 2.0e5, heartbeat_timeout_ms: 50, sync: false}
)",
                               "test.yaml", {});
  ASSERT_TRUE(doc.root);
  const auto c = read_config(*doc.root, 2, 0.002);
  ASSERT_TRUE(doc.context->errors.empty()) << config::report(*doc.context);
  EXPECT_EQ(c.interface, "vcan0");
  ASSERT_EQ(c.drives.size(), 1u);
  const auto& d = c.drives[0];
  EXPECT_EQ(d.drive.node, 3);
  EXPECT_EQ(d.channel, 1u);
  EXPECT_EQ(d.drive.mode, canopen::cia402::Mode::profile_velocity);
  EXPECT_EQ(d.drive.velocity_unit, VelocityUnit::counts_per_s);
  EXPECT_DOUBLE_EQ(d.drive.counts_per_rev, 4096.0);
  EXPECT_DOUBLE_EQ(d.drive.heartbeat_timeout_s, 0.05);
  EXPECT_FALSE(d.drive.sync);
  EXPECT_DOUBLE_EQ(d.drive.period_s, 0.002);
}

TEST(SocketCanConfig, RejectsUnknownKeysMissingChannelsAndDuplicateNodes) {
  auto doc = config::load_text(R"(
drives:
  - {node: 1, channel: 0, speling: 1}
  - {node: 1, channel: 3}
)",
                               "test.yaml", {});
  ASSERT_TRUE(doc.root);
  (void)read_config(*doc.root, 1, 0.001);
  const std::string all = config::report(*doc.context);
  EXPECT_NE(all.find("speling"), std::string::npos) << all;
  EXPECT_NE(all.find("the rig has 1 channel"), std::string::npos) << all;
  EXPECT_NE(all.find("node-ID 1 twice"), std::string::npos) << all;
}

TEST(DriveUnits, CountsPerSecondUseCountsPerRevolution) {
  canopen::InProcessBus bus;
  DriveConfig c;
  c.velocity_unit = VelocityUnit::counts_per_s;
  c.counts_per_rev = 4096;
  DriveMaster m(bus.attach(), c);
  // 2 pi rad/s = 1 rev/s = 4096 counts/s.
  EXPECT_EQ(m.velocity_to_wire(2.0 * 3.14159265358979323846), 4096);
  EXPECT_NEAR(m.velocity_from_wire(2048), 3.14159265358979323846, 1e-12);
  EXPECT_EQ(m.velocity_to_wire(1e300), 2147483647);
}

}  // namespace
}  // namespace rig::socketcan
