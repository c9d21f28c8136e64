// open() error texts, describe(), and the YAML factory.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>

#include "support/as_unprivileged.hpp"
#include "unit/comedi/device_fixture.hpp"

namespace rig::comedi::testing {
namespace {

using ::testing::HasSubstr;

std::string open_error_for(int error) {
  FakeBoard board = standard_board();
  board.open_errno = error;
  Bench b(board);
  const SetupResult r = b.device.open();
  EXPECT_FALSE(r.ok);
  return r.reason;
}

TEST(ComediOpen, MissingDeviceFileAsksForTheModuleOrComediConfig) {
  EXPECT_EQ(open_error_for(ENOENT),
            "/dev/comedi0: no such device file: is the comedi module loaded / the board attached "
            "(comedi_config)?");
}

TEST(ComediOpen, PermissionDeniedSaysHowToFixIt) {
  EXPECT_EQ(open_error_for(EACCES),
            "/dev/comedi0: permission denied: add the rigd user to the device's group (ls -l "
            "/dev/comedi0), see the systemd unit");
}

TEST(ComediOpen, UnattachedMinorSaysNoBoardIsAttached) {
  EXPECT_THAT(open_error_for(ENODEV), HasSubstr("/dev/comedi0: no board attached"));
}

TEST(ComediOpen, OtherErrorsCarryStrerror) {
  const std::string e = open_error_for(EBUSY);
  EXPECT_THAT(e, HasSubstr("/dev/comedi0: cannot open: "));
  EXPECT_THAT(e, HasSubstr(std::strerror(EBUSY)));
}

TEST(ComediOpen, OpeningTwiceKeepsOneHandle) {
  Bench b;
  ASSERT_TRUE(b.device.open().ok);
  ASSERT_TRUE(b.device.open().ok);
  EXPECT_EQ(b.board.opens, 1);
}

TEST(ComediDescribe, ListsEverySubdeviceWithItsKindRangesAndArefs) {
  Bench b;
  ASSERT_TRUE(b.device.open().ok);
  const daq::DeviceInfo info = b.device.describe();
  EXPECT_EQ(info.driver, "fake_driver");
  EXPECT_EQ(info.board, "fake_board");
  EXPECT_EQ(info.location, "/dev/comedi0");
  ASSERT_EQ(info.subdevices.size(), 3u);

  const daq::SubdeviceInfo& ai = info.subdevices[0];
  EXPECT_EQ(ai.kind, daq::SubdeviceKind::analog_input);
  EXPECT_EQ(ai.channels, 8u);
  EXPECT_EQ(ai.maxdata, 65535u);
  ASSERT_EQ(ai.ranges.size(), 3u);
  EXPECT_EQ(ai.ranges[2].min, 0.0);
  EXPECT_EQ(ai.ranges[2].max, 10.0);
  EXPECT_EQ(ai.ranges[2].unit, daq::RangeUnit::volt);
  EXPECT_EQ(ai.arefs, daq::aref_bit(daq::Aref::ground) | daq::aref_bit(daq::Aref::differential));

  const daq::SubdeviceInfo& ao = info.subdevices[1];
  EXPECT_EQ(ao.index, 1u);
  EXPECT_EQ(ao.kind, daq::SubdeviceKind::analog_output);
  ASSERT_EQ(ao.ranges.size(), 2u);
  EXPECT_EQ(ao.ranges[1].unit, daq::RangeUnit::milliampere);
  EXPECT_EQ(ao.arefs, daq::aref_bit(daq::Aref::ground));

  const daq::SubdeviceInfo& dio = info.subdevices[2];
  EXPECT_EQ(dio.kind, daq::SubdeviceKind::digital_io);
  EXPECT_EQ(dio.channels, 16u);
  EXPECT_TRUE(dio.ranges.empty());
}

TEST(ComediDescribe, MapsEveryComediSubdeviceType) {
  FakeBoard board;
  for (int type : {COMEDI_SUBD_DI, COMEDI_SUBD_DO, COMEDI_SUBD_COUNTER, COMEDI_SUBD_CALIB}) {
    FakeSubdevice s;
    s.type = type;
    s.channels = 4;
    s.flags = SDF_COMMON | SDF_OTHER;
    board.subdevices.push_back(s);
  }
  Bench b(board);
  ASSERT_TRUE(b.device.open().ok);
  const daq::DeviceInfo info = b.device.describe();
  ASSERT_EQ(info.subdevices.size(), 4u);
  EXPECT_EQ(info.subdevices[0].kind, daq::SubdeviceKind::digital_input);
  EXPECT_EQ(info.subdevices[1].kind, daq::SubdeviceKind::digital_output);
  EXPECT_EQ(info.subdevices[2].kind, daq::SubdeviceKind::other);
  EXPECT_EQ(info.subdevices[3].kind, daq::SubdeviceKind::other);
  EXPECT_EQ(info.subdevices[0].arefs,
            daq::aref_bit(daq::Aref::common) | daq::aref_bit(daq::Aref::other));
}

TEST(ComediDescribe, BeforeOpenGivesOnlyTheLocation) {
  Bench b;
  const daq::DeviceInfo info = b.device.describe();
  EXPECT_EQ(info.location, "/dev/comedi0");
  EXPECT_TRUE(info.subdevices.empty());
}

// The factory as hal/daq calls it: `name` and `driver` already read from the same map.
std::unique_ptr<daq::Device> from_yaml(const std::string& yaml, config::Document& doc) {
  doc = config::load_text(yaml, "test.yaml", {});
  (void)doc.root->text("name");
  (void)doc.root->text("driver");
  return make_comedi_device("io0", *doc.root);
}

TEST(ComediFactory, ReadsFileAndCalibration) {
  config::Document doc;
  auto device = from_yaml(
      "name: io0\ndriver: comedi\nfile: /dev/comedi3\ncalibration: softcal\n"
      "calibration_file: /etc/rigd/cal\n",
      doc);
  ASSERT_TRUE(doc.context->errors.empty()) << config::report(*doc.context);
  const auto& s = dynamic_cast<ComediDevice&>(*device).settings();
  EXPECT_EQ(s.file, "/dev/comedi3");
  EXPECT_EQ(s.calibration, CalibrationMode::softcal);
  EXPECT_EQ(s.calibration_file, "/etc/rigd/cal");
  EXPECT_EQ(device->name(), "io0");
}

TEST(ComediFactory, CalibrationDefaultsToAuto) {
  config::Document doc;
  auto device = from_yaml("name: io0\ndriver: comedi\nfile: /dev/comedi0\n", doc);
  ASSERT_TRUE(doc.context->errors.empty()) << config::report(*doc.context);
  const auto& s = dynamic_cast<ComediDevice&>(*device).settings();
  EXPECT_EQ(s.calibration, CalibrationMode::automatic);
  EXPECT_TRUE(s.calibration_file.empty());
}

TEST(ComediFactory, ReportsMissingFileBadChoiceAndUnknownKeys) {
  config::Document doc;
  (void)from_yaml("name: io0\ndriver: comedi\ncalibration: sometimes\nfiel: /dev/comedi0\n", doc);
  const std::string report = config::report(*doc.context);
  EXPECT_THAT(report, HasSubstr("file"));
  EXPECT_THAT(report, HasSubstr("calibration"));
  EXPECT_THAT(report, HasSubstr("fiel"));
  EXPECT_GE(doc.context->errors.size(), 3u);
}

TEST(ComediFactory, CalibrationFileWithoutSoftcalIsAnError) {
  config::Document doc;
  (void)from_yaml(
      "name: io0\ndriver: comedi\nfile: /dev/comedi0\ncalibration: none\n"
      "calibration_file: /x\n",
      doc);
  ASSERT_EQ(doc.context->errors.size(), 1u);
  EXPECT_EQ(doc.context->errors[0].key, "calibration_file");
}

}  // namespace
}  // namespace rig::comedi::testing

