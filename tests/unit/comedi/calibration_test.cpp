// The calibration setting: which converter each analog line gets, and that read()/write() apply
// it, against hand-evaluated polynomials.
#include <gtest/gtest.h>

#include "unit/comedi/device_fixture.hpp"

namespace rig::comedi::testing {
namespace {

using ::testing::HasSubstr;

comedi_polynomial_t linear(double c0, double c1, double origin = 0.0) {
  comedi_polynomial_t p{};
  p.coefficients[0] = c0;
  p.coefficients[1] = c1;
  p.expansion_origin = origin;
  p.order = 1;
  return p;
}

// A hardware-calibrated AI channel 3 on range 0, and AO channel 0 on range 0.
FakeBoard hardcal_board() {
  FakeBoard b = standard_board();
  b.hardcal[{0, 3, 0, COMEDI_TO_PHYSICAL}] = linear(-10.02, 20.04 / 65535.0);
  b.hardcal[{1, 0, 0, COMEDI_FROM_PHYSICAL}] = linear(0.0, 3270.0, -10.0);
  return b;
}

// A soft-calibrated AI subdevice whose calibration file has a quadratic for channel 0 range 0.
FakeBoard softcal_board() {
  FakeBoard b = standard_board();
  b.subdevices[0].flags |= SDF_SOFT_CALIBRATED;
  comedi_polynomial_t q{};
  q.coefficients[0] = 0.5;
  q.coefficients[1] = 3e-4;
  q.coefficients[2] = 1e-9;
  q.expansion_origin = 32767.5;
  q.order = 2;
  b.softcal[{0, 0, 0, COMEDI_TO_PHYSICAL}] = q;
  return b;
}

ComediSettings with(CalibrationMode mode, std::string file = {}) {
  return {"/dev/comedi0", mode, std::move(file)};
}

TEST(ComediCalibration, AutoTakesTheHardcalConverterWhereThereIsOne) {
  Bench b(hardcal_board());
  daq::IoPlan plan;
  plan.analog_inputs = {analog(3), analog(0)};
  plan.analog_outputs = {analog(0)};
  b.start(plan);
  EXPECT_EQ(b.resolved.analog_inputs[0].calibration, daq::Calibration::hardcal);
  EXPECT_EQ(b.resolved.analog_inputs[0].conversion.order, 1u);
  EXPECT_DOUBLE_EQ(b.resolved.analog_inputs[0].conversion.c[0], -10.02);
  EXPECT_EQ(b.resolved.analog_inputs[1].calibration, daq::Calibration::nominal);
  EXPECT_EQ(b.resolved.analog_outputs[0].calibration, daq::Calibration::hardcal);
  EXPECT_TRUE(b.board.parsed_paths.empty());  // not soft-calibrated: no file wanted

  b.board.subdevices[0].values[3] = 1000;
  b.board.subdevices[0].values[0] = 1000;
  daq::InputFrame in;
  ASSERT_EQ(b.device.read(in), StepStatus::ok);
  EXPECT_NEAR(in.value[0], -10.02 + 20.04 * 1000.0 / 65535.0, 1e-12);
  EXPECT_NEAR(in.value[1], -10.0 + 20.0 * 1000.0 / 65535.0, 1e-12);

  daq::OutputFrame out;
  out.value[0] = 1.0;
  ASSERT_EQ(b.device.write(out), StepStatus::ok);
  EXPECT_EQ(b.board.subdevices[1].values[0], 35970u);  // (1 + 10) * 3270
}

TEST(ComediCalibration, AutoTakesSoftcalOnASoftCalibratedSubdevice) {
  Bench b(softcal_board());
  daq::IoPlan plan;
  plan.analog_inputs = {analog(0), analog(1)};
  b.start(plan);
  EXPECT_EQ(b.resolved.analog_inputs[0].calibration, daq::Calibration::softcal);
  // Channel 1 has no entry, and a soft-calibrated subdevice has no hardcal converter.
  EXPECT_EQ(b.resolved.analog_inputs[1].calibration, daq::Calibration::nominal);
  ASSERT_EQ(b.board.parsed_paths.size(), 1u);  // parsed once for both lines
  EXPECT_EQ(b.board.parsed_paths[0], b.board.default_calibration_path);
  EXPECT_EQ(b.board.cleanups, 1);  // released once the polynomials were copied

  b.board.subdevices[0].values[0] = 40000;
  daq::InputFrame in;
  ASSERT_EQ(b.device.read(in), StepStatus::ok);
  const double dx = 40000.0 - 32767.5;
  EXPECT_NEAR(in.value[0], 0.5 + 3e-4 * dx + 1e-9 * dx * dx, 1e-12);
}

TEST(ComediCalibration, AutoFallsBackToNominalWhenTheFileDoesNotParse) {
  FakeBoard board = softcal_board();
  board.calibration_parses = false;
  Bench b(board);
  daq::IoPlan plan;
  plan.analog_inputs = {analog(0)};
  b.start(plan);
  EXPECT_EQ(b.resolved.analog_inputs[0].calibration, daq::Calibration::nominal);
  EXPECT_EQ(b.board.cleanups, 0);
}

TEST(ComediCalibration, ExplicitSoftcalWithoutAFileIsAConfigureError) {
  FakeBoard board = softcal_board();
  board.calibration_parses = false;
  Bench b(board, with(CalibrationMode::softcal));
  daq::IoPlan plan;
  plan.analog_inputs = {analog(0)};
  const std::string e = b.configure_error(plan);
  EXPECT_THAT(e, HasSubstr("analog_inputs[0]: softcal: calibration file " +
                           b.board.default_calibration_path));
}

TEST(ComediCalibration, ExplicitSoftcalWithoutAnEntryNamesTheChannel) {
  Bench b(softcal_board(), with(CalibrationMode::softcal));
  daq::IoPlan plan;
  plan.analog_inputs = {analog(0), analog(2, {-5.0, 5.0})};
  EXPECT_THAT(
      b.configure_error(plan),
      HasSubstr("analog_inputs[1]: softcal: calibration file " + b.board.default_calibration_path +
                " has no entry for subdevice 0 channel 2 range 1"));
}

TEST(ComediCalibration, CalibrationFileSettingReplacesTheDefaultPath) {
  Bench b(softcal_board(), with(CalibrationMode::softcal, "/etc/rigd/board.cal"));
  daq::IoPlan plan;
  plan.analog_inputs = {analog(0)};
  b.start(plan);
  ASSERT_EQ(b.board.parsed_paths.size(), 1u);
  EXPECT_EQ(b.board.parsed_paths[0], "/etc/rigd/board.cal");
  EXPECT_EQ(b.resolved.analog_inputs[0].calibration, daq::Calibration::softcal);
}

TEST(ComediCalibration, ExplicitHardcalWithoutAConverterIsAConfigureError) {
  Bench b(hardcal_board(), with(CalibrationMode::hardcal));
  daq::IoPlan plan;
  plan.analog_inputs = {analog(3), analog(4)};
  EXPECT_THAT(b.configure_error(plan),
              HasSubstr("analog_inputs[1]: hardcal: comedilib has no hardware-calibrated "
                        "converter for subdevice 0 channel 4 range 0"));
}

TEST(ComediCalibration, HardcalOnASoftCalibratedSubdeviceSuggestsSoftcal) {
  Bench b(softcal_board(), with(CalibrationMode::hardcal));
  daq::IoPlan plan;
  plan.analog_inputs = {analog(0)};
  EXPECT_THAT(b.configure_error(plan), HasSubstr("use calibration: softcal"));
}

TEST(ComediCalibration, NoneIgnoresEveryConverter) {
  Bench b(hardcal_board(), with(CalibrationMode::none));
  daq::IoPlan plan;
  plan.analog_inputs = {analog(3)};
  b.start(plan);
  EXPECT_EQ(b.resolved.analog_inputs[0].calibration, daq::Calibration::nominal);
  b.board.subdevices[0].values[3] = 1000;
  daq::InputFrame in;
  ASSERT_EQ(b.device.read(in), StepStatus::ok);
  EXPECT_NEAR(in.value[0], -10.0 + 20.0 * 1000.0 / 65535.0, 1e-12);
}

TEST(ComediCalibration, PolynomialOfTooHighAnOrderIsRefused) {
  FakeBoard board = hardcal_board();
  board.hardcal[{0, 3, 0, COMEDI_TO_PHYSICAL}].order = 4;
  Bench b(board);
  daq::IoPlan plan;
  plan.analog_inputs = {analog(3)};
  EXPECT_THAT(b.configure_error(plan), HasSubstr("polynomial of order 4"));
}

}  // namespace
}  // namespace rig::comedi::testing
