#pragma once
// A ComediDevice on a FakeBoard, and plan-line shorthands, for the comedi tests.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "comedi/comedi_device.hpp"
#include "unit/comedi/fake_comedi.hpp"

namespace rig::comedi::testing {

namespace daq = hal::daq;

inline daq::AnalogLine analog(unsigned channel, daq::Range range = {-10.0, 10.0},
                              daq::Aref aref = daq::Aref::ground, int subdevice = -1,
                              double safe_value = 0.0) {
  daq::AnalogLine a;
  a.subdevice = subdevice;
  a.channel = channel;
  a.range = range;
  a.aref = aref;
  a.safe_value = safe_value;
  return a;
}

inline daq::DigitalLine digital(unsigned channel, int subdevice = -1, bool safe_level = false) {
  return {subdevice, channel, safe_level};
}

// The board lives beside the device so a test can look at it and change it at any time.
struct Bench {
  explicit Bench(FakeBoard b = standard_board(), ComediSettings s = {"/dev/comedi0", {}, {}})
      : board(std::move(b)), device("io0", std::move(s), std::make_unique<FakeComedi>(board)) {}

  // open() then configure(plan); fails the test when either fails.
  void start(const daq::IoPlan& plan) {
    const SetupResult opened = device.open();
    ASSERT_TRUE(opened.ok) << opened.reason;
    const SetupResult configured = device.configure(plan, resolved);
    ASSERT_TRUE(configured.ok) << configured.reason;
  }
  // open() then configure(plan): the configure() error.
  std::string configure_error(const daq::IoPlan& plan) {
    const SetupResult opened = device.open();
    EXPECT_TRUE(opened.ok) << opened.reason;
    const SetupResult configured = device.configure(plan, resolved);
    EXPECT_FALSE(configured.ok);
    return configured.reason;
  }

  FakeBoard board;
  ComediDevice device;
  daq::Resolved resolved;
};

}  // namespace rig::comedi::testing
