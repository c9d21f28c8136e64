// rig::comedi::ComediDevice against the real comedi_test kernel driver, inside the VM
// (vm.comedi_backend; tests/vm/README.md). Outside the VM (RIG_VM_GUEST unset) every test skips.
//
// comedi_test on /dev/comedi4 loops AO channel n back to AI channel n in counts (found by
// comedi_probe, vm.comedi_test_smoke), so the expected inputs below are hand computations from
// the outputs written: counts = (v - min) / (max - min) * 65535 for a 16-bit converter.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include "comedi/comedi_api.hpp"
#include "comedi/comedi_device.hpp"
#include "rig/hal/daq.hpp"

namespace {

namespace daq = rig::hal::daq;
using rig::comedi::CalibrationMode;
using rig::comedi::ComediDevice;
using rig::comedi::ComediSettings;
using rig::comedi::LibComedi;

constexpr const char* kBoard = "/dev/comedi4";  // comedi_test, auto-configured
constexpr double kMaxdata = 65535.0;

// The real libcomedi, counting the per-cycle batches the device issues.
class CountingComedi final : public rig::comedi::ComediApi {
 public:
  int insnlists = 0;      // comedi_do_insnlist calls
  int raw_insnlists = 0;  // raw_insnlist calls (safe())
  unsigned last_list_size = 0;

  comedi_t* comedi_open(const char* file) override { return real_.comedi_open(file); }
  int comedi_close(comedi_t* dev) override { return real_.comedi_close(dev); }
  int comedi_errno() override { return real_.comedi_errno(); }
  const char* comedi_strerror(int error) override { return real_.comedi_strerror(error); }
  int comedi_fileno(comedi_t* dev) override { return real_.comedi_fileno(dev); }
  const char* comedi_get_driver_name(comedi_t* dev) override {
    return real_.comedi_get_driver_name(dev);
  }
  const char* comedi_get_board_name(comedi_t* dev) override {
    return real_.comedi_get_board_name(dev);
  }
  int comedi_get_n_subdevices(comedi_t* dev) override { return real_.comedi_get_n_subdevices(dev); }
  int comedi_get_subdevice_type(comedi_t* dev, unsigned s) override {
    return real_.comedi_get_subdevice_type(dev, s);
  }
  int comedi_find_subdevice_by_type(comedi_t* dev, int type, unsigned start) override {
    return real_.comedi_find_subdevice_by_type(dev, type, start);
  }
  int comedi_get_subdevice_flags(comedi_t* dev, unsigned s) override {
    return real_.comedi_get_subdevice_flags(dev, s);
  }
  int comedi_get_n_channels(comedi_t* dev, unsigned s) override {
    return real_.comedi_get_n_channels(dev, s);
  }
  lsampl_t comedi_get_maxdata(comedi_t* dev, unsigned s, unsigned c) override {
    return real_.comedi_get_maxdata(dev, s, c);
  }
  int comedi_get_n_ranges(comedi_t* dev, unsigned s, unsigned c) override {
    return real_.comedi_get_n_ranges(dev, s, c);
  }
  comedi_range* comedi_get_range(comedi_t* dev, unsigned s, unsigned c, unsigned r) override {
    return real_.comedi_get_range(dev, s, c, r);
  }
  int comedi_dio_config(comedi_t* dev, unsigned s, unsigned c, unsigned d) override {
    return real_.comedi_dio_config(dev, s, c, d);
  }
  std::string comedi_get_default_calibration_path(comedi_t* dev) override {
    return real_.comedi_get_default_calibration_path(dev);
  }
  comedi_calibration_t* comedi_parse_calibration_file(const char* path) override {
    return real_.comedi_parse_calibration_file(path);
  }
  void comedi_cleanup_calibration(comedi_calibration_t* c) override {
    real_.comedi_cleanup_calibration(c);
  }
  int comedi_get_softcal_converter(unsigned s, unsigned c, unsigned r,
                                   comedi_conversion_direction d, const comedi_calibration_t* cal,
                                   comedi_polynomial_t* p) override {
    return real_.comedi_get_softcal_converter(s, c, r, d, cal, p);
  }
  int comedi_get_hardcal_converter(comedi_t* dev, unsigned s, unsigned c, unsigned r,
                                   comedi_conversion_direction d, comedi_polynomial_t* p) override {
    return real_.comedi_get_hardcal_converter(dev, s, c, r, d, p);
  }
  int comedi_do_insnlist(comedi_t* dev, comedi_insnlist* list) noexcept override {
    ++insnlists;
    last_list_size = list->n_insns;
    return real_.comedi_do_insnlist(dev, list);
  }
  int raw_insnlist(int fd, comedi_insnlist* list) noexcept override {
    ++raw_insnlists;
    return real_.raw_insnlist(fd, list);
  }

