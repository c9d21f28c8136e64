#include "comedi/comedi_device.hpp"

#include <cerrno>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "comedi/comedi_vocabulary.hpp"
#include "comedi/converter_source.hpp"
#include "comedi/open_error.hpp"

namespace rig::comedi {

namespace daq = hal::daq;

namespace {

std::string line_name(const char* list, std::size_t i) {
  return std::string(list) + "[" + std::to_string(i) + "]";
}

// value -> counts through an output's conversion, rounded to nearest and clamped to the
// converter's 0..maxdata (comedi_from_physical clamps the same way). `value` is finite.
lsampl_t to_counts(const daq::Polynomial& p, double value, lsampl_t maxdata) noexcept {
  const double counts = daq::evaluate(p, value);
  if (!(counts > 0.0)) return 0;
  if (counts >= static_cast<double>(maxdata)) return maxdata;
  return static_cast<lsampl_t>(counts + 0.5);
}

// The comedi subdevice types a line of `kind` may use, in order of preference.
struct Wanted {
  int types[2];
  int count;
  const char* text;
};
Wanted wanted(daq::SubdeviceKind kind) {
  switch (kind) {
    case daq::SubdeviceKind::analog_input:
      return {{COMEDI_SUBD_AI, 0}, 1, "analog input"};
    case daq::SubdeviceKind::analog_output:
      return {{COMEDI_SUBD_AO, 0}, 1, "analog output"};
    case daq::SubdeviceKind::digital_input:
      return {{COMEDI_SUBD_DI, COMEDI_SUBD_DIO}, 2, "digital input or digital I/O"};
    default:
      return {{COMEDI_SUBD_DO, COMEDI_SUBD_DIO}, 2, "digital output or digital I/O"};
  }
}

SetupResult fail(const std::string& line, const std::string& why) {
  return SetupResult::failure(line + ": " + why);
}

}  // namespace

ComediDevice::ComediDevice(std::string name, ComediSettings settings,
                           std::unique_ptr<ComediApi> api)
    : name_(std::move(name)), settings_(std::move(settings)), api_(std::move(api)) {}

ComediDevice::~ComediDevice() {
  close();
}

SetupResult ComediDevice::open() {
  if (dev_ != nullptr) return SetupResult::success();
  dev_ = api_->comedi_open(settings_.file.c_str());
  if (dev_ == nullptr) {
    return SetupResult::failure(open_error(settings_.file, api_->comedi_errno(), *api_));
  }
  const int fd = api_->comedi_fileno(dev_);
  if (fd < 0) {
    api_->comedi_close(dev_);
    dev_ = nullptr;
    return SetupResult::failure(settings_.file + ": comedilib gives no file descriptor");
  }
  fd_.store(fd, std::memory_order_release);
  return SetupResult::success();
}

daq::DeviceInfo ComediDevice::describe() const {
  daq::DeviceInfo info;
  info.location = settings_.file;
  if (dev_ == nullptr) return info;
  const char* driver = api_->comedi_get_driver_name(dev_);
  const char* board = api_->comedi_get_board_name(dev_);
  info.driver = driver != nullptr ? driver : "";
  info.board = board != nullptr ? board : "";
  const int n = api_->comedi_get_n_subdevices(dev_);
  for (unsigned s = 0; n > 0 && s < static_cast<unsigned>(n); ++s) {
    daq::SubdeviceInfo sub;
    sub.index = s;
    sub.kind = kind_of(api_->comedi_get_subdevice_type(dev_, s));
    const int flags = api_->comedi_get_subdevice_flags(dev_, s);
    sub.arefs = flags < 0 ? 0 : arefs_of(flags);
    const int channels = api_->comedi_get_n_channels(dev_, s);
    sub.channels = channels < 0 ? 0u : static_cast<unsigned>(channels);
    sub.maxdata = sub.channels > 0 ? api_->comedi_get_maxdata(dev_, s, 0) : 0;
    if (sub.channels > 0 && (sub.kind == daq::SubdeviceKind::analog_input ||
                             sub.kind == daq::SubdeviceKind::analog_output)) {
      const int ranges = api_->comedi_get_n_ranges(dev_, s, 0);
      for (unsigned r = 0; ranges > 0 && r < static_cast<unsigned>(ranges); ++r) {
        if (const comedi_range* range = api_->comedi_get_range(dev_, s, 0, r)) {
          sub.ranges.push_back(range_of(*range));
        }
      }
    }
    info.subdevices.push_back(std::move(sub));
  }
  return info;
}

SetupResult ComediDevice::find_subdevice(int requested, daq::SubdeviceKind want,
                                         const std::string& line, unsigned& out) const {
  const Wanted w = wanted(want);
  const int n = api_->comedi_get_n_subdevices(dev_);
  if (requested >= 0) {
    if (requested >= n) {
      return fail(line, "subdevice " + std::to_string(requested) + " does not exist (" +
                            settings_.file + " has " + std::to_string(n < 0 ? 0 : n) +
                            " subdevices)");
    }
    const int type = api_->comedi_get_subdevice_type(dev_, static_cast<unsigned>(requested));
    for (int i = 0; i < w.count; ++i) {
      if (type == w.types[i]) {
        out = static_cast<unsigned>(requested);
        return SetupResult::success();
      }
    }
    return fail(line, "subdevice " + std::to_string(requested) + " is " +
                          std::string(daq::kind_name(kind_of(type))) + ", not " + w.text);
  }
  for (int i = 0; i < w.count; ++i) {
    const int found = api_->comedi_find_subdevice_by_type(dev_, w.types[i], 0);
    if (found >= 0) {
      out = static_cast<unsigned>(found);
      return SetupResult::success();
    }
  }
  return fail(line, std::string("no ") + w.text + " subdevice on " + settings_.file);
}

SetupResult ComediDevice::check_channel(unsigned subdevice, unsigned channel,
                                        const std::string& line) const {
  const int n = api_->comedi_get_n_channels(dev_, subdevice);
  if (n < 0 || channel >= static_cast<unsigned>(n)) {
    return fail(line, "channel " + std::to_string(channel) + " out of range (subdevice " +
                          std::to_string(subdevice) + " has " + std::to_string(n < 0 ? 0 : n) +
                          " channels)");
  }
  return SetupResult::success();
}

SetupResult ComediDevice::resolve_analog(const daq::AnalogLine& a, bool output,
                                         const std::string& line, ConverterSource& converters,
                                         daq::ResolvedAnalog& out, unsigned& chanspec) const {
  const auto kind = output ? daq::SubdeviceKind::analog_output : daq::SubdeviceKind::analog_input;
  unsigned s = 0;
  if (auto r = find_subdevice(a.subdevice, kind, line, s); !r) return r;
  if (auto r = check_channel(s, a.channel, line); !r) return r;

  const int flags = api_->comedi_get_subdevice_flags(dev_, s);
  const daq::ArefSet arefs = flags < 0 ? 0 : arefs_of(flags);
  if ((arefs & daq::aref_bit(a.aref)) == 0) {
    return fail(line, "aref " + std::string(daq::aref_name(a.aref)) +
                          " not supported by subdevice " + std::to_string(s) + " (supports " +
                          describe_arefs(arefs) + ")");
  }

  // Ranges and maxdata may differ per channel (SDF_RANGETYPE, SDF_MAXDATA): ask for this one.
  const int n_ranges = api_->comedi_get_n_ranges(dev_, s, a.channel);
  std::string available;
  int match = -1;
  daq::Range matched;
  for (unsigned r = 0; n_ranges > 0 && r < static_cast<unsigned>(n_ranges); ++r) {
    const comedi_range* range = api_->comedi_get_range(dev_, s, a.channel, r);
    if (range == nullptr) continue;
    const daq::Range candidate = range_of(*range);
    if (!available.empty()) available += ", ";
    available += describe_range(candidate);
    if (match < 0 && candidate.unit == a.range.unit &&
        std::fabs(candidate.min - a.range.min) <= 1e-6 &&
        std::fabs(candidate.max - a.range.max) <= 1e-6) {
      match = static_cast<int>(r);
      matched = candidate;
    }
  }
  if (match < 0) {
    return fail(line, "no range " + describe_range(a.range) + " on subdevice " + std::to_string(s) +
                          " channel " + std::to_string(a.channel) + " (available: " +
                          (available.empty() ? std::string("none") : available) + ")");
  }
  const lsampl_t maxdata = api_->comedi_get_maxdata(dev_, s, a.channel);
  if (maxdata == 0) {
    return fail(line, "subdevice " + std::to_string(s) + " reports maxdata 0");
  }

  out.subdevice = s;
  out.range_index = static_cast<unsigned>(match);
  out.maxdata = maxdata;
  const ConverterRequest request{s, a.channel, out.range_index, matched, maxdata, flags, output};
  if (auto r = converters.choose(request, out); !r) return fail(line, r.reason);
  chanspec = CR_PACK(a.channel, out.range_index, aref_code(a.aref));
  return SetupResult::success();
}

SetupResult ComediDevice::configure(const daq::IoPlan& plan, daq::Resolved& resolved) {
  safe_ready_.store(false, std::memory_order_release);
  configured_ = false;
  if (dev_ == nullptr) return SetupResult::failure(settings_.file + ": configure before open");
  const std::pair<const char*, std::size_t> counts[] = {
      {"analog_inputs", plan.analog_inputs.size()},
      {"analog_outputs", plan.analog_outputs.size()},
      {"digital_inputs", plan.digital_inputs.size()},
      {"digital_outputs", plan.digital_outputs.size()}};
  for (const auto& [list, n] : counts) {
    const std::size_t most = list[0] == 'a' ? daq::kMaxAnalogLines : daq::kMaxDigitalLines;
    if (n > most) {
      return SetupResult::failure(std::string(list) + ": " + std::to_string(n) +
                                  " lines, at most " + std::to_string(most) + " per device");
    }
  }

  inputs_.clear();
  outputs_.clear();
  safe_.clear();
  daq::Resolved result;
  ConverterSource converters(*api_, dev_, settings_);

  n_ai_ = plan.analog_inputs.size();
  for (std::size_t i = 0; i < n_ai_; ++i) {
    daq::ResolvedAnalog r;
    unsigned chanspec = 0;
    if (auto ok = resolve_analog(plan.analog_inputs[i], false, line_name("analog_inputs", i),
                                 converters, r, chanspec);
        !ok) {
      return ok;
    }
    inputs_.add(INSN_READ, r.subdevice, chanspec, 1);
    ai_conversion_[i] = r.conversion;
    result.analog_inputs.push_back(r);
  }

  n_ao_ = plan.analog_outputs.size();
  for (std::size_t i = 0; i < n_ao_; ++i) {
    const daq::AnalogLine& a = plan.analog_outputs[i];
    daq::ResolvedAnalog r;
    unsigned chanspec = 0;
    const std::string line = line_name("analog_outputs", i);
    if (auto ok = resolve_analog(a, true, line, converters, r, chanspec); !ok) return ok;
    for (std::size_t j = 0; j < i; ++j) {
      if (result.analog_outputs[j].subdevice == r.subdevice &&
          plan.analog_outputs[j].channel == a.channel) {
        return fail(line, "subdevice " + std::to_string(r.subdevice) + " channel " +
                              std::to_string(a.channel) + " is already written by " +
                              line_name("analog_outputs", j));
      }
    }
    if (!std::isfinite(a.safe_value)) return fail(line, "safe value is not finite");
    outputs_.add(INSN_WRITE, r.subdevice, chanspec, 1);
    ao_conversion_[i] = r.conversion;
    ao_maxdata_[i] = r.maxdata;
    ao_safe_counts_[i] = to_counts(r.conversion, a.safe_value, r.maxdata);
    result.analog_outputs.push_back(r);
  }

  if (auto ok = configure_digital(plan); !ok) return ok;

  // The safe list is the output list with every line at its safe value.
  outputs_.copy_to(safe_);
  for (std::size_t i = 0; i < n_ao_; ++i) safe_.data(i)[0] = ao_safe_counts_[i];
  for (std::size_t b = 0; b < n_do_banks_; ++b) {
    safe_.data(n_ao_ + b)[0] = do_bank_mask_[b];
    safe_.data(n_ao_ + b)[1] = 0;
  }
  for (std::size_t i = 0; i < n_do_; ++i) {
    if (plan.digital_outputs[i].safe_level) {
      safe_.data(do_slot_[i].insn)[1] |= 1u << do_slot_[i].shift;
    }
  }

  resolved = std::move(result);
  configured_ = true;
  safe_ready_.store(true, std::memory_order_release);
  return SetupResult::success();
}

SetupResult ComediDevice::configure_digital(const daq::IoPlan& plan) {
  struct Bank {
    unsigned subdevice;
    unsigned base;
    std::size_t insn;
  };
  struct Used {
    unsigned subdevice;
    unsigned channel;
    std::string line;
    bool dio;
    bool output;
  };
  std::vector<Bank> in_banks;
  std::vector<Bank> out_banks;
  std::vector<Used> used;

  const auto place = [&](const daq::DigitalLine& d, bool output, const std::string& line,
                         DigitalSlot& slot) -> SetupResult {
    const auto kind =
        output ? daq::SubdeviceKind::digital_output : daq::SubdeviceKind::digital_input;
    unsigned s = 0;
    if (auto r = find_subdevice(d.subdevice, kind, line, s); !r) return r;
    if (auto r = check_channel(s, d.channel, line); !r) return r;
    for (const Used& u : used) {
      if (u.subdevice == s && u.channel == d.channel) {
        return fail(line, "subdevice " + std::to_string(s) + " channel " +
                              std::to_string(d.channel) + " is already used by " + u.line);
      }
    }
    used.push_back(
        {s, d.channel, line, api_->comedi_get_subdevice_type(dev_, s) == COMEDI_SUBD_DIO, output});
    // INSN_BITS covers 32 lines from the base channel in its chanspec.
    const unsigned base = d.channel / 32u * 32u;
    auto& banks = output ? out_banks : in_banks;
    InsnBatch& batch = output ? outputs_ : inputs_;
    std::size_t insn = batch.size();
    bool found = false;
    for (const Bank& b : banks) {
      if (b.subdevice == s && b.base == base) {
        insn = b.insn;
        found = true;
      }
    }
    if (!found) {
      batch.add(INSN_BITS, s, CR_PACK(base, 0, 0), 2);
      banks.push_back({s, base, insn});
    }
    slot.insn = static_cast<std::uint8_t>(insn);
    slot.shift = static_cast<std::uint8_t>(d.channel - base);
    return SetupResult::success();
  };

  n_di_ = plan.digital_inputs.size();
  for (std::size_t i = 0; i < n_di_; ++i) {
    if (auto r = place(plan.digital_inputs[i], false, line_name("digital_inputs", i), di_slot_[i]);
        !r) {
      return r;
    }
  }
  n_do_ = plan.digital_outputs.size();
  do_bank_mask_ = {};
  for (std::size_t i = 0; i < n_do_; ++i) {
    if (auto r = place(plan.digital_outputs[i], true, line_name("digital_outputs", i), do_slot_[i]);
        !r) {
      return r;
    }
    do_bank_mask_[do_slot_[i].insn - n_ao_] |= 1u << do_slot_[i].shift;
  }
  n_do_banks_ = out_banks.size();

  // Every line checked: now set the direction of the lines of digital_io subdevices.
  for (const Used& u : used) {
    if (!u.dio) continue;
    if (api_->comedi_dio_config(dev_, u.subdevice, u.channel,
                                u.output ? COMEDI_OUTPUT : COMEDI_INPUT) < 0) {
      return fail(u.line, std::string("cannot configure subdevice ") + std::to_string(u.subdevice) +
                              " channel " + std::to_string(u.channel) + " as " +
                              (u.output ? "output: " : "input: ") +
                              api_->comedi_strerror(api_->comedi_errno()));
    }
  }
  return SetupResult::success();
}

SetupResult ComediDevice::write_safe() {
  if (!configured_) return SetupResult::failure(settings_.file + ": write_safe before configure");
  if (safe_.size() == 0) return SetupResult::success();
  InsnBatch copy;
  safe_.copy_to(copy);
  const int done = api_->comedi_do_insnlist(dev_, copy.list());
  if (done < 0) {
    return SetupResult::failure(settings_.file + ": writing the safe outputs failed: " +
                                api_->comedi_strerror(api_->comedi_errno()));
  }
  if (static_cast<std::size_t>(done) != safe_.size()) {
    return SetupResult::failure(settings_.file + ": writing the safe outputs stopped after " +
                                std::to_string(done) + " of " + std::to_string(safe_.size()) +
                                " instructions");
  }
  return SetupResult::success();
}

StepStatus ComediDevice::read(daq::InputFrame& frame) noexcept {
  if (!configured_) return StepStatus::error;
  frame.digital = 0;
  if (inputs_.size() == 0) return StepStatus::ok;
  for (std::size_t k = n_ai_; k < inputs_.size(); ++k) inputs_.data(k)[0] = 0;  // read-only mask
  const int done = api_->comedi_do_insnlist(dev_, inputs_.list());
  if (done < 0 || static_cast<std::size_t>(done) != inputs_.size()) return StepStatus::error;
  for (std::size_t i = 0; i < n_ai_; ++i) {
    const lsampl_t counts = inputs_.data(i)[0];
    frame.counts[i] = counts;
    frame.value[i] = daq::evaluate(ai_conversion_[i], static_cast<double>(counts));
  }
  for (std::size_t i = 0; i < n_di_; ++i) {
    const lsampl_t bits = inputs_.data(di_slot_[i].insn)[1];
    frame.digital |= ((bits >> di_slot_[i].shift) & 1u) << i;
  }
  return StepStatus::ok;
}

StepStatus ComediDevice::write(const daq::OutputFrame& frame) noexcept {
  if (!configured_) return StepStatus::error;
  bool finite = true;
  for (std::size_t i = 0; i < n_ao_; ++i) {
    const double v = frame.value[i];
    if (std::isfinite(v)) {
      outputs_.data(i)[0] = to_counts(ao_conversion_[i], v, ao_maxdata_[i]);
    } else {
      outputs_.data(i)[0] = ao_safe_counts_[i];
      finite = false;
    }
  }
  for (std::size_t b = 0; b < n_do_banks_; ++b) {
    outputs_.data(n_ao_ + b)[0] = do_bank_mask_[b];
    outputs_.data(n_ao_ + b)[1] = 0;
  }
  for (std::size_t i = 0; i < n_do_; ++i) {
    if (((frame.digital >> i) & 1u) != 0) {
      outputs_.data(do_slot_[i].insn)[1] |= 1u << do_slot_[i].shift;
    }
  }
  if (outputs_.size() == 0) return StepStatus::ok;
  const int done = api_->comedi_do_insnlist(dev_, outputs_.list());
  if (done < 0 || static_cast<std::size_t>(done) != outputs_.size()) return StepStatus::error;
  return finite ? StepStatus::ok : StepStatus::error;
}

void ComediDevice::safe() noexcept {
  const int fd = fd_.load(std::memory_order_acquire);
  if (fd < 0 || !safe_ready_.load(std::memory_order_acquire) || safe_.size() == 0) return;
  // A copy per call: the kernel writes the line states back into INSN_BITS data, and safe() may
  // run in two threads at once (watchdog, signal handler) and beside write().
  InsnBatch copy;
  safe_.copy_to(copy);
  const int saved_errno = errno;  // a signal handler must leave errno as it found it
  (void)api_->raw_insnlist(fd, copy.list());
  errno = saved_errno;
}

void ComediDevice::close() noexcept {
  if (dev_ == nullptr) return;
  safe();
  safe_ready_.store(false, std::memory_order_release);
  fd_.store(-1, std::memory_order_release);
  configured_ = false;
  api_->comedi_close(dev_);
  dev_ = nullptr;
}

std::unique_ptr<daq::Device> make_comedi_device(std::string name, config::Reader& r) {
  ComediSettings settings = read_comedi_settings(r);
  r.done();
  return std::make_unique<ComediDevice>(std::move(name), std::move(settings),
                                        std::make_unique<LibComedi>());
}

}  // namespace rig::comedi
