// DaqBackend::fault_detail(): which device failed and how often, and which channel's valve
// command was not finite, counted since open().
#include <gtest/gtest.h>

#include <limits>

#include "daq/daq_backend.hpp"
#include "unit/daq/fake_device.hpp"

namespace rig::daq {
namespace {

constexpr const char* kRig = R"(
devices:
  - {name: io, driver: fake}
channels:
  - inputs:
      force: {device: io, channel: 0, range_V: [-10, 10], scaling: {kind: linear, gain: 1000}}
    valve: {device: io, channel: 1, range_V: [-10, 10]}
)";

struct Rig {
  test::FakeBoard board;
  std::unique_ptr<DaqBackend> backend;
  Rig() {
    DeviceDrivers drivers{{"fake", [this](std::string name, config::Reader& r) {
                             r.done();
                             return std::make_unique<test::FakeDevice>(std::move(name), board);
                           }}};
    auto doc = config::load_text(kRig, "rig.yaml", {});
    backend = std::make_unique<DaqBackend>(read_daq_config(*doc.root, 1, drivers));
    EXPECT_TRUE(doc.context->errors.empty());
  }
};

TEST(DaqFaultDetail, NamesTheDeviceAndCountsItsFailedReadsAmongAll) {
  Rig rig;
  ASSERT_TRUE(rig.backend->open());
  Sample s;
  for (int i = 0; i < 10; ++i) ASSERT_EQ(rig.backend->read(s), StepStatus::ok);
  EXPECT_EQ(rig.backend->fault_detail(), "");
  rig.board.fail_read = true;
  for (int i = 0; i < 3; ++i) ASSERT_EQ(rig.backend->read(s), StepStatus::error);
  EXPECT_EQ(rig.backend->fault_detail(), "device io (fake): 3 of 13 reads failed");
  // A new open() starts the count afresh.
  rig.backend->close();
  rig.board.fail_read = false;
  ASSERT_TRUE(rig.backend->open());
  EXPECT_EQ(rig.backend->fault_detail(), "");
}

TEST(DaqFaultDetail, NamesTheChannelOfANonFiniteValveCommand) {
  Rig rig;
  ASSERT_TRUE(rig.backend->open());
  CommandSet c;
  ASSERT_EQ(rig.backend->write(c), StepStatus::ok);
  c.ch[0].valve_V = std::numeric_limits<double>::quiet_NaN();
  ASSERT_EQ(rig.backend->write(c), StepStatus::error);
  EXPECT_EQ(rig.backend->fault_detail(),
            "channel 0: 1 non-finite valve command(s), written at null");
}

}  // namespace
}  // namespace rig::daq