 private:
  LibComedi real_;
};

class ComediDeviceInVm : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::getenv("RIG_VM_GUEST") == nullptr) {
      GTEST_SKIP() << "needs the comedi_test kernel driver: runs inside the VM "
                      "(ctest -R vm.comedi_backend, scripts/vm/run.sh)";
    }
  }

  // A device on comedi_test whose API calls `api` counts.
  std::unique_ptr<ComediDevice> device(CalibrationMode mode, const char* file = kBoard) {
    auto counting = std::make_unique<CountingComedi>();
    api_ = counting.get();
    return std::make_unique<ComediDevice>("board", ComediSettings{file, mode, {}},
                                          std::move(counting));
  }

  // AO 0..2 on [-10, 10] V; AI 0 and 1 on [-10, 10] V, AI 2 on [-5, 5] V.
  static daq::IoPlan loopback_plan() {
    daq::IoPlan plan;
    for (unsigned ch = 0; ch < 3; ++ch) {
      daq::AnalogLine out;
      out.channel = ch;
      out.safe_value = 0.0;
      plan.analog_outputs.push_back(out);
      daq::AnalogLine in;
      in.channel = ch;
      if (ch == 2) in.range = daq::Range{-5.0, 5.0, daq::RangeUnit::volt};
      plan.analog_inputs.push_back(in);
    }
    return plan;
  }

  CountingComedi* api_ = nullptr;
};

// The volts of `counts` on a 16-bit converter spanning [min, max].
double volts(double counts, double min, double max) {
  return min + (max - min) * counts / kMaxdata;
}

TEST_F(ComediDeviceInVm, ReadsInputsThroughTheHardwareCalibrationComediTestOffers) {
  auto dev = device(CalibrationMode::automatic);
  ASSERT_TRUE(dev->open()) << "open failed";
  daq::Resolved resolved;
  const auto configured = dev->configure(loopback_plan(), resolved);
  ASSERT_TRUE(configured.ok) << configured.reason;
  ASSERT_TRUE(dev->write_safe().ok);
  ASSERT_EQ(resolved.analog_inputs.size(), 3u);

  // comedi_test is not soft-calibrated (SDF_SOFT_CALIBRATED clear), so `auto` falls to hardcal,
  // which comedilib answers with the range's linear converter.
  for (std::size_t i = 0; i < resolved.analog_inputs.size(); ++i) {
    const auto& line = resolved.analog_inputs[i];
    EXPECT_EQ(line.calibration, daq::Calibration::hardcal) << "analog_inputs[" << i << "]";
    EXPECT_EQ(line.maxdata, 65535u);
    const double span = i == 2 ? 10.0 : 20.0;
    EXPECT_NEAR(daq::evaluate(line.conversion, 0.0), -span / 2, 1e-9);
    EXPECT_NEAR(daq::evaluate(line.conversion, kMaxdata), span / 2, 1e-9);
  }

  daq::OutputFrame out;
  out.value[0] = 2.5;
  out.value[1] = -7.0;
  out.value[2] = -1.25;
  ASSERT_EQ(dev->write(out), rig::StepStatus::ok);
  daq::InputFrame in;
  ASSERT_EQ(dev->read(in), rig::StepStatus::ok);

  // AO rounds to the nearest count; the AI reads those counts back. Same range: the volts come
  // back within half a count (20 V / 65535 / 2). AI 2 spans half the volts, so it reads v / 2.
  const double half_count = 20.0 / kMaxdata / 2;
  EXPECT_NEAR(in.value[0], 2.5, half_count + 1e-12);
  EXPECT_NEAR(in.value[1], -7.0, half_count + 1e-12);
  EXPECT_NEAR(in.value[2], -1.25 / 2, half_count / 2 + 1e-12);
  for (std::size_t i = 0; i < 3; ++i) {
    const double span = i == 2 ? 10.0 : 20.0;
    EXPECT_NEAR(in.value[i], volts(in.counts[i], -span / 2, span / 2), 1e-9)
        << "value and counts disagree on analog_inputs[" << i << "]";
  }
}

