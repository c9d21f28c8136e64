#include "rt/program.hpp"

#include <algorithm>
#include <cmath>

namespace rig::rt {

Program::Program(std::vector<Channel>& channels, double blend_s) noexcept
    : channels_(channels), blend_s_(blend_s) {
  select(nullptr);
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    if (channels_[i].far_end) far_from_[i] = far_to_[i] = channels_[i].far_end->at(0.0).value;
  }
}

void Program::select(const TestProfile* profile) noexcept {
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const Trajectory* r = profile != nullptr ? profile->reference[i].get() : nullptr;
    const Trajectory* f = profile != nullptr ? profile->far_end[i].get() : nullptr;
    reference_[i] = r != nullptr ? r : channels_[i].reference.get();
    far_end_[i] = f != nullptr ? f : channels_[i].far_end.get();
  }
}

Derivatives Program::constant(const std::array<double, kMaxChannels>& from,
                              const std::array<double, kMaxChannels>& to,
                              std::size_t i) const noexcept {
  const Weight v = blend_weight(0.0, 1.0, s_, T_);
  const double d = to[i] - from[i];
  return {from[i] + d * v.w0, d * v.w1, d * v.w2, d * v.w3};
}

void Program::begin(double w_target, double length_s) noexcept {
  // Start from wherever the weight is now, so a transition never makes w itself jump.
  w_a_ = blend_weight(w_a_, w_b_, s_, T_).w0;
  w_b_ = w_target;
  s_ = 0.0;
  s_steps_ = 0;
  T_ = length_s;
}

void Program::restart_constants(bool far_end_to_zero, const double* new_targets) noexcept {
  const bool on_trajectory_now = blend_weight(w_a_, w_b_, s_, T_).w0 == 1.0;
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const double c = constant(target_from_, target_to_, i).value;
    const double f = constant(far_from_, far_to_, i).value;
    target_to_[i] = new_targets != nullptr ? new_targets[i] : last_.ch[i].target.value;
    far_to_[i] = far_end_to_zero ? 0.0 : last_.ch[i].far_end.value;
    // On the trajectory the constant has no weight yet, so it may start at its new value (and
    // must: a constant ramping while the weight moves too would compound the two slopes).
    target_from_[i] = on_trajectory_now ? target_to_[i] : c;
    far_from_[i] = on_trajectory_now ? far_to_[i] : f;
  }
}

void Program::hold_at_measured(const Sample& y) noexcept {
  // A new pressurisation holds where the configured far-end motion starts, whatever ran before.
  select(nullptr);
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    target_from_[i] = target_to_[i] = controlled_value(y.ch[i], channels_[i].controlled);
    if (far_end_[i] != nullptr) far_from_[i] = far_to_[i] = far_end_[i]->at(0.0).value;
  }
  tau_ = 0.0;
  tau_steps_ = 0;
  w_a_ = w_b_ = 0.0;
  s_ = T_ = 0.0;
  s_steps_ = 0;
}

void Program::start(const TestProfile* profile) noexcept {
  select(profile);
  tau_ = 0.0;
  tau_steps_ = 0;
  begin(1.0, blend_s_);
}

void Program::hold() noexcept {
  restart_constants(false, nullptr);
  begin(0.0, blend_s_);
}

void Program::resume() noexcept {
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    target_from_[i] = target_to_[i] = constant(target_from_, target_to_, i).value;
    far_from_[i] = far_to_[i] = constant(far_from_, far_to_, i).value;
  }
  begin(1.0, blend_s_);
}

void Program::stop() noexcept {
  std::array<double, kMaxChannels> targets{};
  for (std::size_t i = 0; i < channels_.size(); ++i) targets[i] = channels_[i].stop_target;
  restart_constants(true, targets.data());
  // The constant's raised cosine over T moving by D has its steepest slope pi D / (2 T):
  // T >= pi D / (2 rate) keeps the ramp within the configured rate.
  double length = blend_s_;
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const Channel& c = channels_[i];
    if (std::isfinite(c.stop_rate) && c.stop_rate > 0.0) {
      const double distance = std::abs(last_.ch[i].target.value - c.stop_target);
      length = std::max(length, 0.5 * std::numbers::pi * distance / c.stop_rate);
    }
  }
  begin(0.0, length);
}

void Program::evaluate(double dt_s, ReferenceSet& out) noexcept {
  const Weight w = blend_weight(w_a_, w_b_, s_, T_);
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    ChannelReference& r = out.ch[i];
    const Derivatives target = constant(target_from_, target_to_, i);
    const Derivatives far = constant(far_from_, far_to_, i);
    r.target = blend(reference_[i]->at(tau_), target, w);
    r.far_end = far_end_[i] != nullptr ? blend(far_end_[i]->at(tau_), far, w) : far;
  }
  last_ = out;
  tau_eval_ = tau_;
  // The trajectory's clock runs whenever it contributes to the reference.
  // Both clocks count steps: a sum of periods would drift from k * dt by rounding.
  if (w.w0 > 0.0 || w_b_ > 0.0) tau_ = static_cast<double>(++tau_steps_) * dt_s;
  if (s_ < T_) s_ = static_cast<double>(++s_steps_) * dt_s;
}

}  // namespace rig::rt
