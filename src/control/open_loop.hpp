#pragma once
// `type: open_loop` — plays a valve-command waveform with the loop open, for identification
// (valve flow gain, oil-column mode, the grey-box least squares of paper 004 Appendix B):
//
//   controller:
//     type: open_loop
//     output_limit_V: 2          # optional, default the channel's valve limit
//     waveform: {type: chirp, ...}   # any rig::reference trajectory; its value is in V
//
// valve_V(t) = clamp(waveform(t - t_arm), +/- output_limit_V), where t_arm is the loop time of
// the first step after reset(), so the waveform always starts from its own t = 0 when armed.
// Measurements are not used: a failed sensor does not stop an identification run (the
// supervisor's limit detectors still do).

#include <array>
#include <memory>
#include <span>
#include <string_view>

#include "rig/config.hpp"
#include "rig/control/controller.hpp"
#include "rig/control/factory.hpp"
#include "rig/trajectory.hpp"

namespace rig::control {

class OpenLoop final : public Controller {
 public:
  OpenLoop(std::unique_ptr<Trajectory> waveform, double output_limit_V,
           Actuator actuator = Actuator::valve);

  [[nodiscard]] std::string_view type() const noexcept override { return "open_loop"; }
  void reset(const ChannelSample& y) noexcept override;
  // Returns error when t_s or the waveform's value is non-finite.
  [[nodiscard]] StepStatus step(const StepInput& in, ChannelCommand& out) noexcept override;
  [[nodiscard]] std::span<const std::string_view> internal_names() const noexcept override;
  void internals(std::span<double> out) const noexcept override;

 private:
  std::unique_ptr<Trajectory> waveform_;
  double output_limit_V_;  // in the actuator's unit
  Actuator actuator_;
  double t_arm_s_ = 0.0;
  bool armed_ = false;  // t_arm_s_ holds the time of the first step since reset
  double waveform_V_ = 0.0;
};

std::unique_ptr<Controller> make_open_loop(config::Reader& r, const ChannelContext& channel);

}  // namespace rig::control