TEST_F(ComediDeviceInVm, CalibrationNoneUsesTheNominalConverter) {
  auto dev = device(CalibrationMode::none);
  ASSERT_TRUE(dev->open());
  daq::Resolved resolved;
  ASSERT_TRUE(dev->configure(loopback_plan(), resolved).ok);
  for (const auto& line : resolved.analog_inputs) {
    EXPECT_EQ(line.calibration, daq::Calibration::nominal);
  }
}

TEST_F(ComediDeviceInVm, WritesOutputCountsThatReadBackExactly) {
  auto dev = device(CalibrationMode::automatic);
  ASSERT_TRUE(dev->open());
  daq::Resolved resolved;
  ASSERT_TRUE(dev->configure(loopback_plan(), resolved).ok);
  ASSERT_TRUE(dev->write_safe().ok);

  // Volts that sit exactly on a count, and the two ends of the range.
  for (const double counts : {0.0, 1.0, 12345.0, 32768.0, 65534.0, 65535.0}) {
    daq::OutputFrame out;
    for (std::size_t i = 0; i < 3; ++i) out.value[i] = volts(counts, -10.0, 10.0);
    ASSERT_EQ(dev->write(out), rig::StepStatus::ok);
    daq::InputFrame in;
    ASSERT_EQ(dev->read(in), rig::StepStatus::ok);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(in.counts[i], static_cast<std::uint32_t>(counts))
          << "analog_outputs[" << i << "] written as " << out.value[i] << " V";
    }
  }

  // Beyond the range: clamped to the converter's ends, not wrapped.
  daq::OutputFrame out;
  out.value[0] = 11.0;
  out.value[1] = -11.0;
  out.value[2] = 0.0;
  (void)dev->write(out);
  daq::InputFrame in;
  ASSERT_EQ(dev->read(in), rig::StepStatus::ok);
  EXPECT_EQ(in.counts[0], 65535u);
  EXPECT_EQ(in.counts[1], 0u);
}

TEST_F(ComediDeviceInVm, SafeDrivesEveryOutputToItsSafeValue) {
  auto dev = device(CalibrationMode::automatic);
  ASSERT_TRUE(dev->open());
  auto plan = loopback_plan();
  plan.analog_outputs[0].safe_value = 1.0;
  plan.analog_outputs[1].safe_value = -3.0;
  daq::Resolved resolved;
  ASSERT_TRUE(dev->configure(plan, resolved).ok);
  ASSERT_TRUE(dev->write_safe().ok);

  daq::OutputFrame out;
  out.value[0] = 9.0;
  out.value[1] = 9.0;
  out.value[2] = 9.0;
  ASSERT_EQ(dev->write(out), rig::StepStatus::ok);
  dev->safe();
  EXPECT_GE(api_->raw_insnlists, 1) << "safe() goes through the bare ioctl";
  daq::InputFrame in;
  ASSERT_EQ(dev->read(in), rig::StepStatus::ok);
  const double half_count = 20.0 / kMaxdata / 2;
  EXPECT_NEAR(in.value[0], 1.0, half_count + 1e-12);
  EXPECT_NEAR(in.value[1], -3.0, half_count + 1e-12);
  EXPECT_NEAR(in.value[2], 0.0, half_count / 2 + 1e-12);
}

TEST_F(ComediDeviceInVm, IssuesOneInsnlistPerReadAndPerWrite) {
  auto dev = device(CalibrationMode::automatic);
  ASSERT_TRUE(dev->open());
  daq::Resolved resolved;
  ASSERT_TRUE(dev->configure(loopback_plan(), resolved).ok);
  ASSERT_TRUE(dev->write_safe().ok);

  const int before = api_->insnlists;
  const int raw_before = api_->raw_insnlists;
  daq::OutputFrame out;
  daq::InputFrame in;
  for (int cycle = 0; cycle < 100; ++cycle) {
    ASSERT_EQ(dev->read(in), rig::StepStatus::ok);
    EXPECT_EQ(api_->last_list_size, 3u) << "one INSN_READ per analog input";
    out.value[0] = 0.01 * cycle;
    ASSERT_EQ(dev->write(out), rig::StepStatus::ok);
    EXPECT_EQ(api_->last_list_size, 3u) << "one INSN_WRITE per analog output";
  }
  EXPECT_EQ(api_->insnlists - before, 200);
  EXPECT_EQ(api_->raw_insnlists - raw_before, 0);
  // The batches reached the board: the last write is what AI 0 reads now.
  ASSERT_EQ(dev->read(in), rig::StepStatus::ok);
  EXPECT_NEAR(in.value[0], 0.99, 20.0 / kMaxdata);
}

