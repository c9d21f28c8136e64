#pragma once
// A comedi board modelled in memory behind the ComediApi seam, with the semantics of the comedi
// core and comedilib that ComediDevice relies on: chanspec checks (an instruction naming a
// channel or range the subdevice lacks fails the list with EINVAL), INSN_READ/INSN_WRITE of
// n samples, INSN_BITS (data[0] mask, data[1] bits, the line states returned in data[1], the base
// channel taken from the chanspec on subdevices of more than 32 lines), DIO directions, AO values
// that read back, and errors through comedi_errno. Every instruction list is recorded in fixed
// arrays (no allocation, so the allocation test can run through it).
//
// Calibration stand-ins: softcal and hardcal converters come from tables the test fills.
// (Real comedilib derives the hardcal converter from the range for any subdevice that is not
// SDF_SOFT_CALIBRATED; the fake refuses soft-calibrated subdevices the same way.)

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "comedi/comedi_api.hpp"

namespace rig::comedi::testing {

struct FakeSubdevice {
  int type = COMEDI_SUBD_UNUSED;
  int flags = 0;
  unsigned channels = 0;
  lsampl_t maxdata = 0;
  std::vector<comedi_range> ranges;
  std::vector<lsampl_t> values;  // AI: what each channel converts; AO: the last value written
  std::uint64_t state = 0;       // digital line levels (inputs are set by the test)
  std::uint64_t output = 0;      // DIO lines configured as outputs (a DO writes all lines)
};

struct RecordedInsn {
  unsigned insn = 0;
  unsigned subdev = 0;
  unsigned chanspec = 0;
  unsigned n = 0;
  std::array<lsampl_t, 2> data{};  // as handed in, before the board answered
};

struct RecordedList {
  std::array<RecordedInsn, 64> insns{};
  std::size_t size = 0;
};

struct DioConfig {
  unsigned subdevice;
  unsigned channel;
  unsigned direction;
};

using ConverterKey = std::tuple<unsigned, unsigned, unsigned, int>;  // subdev, chan, range, dir

struct FakeBoard {
  std::string driver = "fake_driver";
  std::string board = "fake_board";
  std::vector<FakeSubdevice> subdevices;
  int open_errno = 0;  // nonzero: comedi_open fails with it
  int fd = 42;

  // Failure injection for instruction lists: every list fails (-1, errno) from the instruction
  // `fail_from` on (0: nothing done).
  bool fail_lists = false;
  std::size_t fail_from = 0;
  int fail_errno = EIO;
  // Lists succeed without touching the board or the record (the benchmark's bare seam).
  bool pass_through = false;

  std::string default_calibration_path = "/var/lib/comedi/calibrations/fake_driver_fake_board";
  bool calibration_parses = true;
  std::map<ConverterKey, comedi_polynomial_t> softcal;
  std::map<ConverterKey, comedi_polynomial_t> hardcal;

  // What happened.
  int opens = 0;
  int closes = 0;
  int insnlist_calls = 0;  // comedi_do_insnlist
  int raw_calls = 0;       // raw_insnlist (the bare ioctl)
  int raw_fd = -1;
  RecordedList last;
  std::vector<DioConfig> dio_configs;
  std::vector<std::string> parsed_paths;
  int cleanups = 0;
  int last_errno = 0;
};

// The board described in the brief: AI 8 ch 16-bit (+-10, +-5, 0..10 V; ground, diff), AO 2 ch
// 16-bit (+-10 V, 4..20 mA; ground), DIO 16 ch.
inline FakeBoard standard_board() {
  FakeBoard b;
  FakeSubdevice ai;
  ai.type = COMEDI_SUBD_AI;
  ai.flags = SDF_READABLE | SDF_GROUND | SDF_DIFF;
  ai.channels = 8;
  ai.maxdata = 65535;
  ai.ranges = {{-10.0, 10.0, UNIT_volt}, {-5.0, 5.0, UNIT_volt}, {0.0, 10.0, UNIT_volt}};
  ai.values.assign(8, 0);
  FakeSubdevice ao;
  ao.type = COMEDI_SUBD_AO;
  ao.flags = SDF_WRITABLE | SDF_READABLE | SDF_GROUND;
  ao.channels = 2;
  ao.maxdata = 65535;
  ao.ranges = {{-10.0, 10.0, UNIT_volt}, {4.0, 20.0, UNIT_mA}};
  ao.values.assign(2, 0);
  FakeSubdevice dio;
  dio.type = COMEDI_SUBD_DIO;
  dio.flags = SDF_READABLE | SDF_WRITABLE;
  dio.channels = 16;
  dio.maxdata = 1;
  dio.ranges = {{0.0, 5.0, UNIT_volt}};
  b.subdevices = {ai, ao, dio};
  return b;
}

class FakeComedi final : public ComediApi {
 public:
  explicit FakeComedi(FakeBoard& board) : b_(board) {}

