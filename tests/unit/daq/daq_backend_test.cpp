// The data-acquisition backend above a fake board: signal mapping and engineering scaling,
// NE 43 and saturation verdicts, the e-stop chain and hydraulics roles, the valve's null
// offset and limits, safe outputs first, and YAML / configure errors that point at the key.
#include "daq/daq_backend.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/allocation_counter.hpp"
#include "unit/daq/fake_device.hpp"

namespace rig::daq {
namespace {

using test::FakeBoard;
using test::FakeDevice;

constexpr const char* kRig = R"(
devices:
  - {name: io, driver: fake}
channels:
  - inputs:
      force: {device: io, channel: 0, range_V: [0, 10],
              scaling: {kind: current_loop, shunt_ohm: 400, lo: -50000, hi: 50000}}
      position: {device: io, channel: 3, range_V: [-10, 10], scaling: {kind: linear, gain: 0.01, offset: 0.001}}
    valve: {device: io, channel: 1, range_V: [-10, 10], null_V: 0.25, min_V: -8, max_V: 9}
station:
  estop: [{device: io, channel: 0, healthy: high}, {device: io, channel: 1, healthy: low}]
  hydraulics_enable: {device: io, channel: 4}
  high_pressure: {device: io, channel: 5, active: low}
  watchdog: {device: io, channel: 6}
)";

struct Rig {
  FakeBoard board;
  FakeBoard second_board;  // the device named "second", if the YAML has one
  FakeDevice* device = nullptr;
  std::vector<config::Error> errors;
  std::unique_ptr<DaqBackend> backend;

