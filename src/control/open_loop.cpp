#include "control/open_loop.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "control/output_limit.hpp"
#include "rig/reference.hpp"

namespace rig::control {

OpenLoop::OpenLoop(std::unique_ptr<Trajectory> waveform, double output_limit_V, Actuator actuator)
    : waveform_(std::move(waveform)), output_limit_V_(output_limit_V), actuator_(actuator) {}

void OpenLoop::reset(const ChannelSample& y) noexcept {
  (void)y;
  armed_ = false;
  waveform_V_ = 0.0;
}

StepStatus OpenLoop::step(const StepInput& in, ChannelCommand& out) noexcept {
  if (!std::isfinite(in.t_s)) return StepStatus::error;
  const double t_arm = armed_ ? t_arm_s_ : in.t_s;
  const double u = waveform_->at(in.t_s - t_arm).value;
  if (!std::isfinite(u)) return StepStatus::error;
  t_arm_s_ = t_arm;
  armed_ = true;
  waveform_V_ = u;
  command_of(out, actuator_) = saturate(u, output_limit_V_);
  return StepStatus::ok;
}

std::span<const std::string_view> OpenLoop::internal_names() const noexcept {
  static constexpr std::array<std::string_view, 1> kNames{"waveform_V"};
  return kNames;
}

void OpenLoop::internals(std::span<double> out) const noexcept {
  if (!out.empty()) out[0] = waveform_V_;
}

std::unique_ptr<Controller> make_open_loop(config::Reader& r, const ChannelContext& channel) {
  const double limit = read_output_limit(r, channel);
  config::Reader waveform = r.child("waveform");
  auto trajectory = reference::make(waveform);
  r.done();
  return std::make_unique<OpenLoop>(std::move(trajectory), limit, channel.actuator);
}

}  // namespace rig::control
