#include "rig/hal/scaling.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rig/config.hpp"

namespace rig::hal {
namespace {

// PCI-1716 on 0..10 V with a 500 ohm shunt: 4-20 mA -> 2-10 V (paper 000).
Converter unipolar16() {
  return {0.0, 10.0, 65535};
}
InputScaling loop(double lo, double hi) {
  InputScaling s;
  s.kind = InputScaling::Kind::current_loop;
  s.lo_si = lo;
  s.hi_si = hi;
  return s;
}

TEST(Converter, QuantisationStepIsRangeOverTwoToTheBits) {
  const Converter dac{-10.0, 10.0, 65535};
  const double lsb = 20.0 / 65536.0;
  EXPECT_NEAR(counts_to_volts(1, dac) - counts_to_volts(0, dac), lsb, 1e-15);
  EXPECT_EQ(volts_to_counts(0.0, dac), 32768u);
  EXPECT_DOUBLE_EQ(counts_to_volts(32768, dac), 0.0);
  // A value just under half an LSB above a count rounds down, just over rounds up.
  EXPECT_EQ(volts_to_counts(0.49 * lsb, dac), 32768u);
  EXPECT_EQ(volts_to_counts(0.51 * lsb, dac), 32769u);
}

TEST(Converter, ClampsOutOfRangeVoltsToTheEnds) {
  const Converter dac{-10.0, 10.0, 65535};
  EXPECT_EQ(volts_to_counts(-50.0, dac), 0u);
  EXPECT_EQ(volts_to_counts(12.0, dac), 65535u);
  EXPECT_EQ(volts_to_counts(10.0, dac), 65535u);
}

TEST(Converter, VoltsRoundTripWithinHalfAnLsb) {
  const Converter c{-10.0, 10.0, 4095};  // 12 bits
  const double lsb = 20.0 / 4096.0;
  for (double v = -9.99; v < 9.99; v += 0.0137) {
    EXPECT_LE(std::abs(counts_to_volts(volts_to_counts(v, c), c) - v), 0.5 * lsb + 1e-12) << v;
  }
}

TEST(Scaling, CurrentLoopMapsFourAndTwentyMilliampToLoAndHi) {
  const auto s = loop(-50000.0, 50000.0);
  const auto adc = unipolar16();
  // 4 mA * 500 ohm = 2 V = count 13107.2 -> 13107; 12 mA = 6 V is mid-span = 0 N.
  const auto at4 = to_si(volts_to_counts(2.0, adc), adc, s);
  const auto at12 = to_si(volts_to_counts(6.0, adc), adc, s);
  const double lsb_si = 100000.0 / 16e-3 * (10.0 / 65536.0) / 500.0;  // N per count
  EXPECT_NEAR(at4.si, -50000.0, lsb_si);
  EXPECT_NEAR(at12.si, 0.0, lsb_si);
  EXPECT_EQ(at4.fault, Fault::none);
  EXPECT_EQ(at12.fault, Fault::none);
}

TEST(Scaling, CurrentLoopRoundTripIsWithinOneQuantisationStep) {
  const auto s = loop(0.0, 25.0e6);  // pressure transmitter 0..250 bar
  const auto adc = unipolar16();
  const double lsb_si = 25.0e6 / 16e-3 * (10.0 / 65536.0) / 500.0;
  for (double p = 0.0; p < 24.9e6; p += 123457.0) {
    const auto r = to_si(to_counts(p, adc, s), adc, s);
    EXPECT_LE(std::abs(r.si - p), 0.5 * lsb_si + 1e-6) << p;
    EXPECT_EQ(r.fault, Fault::none) << p;
  }
}

TEST(Scaling, LinearRoundTripIsWithinHalfAStep) {
  InputScaling s;
  s.gain = 0.01;  // 10 mm/V position transducer
  s.offset = -0.002;
  const Converter adc{-10.0, 10.0, 65535};
  const double lsb_si = 0.01 * 20.0 / 65536.0;
  for (double x = -0.09; x < 0.09; x += 0.00173) {
    const auto r = to_si(to_counts(x, adc, s), adc, s);
    EXPECT_LE(std::abs(r.si - x), 0.5 * lsb_si + 1e-15) << x;
    EXPECT_EQ(r.fault, Fault::none);
  }
}

TEST(Scaling, Ne43FlagsBrokenWireBelowThreePointSixMilliamp) {
  const auto s = loop(0.0, 1.0);
  const Converter adc{-10.0, 10.0, 65535};  // bipolar range sees both NE 43 ends
  // 3.59 mA and 3.61 mA through 500 ohm
  EXPECT_EQ(to_si(volts_to_counts(3.59e-3 * 500.0, adc), adc, s).fault, Fault::below_range);
  EXPECT_EQ(to_si(volts_to_counts(3.61e-3 * 500.0, adc), adc, s).fault, Fault::none);
  EXPECT_EQ(to_si(volts_to_counts(0.0, adc), adc, s).fault, Fault::below_range);
}

TEST(Scaling, Ne43FlagsShortAboveTwentyOneMilliamp) {
  auto s = loop(0.0, 1.0);
  s.shunt_ohm = 250.0;  // 21 mA = 5.25 V, inside the +/-10 V range
  const Converter adc{-10.0, 10.0, 65535};
  EXPECT_EQ(to_si(volts_to_counts(21.01e-3 * 250.0, adc), adc, s).fault, Fault::above_range);
  EXPECT_EQ(to_si(volts_to_counts(20.99e-3 * 250.0, adc), adc, s).fault, Fault::none);
}

TEST(Scaling, ConverterEndsReadAsSaturated) {
  InputScaling s;  // linear, gain 1
  const Converter adc{-10.0, 10.0, 65535};
  EXPECT_EQ(to_si(0, adc, s).fault, Fault::saturated);
  EXPECT_EQ(to_si(65535, adc, s).fault, Fault::saturated);
  EXPECT_EQ(to_si(1, adc, s).fault, Fault::none);
  EXPECT_EQ(to_si(65534, adc, s).fault, Fault::none);
  EXPECT_EQ(to_si(to_counts(25.0, adc, s), adc, s).fault, Fault::saturated);
}

TEST(ScalingConfig, ReadsCurrentLoopWithDefaultShunt) {
  auto doc = config::load_text("{kind: current_loop, lo: -100, hi: 300}", "t.yaml", {});
  const auto s = read_input_scaling(*doc.root);
  ASSERT_TRUE(doc.context->errors.empty()) << config::report(*doc.context);
  EXPECT_EQ(s.kind, InputScaling::Kind::current_loop);
  EXPECT_EQ(s.shunt_ohm, 500.0);
  EXPECT_EQ(s.lo_si, -100.0);
  EXPECT_EQ(s.hi_si, 300.0);
}

TEST(ScalingConfig, RejectsKeysOfTheOtherKindAndEqualEnds) {
  auto doc = config::load_text("{kind: current_loop, lo: 1, hi: 1, gain: 2}", "t.yaml", {});
  read_input_scaling(*doc.root);
  const auto text = config::report(*doc.context);
  EXPECT_NE(text.find("gain"), std::string::npos) << text;
  EXPECT_NE(text.find("hi"), std::string::npos) << text;
}

TEST(ScalingConfig, ConverterBitsGiveMaxCount) {
  auto doc = config::load_text("{min_V: 0, max_V: 10, bits: 12}", "t.yaml", {});
  const auto c = read_converter(*doc.root, Converter{});
  ASSERT_TRUE(doc.context->errors.empty()) << config::report(*doc.context);
  EXPECT_EQ(c.max_count, 4095u);
  EXPECT_EQ(c.min_V, 0.0);
  auto doc2 = config::load_text("{}", "t.yaml", {});
  const auto d = read_converter(*doc2.root, Converter{-5.0, 5.0, 1023});
  EXPECT_EQ(d.max_count, 1023u);
  EXPECT_EQ(d.min_V, -5.0);
  auto doc3 = config::load_text("{min_V: 5, max_V: 0}", "t.yaml", {});
  read_converter(*doc3.root, Converter{});
  EXPECT_FALSE(doc3.context->errors.empty());
}

}  // namespace
}  // namespace rig::hal