  explicit Rig(const std::string& yaml, std::size_t channels = 1) {
    DeviceDrivers drivers{{"fake", [this](std::string name, config::Reader& r) {
                             r.done();
                             if (name == "second") {
                               return std::make_unique<FakeDevice>(name, second_board);
                             }
                             auto d = std::make_unique<FakeDevice>(std::move(name), board);
                             device = d.get();
                             return d;
                           }}};
    auto doc = config::load_text(yaml, "rig.yaml", {});
    backend = std::make_unique<DaqBackend>(read_daq_config(*doc.root, channels, drivers));
    errors = doc.context->errors;
  }
};

std::string joined(const std::vector<config::Error>& errors) {
  std::string s;
  for (const auto& e : errors) s += e.where + " " + e.key + ": " + e.message + "\n";
  return s;
}

// Volts a 4-20 mA transmitter puts across the 400 ohm shunt for `si` on [-50 kN, 50 kN]. (With
// paper 000's 500 ohm on a 0..10 V input, 20 mA is the range's top: a short above 21 mA then
// reads as saturated, not as NE 43 above_range; 400 ohm leaves room to see it.)
constexpr double kShunt_ohm = 400.0;
double loop_V(double si) {
  return (4e-3 + 16e-3 * (si + 50000.0) / 100000.0) * kShunt_ohm;
}

TEST(DaqBackend, SafeValuesAreWrittenRightAfterConfiguringBeforeAnyCycle) {
  Rig rig(kRig);
  ASSERT_TRUE(rig.errors.empty()) << joined(rig.errors);
  rig.board.output_V[1] = 5.0;  // what the D/A held before rigd started
  rig.board.digital_out = 0xFFFF;
  ASSERT_TRUE(rig.backend->open());
  EXPECT_EQ(rig.board.calls, (std::vector<std::string>{"open", "configure", "write_safe"}));
  EXPECT_DOUBLE_EQ(rig.board.output_V[1], 0.25);  // the valve at its null
  EXPECT_FALSE(rig.board.digital_out & (1u << 4)) << "hydraulics enable must be off";
  EXPECT_TRUE(rig.board.digital_out & (1u << 5)) << "active-low high-pressure solenoid off = 1";
  EXPECT_FALSE(rig.board.digital_out & (1u << 6)) << "watchdog output idle";
}

TEST(DaqBackend, InputsAreScaledToSiThroughTheBoardsCalibratedVolts) {
  Rig rig(kRig);
  ASSERT_TRUE(rig.backend->open());
  rig.board.input_V[0] = loop_V(12345.0);
  rig.board.input_V[3] = 2.5;
  Sample s;
  ASSERT_EQ(rig.backend->read(s), StepStatus::ok);
  // One LSB on 0..10 V is 0.153 mV = 0.38 uA of loop current = 2.4 N over the 100 kN span.
  EXPECT_NEAR(s.ch[0].force_N, 12345.0, 2.5);
  EXPECT_TRUE(s.ch[0].valid(Signal::force));
  EXPECT_NEAR(s.ch[0].position_m, 0.01 * 2.5 + 0.001, 0.01 * 20.0 / 65535.0);
  EXPECT_EQ(s.ch[0].fault[static_cast<std::size_t>(Signal::pressure_a)], Fault::missing);
}

TEST(DaqBackend, Ne43BrokenWireAndShortAreReportedPerChannel) {
  Rig rig(kRig);
  ASSERT_TRUE(rig.backend->open());
  Sample s;
  rig.board.input_V[0] = 3.5e-3 * kShunt_ohm;  // 3.5 mA: below NE 43's 3.6 mA
  ASSERT_EQ(rig.backend->read(s), StepStatus::ok);
  EXPECT_EQ(s.ch[0].fault[0], Fault::below_range);
  rig.board.input_V[0] = 21.5e-3 * kShunt_ohm;  // 21.5 mA: above 21 mA
  ASSERT_EQ(rig.backend->read(s), StepStatus::ok);
  EXPECT_EQ(s.ch[0].fault[0], Fault::above_range);
  rig.board.input_V[0] = 3.7e-3 * kShunt_ohm;  // 3.7 mA: under range but no NE 43 failure
  ASSERT_EQ(rig.backend->read(s), StepStatus::ok);
  EXPECT_EQ(s.ch[0].fault[0], Fault::none);
}

TEST(DaqBackend, AdcRangeEndsReadAsSaturated) {
  Rig rig(kRig);
  ASSERT_TRUE(rig.backend->open());
  Sample s;
  rig.board.input_V[3] = 12.0;  // beyond +/-10 V
  ASSERT_EQ(rig.backend->read(s), StepStatus::ok);
  EXPECT_EQ(s.ch[0].fault[1], Fault::saturated);
  rig.board.input_V[3] = -10.5;
  ASSERT_EQ(rig.backend->read(s), StepStatus::ok);
  EXPECT_EQ(s.ch[0].fault[1], Fault::saturated);
  rig.board.input_V[3] = 9.99;
  ASSERT_EQ(rig.backend->read(s), StepStatus::ok);
  EXPECT_EQ(s.ch[0].fault[1], Fault::none);
}

TEST(DaqBackend, EstopChainIsClosedOnlyWhileEveryLineReadsHealthy) {
  Rig rig(kRig);
  ASSERT_TRUE(rig.backend->open());
  Sample s;
  rig.board.digital_in = 0b01;  // line 0 high (healthy), line 1 low (healthy: active low)
  ASSERT_EQ(rig.backend->read(s), StepStatus::ok);
  EXPECT_TRUE(s.inputs.estop_closed);
  rig.board.digital_in = 0b11;
  ASSERT_EQ(rig.backend->read(s), StepStatus::ok);
  EXPECT_FALSE(s.inputs.estop_closed);
  rig.board.digital_in = 0b00;
  ASSERT_EQ(rig.backend->read(s), StepStatus::ok);
  EXPECT_FALSE(s.inputs.estop_closed);
}

TEST(DaqBackend, DigitalProbeShowsEachRolesLevelAndMeaning) {
  Rig rig(kRig);
  ASSERT_TRUE(rig.backend->open());
  rig.board.digital_in = 0b11;  // estop[0] high = healthy, estop[1] high = open (healthy low)
  (void)rig.backend->probe();
  const auto d = rig.backend->probe_digital();
  ASSERT_EQ(d.size(), 5u);
  EXPECT_EQ(d[0].role, "estop[0]");
  EXPECT_TRUE(d[0].level);
  EXPECT_TRUE(d[0].active);
  EXPECT_EQ(d[1].role, "estop[1]");
  EXPECT_FALSE(d[1].active);
  EXPECT_EQ(d[3].role, "high_pressure");
  EXPECT_TRUE(d[3].level) << "active-low and off after open";
  EXPECT_FALSE(d[3].active);
}

TEST(DaqBackend, FailedReadMarksTheDevicesSignalsStaleAndOpensTheChain) {
  Rig rig(kRig);
  ASSERT_TRUE(rig.backend->open());
  rig.board.digital_in = 0b01;
  rig.board.fail_read = true;
  Sample s;
  EXPECT_EQ(rig.backend->read(s), StepStatus::error);
  EXPECT_EQ(s.ch[0].fault[0], Fault::stale);
  EXPECT_EQ(s.ch[0].fault[1], Fault::stale);
  EXPECT_FALSE(s.inputs.estop_closed);
}

TEST(DaqBackend, ValveVoltsAreCommandPlusNullWithinTheLimits) {
  Rig rig(kRig);
  ASSERT_TRUE(rig.backend->open());
  CommandSet c;
  c.ch[0].valve_V = 3.0;
  ASSERT_EQ(rig.backend->write(c), StepStatus::ok);
  EXPECT_DOUBLE_EQ(rig.board.output_V[1], 3.25);
  c.ch[0].valve_V = 9.9;
  ASSERT_EQ(rig.backend->write(c), StepStatus::ok);
  EXPECT_DOUBLE_EQ(rig.board.output_V[1], 9.0);
  c.ch[0].valve_V = -20.0;
  ASSERT_EQ(rig.backend->write(c), StepStatus::ok);
  EXPECT_DOUBLE_EQ(rig.board.output_V[1], -8.0);
  c.ch[0].valve_V = std::nan("");
  EXPECT_EQ(rig.backend->write(c), StepStatus::error);
  EXPECT_DOUBLE_EQ(rig.board.output_V[1], 0.25) << "a non-finite command is written as null";
}

TEST(DaqBackend, HydraulicsAndWatchdogRolesDriveTheirLines) {
  Rig rig(kRig);
  ASSERT_TRUE(rig.backend->open());
  const auto line = [&](unsigned ch) { return ((rig.board.digital_out >> ch) & 1u) != 0; };
  CommandSet c;
  c.station.hydraulics = Hydraulics::low;
  c.station.watchdog_toggle = true;
  ASSERT_EQ(rig.backend->write(c), StepStatus::ok);
  EXPECT_TRUE(line(4));
  EXPECT_TRUE(line(5)) << "active-low solenoid stays off (1) at low pressure";
  EXPECT_TRUE(line(6));
  c.station.hydraulics = Hydraulics::high;
  c.station.watchdog_toggle = false;
  ASSERT_EQ(rig.backend->write(c), StepStatus::ok);
  EXPECT_TRUE(line(4));
  EXPECT_FALSE(line(5));
  EXPECT_FALSE(line(6));
  c.station.hydraulics = Hydraulics::off;
  ASSERT_EQ(rig.backend->write(c), StepStatus::ok);
  EXPECT_FALSE(line(4));
  EXPECT_TRUE(line(5));
}

TEST(DaqBackend, SafeDrivesEveryOutputSafeAfterARunningCommand) {
  Rig rig(kRig);
  ASSERT_TRUE(rig.backend->open());
  CommandSet c;
  c.ch[0].valve_V = 5.0;
  c.station.hydraulics = Hydraulics::high;
  ASSERT_EQ(rig.backend->write(c), StepStatus::ok);
  rig.backend->safe();
  EXPECT_EQ(rig.device->safes_, 1);
  EXPECT_DOUBLE_EQ(rig.board.output_V[1], 0.25);
  EXPECT_FALSE(rig.board.digital_out & (1u << 4));
  EXPECT_TRUE(rig.board.digital_out & (1u << 5));
}

TEST(DaqBackend, ConfigureRefusalIsReportedAtTheLinesYamlKey) {
  Rig rig(kRig);
  rig.board.refuse = "analog_inputs[1]: channel 3 out of range (subdevice 0 has 2 channels)";
  const auto r = rig.backend->open();
  ASSERT_FALSE(r);
  // position is the second analog input; its `channel` key sits on line 8 of kRig (line 1 is the
  // empty one after R"(.
  EXPECT_NE(r.reason.find("rig.yaml:8:"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("channels[0].inputs.position.channel"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("channel 3 out of range"), std::string::npos) << r.reason;
}

TEST(DaqBackend, OpenFailureNamesTheDevice) {
  Rig rig(kRig);
  rig.board.fail_open = true;
  const auto r = rig.backend->open();
  ASSERT_FALSE(r);
  EXPECT_NE(r.reason.find("device 'io'"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("cannot open /dev/fake"), std::string::npos) << r.reason;
}

TEST(DaqBackend, DevicesThatOpenAreDrivenSafeEvenWhenAnotherFails) {
  Rig rig(R"(
devices: [{name: io, driver: fake}, {name: second, driver: fake}]
channels:
  - inputs:
      force: {device: io, channel: 0, scaling: {kind: linear, gain: 1}}
    valve: {device: second, channel: 2, null_V: -0.1}
)");
  ASSERT_TRUE(rig.errors.empty()) << joined(rig.errors);
  rig.board.fail_open = true;
  rig.second_board.output_V[2] = 7.0;  // the valve D/A's last value before rigd started
  const auto r = rig.backend->open();
  EXPECT_FALSE(r);
  EXPECT_DOUBLE_EQ(rig.second_board.output_V[2], -0.1) << "the valve must go to its null";
  rig.backend->close();
  EXPECT_EQ(rig.second_board.calls.back(), "close");
  EXPECT_EQ(rig.board.calls, (std::vector<std::string>{"open"})) << "never configured";
}

TEST(DaqBackend, ReadAndWriteAllocateNothing) {
  Rig rig(kRig);
  ASSERT_TRUE(rig.backend->open());
  Sample s;
  CommandSet c;
  long allocations = 0;
  {
    const rig::testing::CountAllocations counter;
    for (int k = 0; k < 1000; ++k) {
      rig.board.input_V[0] = loop_V(10.0 * k);
      c.ch[0].valve_V = 0.001 * k;
      c.station.watchdog_toggle = (k & 1) != 0;
      (void)rig.backend->read(s);
      (void)rig.backend->write(c);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(rig.device->writes_, 1000);
  EXPECT_EQ(allocations, 0);
}

TEST(DaqConfig, TwoRolesOnOneOutputAreAnError) {
  Rig rig(R"(
devices: [{name: io, driver: fake}]
channels:
  - valve: {device: io, channel: 1}
station:
  hydraulics_enable: {device: io, channel: 4}
  watchdog: {device: io, channel: 4}
)");
  const auto text = joined(rig.errors);
  EXPECT_NE(text.find("station.watchdog.channel drives the same output as"), std::string::npos)
      << text;
}

TEST(DaqConfig, UnknownDeviceAndDriverAreErrorsNamingTheKnownOnes) {
  Rig rig(R"(
devices: [{name: io, driver: nosuch}]
channels:
  - inputs:
      force: {device: io2, channel: 0, scaling: {kind: linear, gain: 1}}
)");
  const auto text = joined(rig.errors);
  EXPECT_NE(text.find("unknown or unavailable driver 'nosuch' (this build has: fake)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("no device named 'io2'"), std::string::npos) << text;
}

TEST(DaqConfig, ValveLimitsMustLieInsideTheOutputRangeAndAroundTheNull) {
  Rig rig(R"(
devices: [{name: io, driver: fake}]
channels:
  - valve: {device: io, channel: 0, range_V: [-5, 5], null_V: 6, min_V: -10, max_V: 10}
)");
  const auto text = joined(rig.errors);
  EXPECT_NE(text.find("must lie within range_V"), std::string::npos) << text;
}

TEST(DaqConfig, ChannelCountMustMatchTheRig) {
  Rig rig(R"(
devices: [{name: io, driver: fake}]
channels: []
)");
  EXPECT_FALSE(rig.errors.empty());
}

}  // namespace
}  // namespace rig::daq