  comedi_t* handle() { return reinterpret_cast<comedi_t*>(&b_); }

  comedi_t* comedi_open(const char*) override {
    ++b_.opens;
    if (b_.open_errno != 0) {
      b_.last_errno = b_.open_errno;
      return nullptr;
    }
    return handle();
  }
  int comedi_close(comedi_t* dev) override {
    ++b_.closes;
    return check(dev) ? 0 : -1;
  }
  int comedi_errno() override { return b_.last_errno; }
  const char* comedi_strerror(int error) override { return std::strerror(error); }
  int comedi_fileno(comedi_t* dev) override { return check(dev) ? b_.fd : -1; }

  const char* comedi_get_driver_name(comedi_t*) override { return b_.driver.c_str(); }
  const char* comedi_get_board_name(comedi_t*) override { return b_.board.c_str(); }
  int comedi_get_n_subdevices(comedi_t* dev) override {
    return check(dev) ? static_cast<int>(b_.subdevices.size()) : -1;
  }
  int comedi_get_subdevice_type(comedi_t* dev, unsigned s) override {
    return sub(dev, s) ? sub(dev, s)->type : -1;
  }
  int comedi_find_subdevice_by_type(comedi_t* dev, int type, unsigned start) override {
    for (unsigned s = start; check(dev) && s < b_.subdevices.size(); ++s) {
      if (b_.subdevices[s].type == type) return static_cast<int>(s);
    }
    return fail(ENODEV);
  }
  int comedi_get_subdevice_flags(comedi_t* dev, unsigned s) override {
    return sub(dev, s) ? sub(dev, s)->flags : -1;
  }
  int comedi_get_n_channels(comedi_t* dev, unsigned s) override {
    return sub(dev, s) ? static_cast<int>(sub(dev, s)->channels) : -1;
  }
  lsampl_t comedi_get_maxdata(comedi_t* dev, unsigned s, unsigned) override {
    return sub(dev, s) ? sub(dev, s)->maxdata : 0;
  }
  int comedi_get_n_ranges(comedi_t* dev, unsigned s, unsigned) override {
    return sub(dev, s) ? static_cast<int>(sub(dev, s)->ranges.size()) : -1;
  }
  comedi_range* comedi_get_range(comedi_t* dev, unsigned s, unsigned, unsigned r) override {
    FakeSubdevice* d = sub(dev, s);
    return d != nullptr && r < d->ranges.size() ? &d->ranges[r] : nullptr;
  }
  int comedi_dio_config(comedi_t* dev, unsigned s, unsigned chan, unsigned dir) override {
    FakeSubdevice* d = sub(dev, s);
    if (d == nullptr || d->type != COMEDI_SUBD_DIO || chan >= d->channels) return fail(EINVAL);
    b_.dio_configs.push_back({s, chan, dir});
    const std::uint64_t bit = std::uint64_t{1} << chan;
    d->output = dir == COMEDI_OUTPUT ? (d->output | bit) : (d->output & ~bit);
    return 0;
  }

  std::string comedi_get_default_calibration_path(comedi_t*) override {
    return b_.default_calibration_path;
  }
  comedi_calibration_t* comedi_parse_calibration_file(const char* path) override {
    b_.parsed_paths.emplace_back(path);
    return b_.calibration_parses ? &calibration_ : nullptr;
  }
  void comedi_cleanup_calibration(comedi_calibration_t* c) override {
    if (c == &calibration_) ++b_.cleanups;
  }
  int comedi_get_softcal_converter(unsigned s, unsigned chan, unsigned range,
                                   comedi_conversion_direction dir, const comedi_calibration_t* c,
                                   comedi_polynomial_t* p) override {
    if (c != &calibration_) return fail(EINVAL);
    return lookup(b_.softcal, {s, chan, range, dir}, p);
  }
  int comedi_get_hardcal_converter(comedi_t* dev, unsigned s, unsigned chan, unsigned range,
                                   comedi_conversion_direction dir,
                                   comedi_polynomial_t* p) override {
    FakeSubdevice* d = sub(dev, s);
    if (d == nullptr || (static_cast<unsigned>(d->flags) & SDF_SOFT_CALIBRATED) != 0) {
      return fail(EINVAL);
    }
    return lookup(b_.hardcal, {s, chan, range, dir}, p);
  }

