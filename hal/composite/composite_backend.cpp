#include "composite/composite_backend.hpp"

#include <stdexcept>

namespace rig::composite {
namespace {

// The value field of each Signal, in Signal order, and the estimate that is derived from it
// (copied from the same part, so a velocity never belongs to another sensor's position).
constexpr std::array<double ChannelSample::*, kSignalCount> kValue{
    &ChannelSample::force_N,           &ChannelSample::position_m, &ChannelSample::pressure_a_Pa,
    &ChannelSample::pressure_b_Pa,     &ChannelSample::supply_Pa,  &ChannelSample::return_Pa,
    &ChannelSample::far_end_position_m};
constexpr std::array<double ChannelSample::*, kSignalCount> kEstimate{
    nullptr, &ChannelSample::velocity_mps,        nullptr, nullptr, nullptr,
    nullptr, &ChannelSample::far_end_velocity_mps};

}  // namespace

CompositeBackend::CompositeBackend(std::vector<Part> parts)
    : parts_(std::move(parts)), samples_(parts_.size()) {
  if (parts_.empty() || parts_.size() > kMaxParts) {
    throw std::invalid_argument("composite backend: 1.." + std::to_string(kMaxParts) +
                                " parts, got " + std::to_string(parts_.size()));
  }
  for (const auto& p : parts_) {
    if (!p.backend) throw std::invalid_argument("composite backend: part " + p.name + " is null");
  }
  reset_samples();
}

CompositeBackend::~CompositeBackend() {
  close();
}

// A part that never touches a channel (a CAN master without a drive on it) must not appear to
// provide that channel's signals: everything starts missing until the part says otherwise.
void CompositeBackend::reset_samples() noexcept {
  for (auto& s : samples_) {
    s = Sample{};
    for (auto& ch : s.ch) ch.fault.fill(Fault::missing);
  }
}

void CompositeBackend::shut(std::size_t count) noexcept {
  for (std::size_t i = 0; i < count; ++i) {
    parts_[i].backend->safe();
    parts_[i].backend->close();
    open_[i] = false;
  }
}

SetupResult CompositeBackend::open() {
  reset_samples();
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    auto r = parts_[i].backend->open();
    open_[i] = true;  // a failed open may hold devices too (hal/daq): close() releases them
    if (!r) {
      shut(i + 1);
      return SetupResult::failure(parts_[i].name + ": " + r.reason);
    }
  }
  if (auto r = check_overlap(); !r) {
    shut(parts_.size());
    return r;
  }
  return SetupResult::success();
}

SetupResult CompositeBackend::check_overlap() {
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    (void)parts_[i].backend->read(samples_[i]);  // a failed read marks stale, not missing
  }
  std::string errors;
  for (std::size_t c = 0; c < kMaxChannels; ++c) {
    for (std::size_t s = 0; s < kSignalCount; ++s) {
      std::size_t first = parts_.size();
      for (std::size_t i = 0; i < parts_.size(); ++i) {
        if (samples_[i].ch[c].fault[s] == Fault::missing) continue;
        if (first == parts_.size()) {
          first = i;
          continue;
        }
        if (!errors.empty()) errors += '\n';
        errors += "hal.composite: channel " + std::to_string(c) + " " + kSignalKeys[s] +
                  " is provided by both " + parts_[first].name + " and " + parts_[i].name +
                  " (map each signal in one part only)";
      }
    }
  }
  return errors.empty() ? SetupResult::success() : SetupResult::failure(errors);
}

void CompositeBackend::close() noexcept {
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    if (open_[i]) parts_[i].backend->close();
    open_[i] = false;
  }
}

StepStatus CompositeBackend::read(Sample& sample) noexcept {
  bool ok = true;
  bool estop_closed = true;
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    samples_[i].t_s = sample.t_s;
    samples_[i].cycle = sample.cycle;
    ok = parts_[i].backend->read(samples_[i]) == StepStatus::ok && ok;
    estop_closed = estop_closed && samples_[i].inputs.estop_closed;
  }
  for (std::size_t c = 0; c < kMaxChannels; ++c) {
    ChannelSample& y = sample.ch[c];
    for (std::size_t s = 0; s < kSignalCount; ++s) {
      y.fault[s] = Fault::missing;
      for (std::size_t i = 0; i < parts_.size(); ++i) {
        const ChannelSample& from = samples_[i].ch[c];
        if (from.fault[s] == Fault::missing) continue;
        y.fault[s] = from.fault[s];
        y.*kValue[s] = from.*kValue[s];
        if (kEstimate[s]) y.*kEstimate[s] = from.*kEstimate[s];
        break;
      }
    }
  }
  sample.inputs.estop_closed = estop_closed;
  return ok ? StepStatus::ok : StepStatus::error;
}

StepStatus CompositeBackend::write(const CommandSet& command) noexcept {
  bool ok = true;
  for (auto& p : parts_) ok = p.backend->write(command) == StepStatus::ok && ok;
  return ok ? StepStatus::ok : StepStatus::error;
}

void CompositeBackend::safe() noexcept {
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    if (open_[i]) parts_[i].backend->safe();
  }
}

void CompositeBackend::reset_faults() noexcept {
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    if (open_[i]) parts_[i].backend->reset_faults();
  }
}

std::string CompositeBackend::fault_detail() const {
  std::string out;
  for (const auto& p : parts_) {
    const auto detail = p.backend->fault_detail();
    if (detail.empty()) continue;
    out += (out.empty() ? "" : "; ") + p.name + ": " + detail;
  }
  return out;
}

}  // namespace rig::composite