TEST_F(ComediDeviceInVm, ReportsPermissionDeniedWithTheFileAndTheFix) {
  struct stat before {};
  ASSERT_EQ(::stat(kBoard, &before), 0);
  ASSERT_EQ(::chmod(kBoard, 0600), 0);

  // An unprivileged child opens the root-only node and sends the result through a pipe.
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(fds[0]);
    if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(2);
    auto dev = std::make_unique<ComediDevice>(
        "board", ComediSettings{kBoard, CalibrationMode::automatic, {}},
        std::make_unique<LibComedi>());
    const auto opened = dev->open();
    const std::string text = (opened.ok ? "opened" : opened.reason);
    const auto written = ::write(fds[1], text.data(), text.size());
    ::_exit(written == static_cast<ssize_t>(text.size()) ? 0 : 3);
  }
  ::close(fds[1]);
  std::string reason;
  char buf[512];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) reason.append(buf, buf + n);
  ::close(fds[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_EQ(::chmod(kBoard, before.st_mode & 07777), 0);

  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child status " << status;
  EXPECT_NE(reason, "opened") << "uid 65534 opened a 0600 root device";
  EXPECT_NE(reason.find(kBoard), std::string::npos) << reason;
  EXPECT_NE(reason.find("permission"), std::string::npos) << reason;
}

TEST_F(ComediDeviceInVm, ReportsAMissingDeviceFileByName) {
  // 4 legacy minors plus comedi_test's: /dev/comedi9 was never created.
  ASSERT_NE(::access("/dev/comedi9", F_OK), 0);
  auto dev = device(CalibrationMode::automatic, "/dev/comedi9");
  const auto opened = dev->open();
  ASSERT_FALSE(opened.ok);
  EXPECT_NE(opened.reason.find("/dev/comedi9"), std::string::npos) << opened.reason;
  EXPECT_NE(opened.reason.find("no such device file"), std::string::npos) << opened.reason;
}

TEST_F(ComediDeviceInVm, ReportsALegacyMinorWithNoBoardAttached) {
  // comedi_num_legacy_minors=4 made /dev/comedi0 a node no driver is attached to.
  ASSERT_EQ(::access("/dev/comedi0", F_OK), 0);
  auto dev = device(CalibrationMode::automatic, "/dev/comedi0");
  const auto opened = dev->open();
  ASSERT_FALSE(opened.ok);
  EXPECT_NE(opened.reason.find("/dev/comedi0"), std::string::npos) << opened.reason;
  EXPECT_NE(opened.reason.find("no board attached"), std::string::npos) << opened.reason;
}

TEST_F(ComediDeviceInVm, DescribesComediTestAsTheProbeFoundIt) {
  auto dev = device(CalibrationMode::automatic);
  ASSERT_TRUE(dev->open());
  const auto info = dev->describe();
  EXPECT_EQ(info.driver, "comedi_test");
  ASSERT_EQ(info.subdevices.size(), 2u);
  EXPECT_EQ(info.subdevices[0].kind, daq::SubdeviceKind::analog_input);
  EXPECT_EQ(info.subdevices[1].kind, daq::SubdeviceKind::analog_output);
  for (const auto& s : info.subdevices) {
    EXPECT_EQ(s.channels, 8u);
    EXPECT_EQ(s.maxdata, 65535u);
    ASSERT_EQ(s.ranges.size(), 2u);
    EXPECT_DOUBLE_EQ(s.ranges[0].min, -10.0);
    EXPECT_DOUBLE_EQ(s.ranges[1].max, 5.0);
    EXPECT_EQ(s.arefs, daq::aref_bit(daq::Aref::ground));
  }
}

}  // namespace