  int comedi_do_insnlist(comedi_t* dev, comedi_insnlist* list) noexcept override {
    ++b_.insnlist_calls;
    if (!check(dev)) return fail(EBADF);
    return execute(list);
  }
  int raw_insnlist(int fd, comedi_insnlist* list) noexcept override {
    ++b_.raw_calls;
    b_.raw_fd = fd;
    if (fd != b_.fd) {
      errno = EBADF;
      return -1;
    }
    return execute(list);
  }

 private:
  bool check(comedi_t* dev) const { return dev == reinterpret_cast<comedi_t*>(&b_); }
  FakeSubdevice* sub(comedi_t* dev, unsigned s) {
    return check(dev) && s < b_.subdevices.size() ? &b_.subdevices[s] : nullptr;
  }
  int fail(int error) noexcept {
    b_.last_errno = error;
    errno = error;
    return -1;
  }
  int lookup(const std::map<ConverterKey, comedi_polynomial_t>& table, ConverterKey key,
             comedi_polynomial_t* p) {
    const auto it = table.find(key);
    if (it == table.end()) return fail(EINVAL);
    *p = it->second;
    return 0;
  }

  int execute(comedi_insnlist* list) noexcept {
    if (b_.pass_through) return static_cast<int>(list->n_insns);
    b_.last.size = list->n_insns;
    for (unsigned k = 0; k < list->n_insns && k < b_.last.insns.size(); ++k) {
      const comedi_insn& in = list->insns[k];
      b_.last.insns[k] = {in.insn, in.subdev, in.chanspec, in.n, {}};
      for (unsigned j = 0; j < in.n && j < 2; ++j) b_.last.insns[k].data[j] = in.data[j];
    }
    for (unsigned k = 0; k < list->n_insns; ++k) {
      if (b_.fail_lists && k >= b_.fail_from)
        return k > 0 ? static_cast<int>(k) : fail(b_.fail_errno);
      if (!run(list->insns[k])) return fail(EINVAL);
    }
    return static_cast<int>(list->n_insns);
  }

  bool run(comedi_insn& in) noexcept {
    if (in.subdev >= b_.subdevices.size()) return false;
    FakeSubdevice& d = b_.subdevices[in.subdev];
    const unsigned chan = CR_CHAN(in.chanspec);
    if (chan >= d.channels) return false;
    if (in.insn == INSN_BITS) {
      if (in.n != 2) return false;
      const bool digital =
          d.type == COMEDI_SUBD_DI || d.type == COMEDI_SUBD_DO || d.type == COMEDI_SUBD_DIO;
      if (!digital) return false;
      const unsigned shift = d.channels > 32 ? chan : 0;
      const std::uint64_t writable = d.type == COMEDI_SUBD_DO    ? ~std::uint64_t{0}
                                     : d.type == COMEDI_SUBD_DIO ? d.output
                                                                 : 0;
      const std::uint64_t mask = (std::uint64_t{in.data[0]} << shift) & writable;
      const std::uint64_t bits = std::uint64_t{in.data[1]} << shift;
      d.state = (d.state & ~mask) | (bits & mask);
      in.data[1] = static_cast<lsampl_t>(d.state >> shift);
      return true;
    }
    if (CR_RANGE(in.chanspec) >= d.ranges.size()) return false;
    if (in.insn == INSN_READ && (d.type == COMEDI_SUBD_AI || d.type == COMEDI_SUBD_AO)) {
      for (unsigned j = 0; j < in.n; ++j) in.data[j] = d.values[chan];
      return true;
    }
    if (in.insn == INSN_WRITE && d.type == COMEDI_SUBD_AO) {
      // The comedi core refuses samples above maxdata (EINVAL): the device must clamp.
      for (unsigned j = 0; j < in.n; ++j) {
        if (in.data[j] > d.maxdata) return false;
      }
      if (in.n > 0) d.values[chan] = in.data[in.n - 1];
      return true;
    }
    return false;
  }

  FakeBoard& b_;
  comedi_calibration_t calibration_{};
};

}  // namespace rig::comedi::testing