// The same error paths through the real libcomedi (this host has no comedi module, so any
// /dev/comediN is missing; the VM tests cover a real board).
namespace rig::comedi::testing {
namespace {

std::string real_open_error(const std::string& file) {
  ComediDevice device("io0", {file, {}, {}}, std::make_unique<LibComedi>());
  const SetupResult r = device.open();
  EXPECT_FALSE(r.ok) << file;
  return r.reason;
}

TEST(LibComediOpen, MissingFileIsReportedAsNoSuchDeviceFile) {
  EXPECT_THAT(real_open_error("/nonexistent/comedi0"),
              HasSubstr("/nonexistent/comedi0: no such device file"));
}

TEST(LibComediOpen, NonComediFileIsReportedAsSuch) {
  EXPECT_EQ(real_open_error("/dev/null"), "/dev/null: not a comedi device file");
}

TEST(LibComediOpen, UnreadableFileIsPermissionDenied) {
  const std::string path = ::testing::TempDir() + "rigd_comedi_no_access";
  { std::ofstream(path) << ""; }
  ::chmod(path.c_str(), 0);
  // As root (CI) the open runs in a child that dropped to nobody: root opens any file.
  EXPECT_THAT(rig::testing::as_unprivileged([&] { return real_open_error(path); }),
              HasSubstr(path + ": permission denied"));
  std::remove(path.c_str());
}

}  // namespace
}  // namespace rig::comedi::testing
