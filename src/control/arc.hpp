#pragma once
// `type: arc` — the adaptive robust controller paper 001 compares against (sec. IV-B-2, eqs.
// (25)-(26), after Yao's ARC), and `type: flc` — the same law with its adaptation off
// (Gamma = 0, sec. IV-B-3): one class, two registry entries.
//
//   controller:
//     type: arc                 # | flc (flc takes every key but gamma)
//     k1: 3.2e-4                # V/N, proportional feedback gain (see "k1" below)
//     epsilon: 5000             # V N, robust-term design parameter
//     delta_d_V: 0.5            # V, bound on the model residual |Delta~| of (25)
//     gamma: [5e-15, 2e-10, 1e-2, 1e-5]           # arc only
//     theta0: [3.3e-7, 2e-6, 11, 3.3e-4]
//     theta_min: [0, 0, 10, 0]
//     theta_max: [2e-6, 4e-5, 52, 0.01]
//     output_limit_V: 10
//
// Model (25): vartheta1 x1' = u - vartheta^T varphi + vartheta1 x1d' - vartheta2 z1 + Delta~,
// varphi = [x1d', x1d, yd', yd''] (force_model_001.hpp), z1 = x1 - x1d.
// Law (26): u = vartheta^^T varphi - k1 z1 - h / (4 epsilon) z1, and
//   vartheta^' = Proj(Gamma tau),  tau = -varphi z1   (from V = vartheta1 z1^2 / 2 + ...)
// with Yao's discontinuous Proj (projection.hpp), forward Euler, then clamped so that a
// discrete step never leaves the box.
// h: the paper asks for h >= ||vartheta_M||^2 ||varphi||^2 + delta_d^2. That product of norms
// mixes units (V/N times m/s, ...) and, with x1d ~ 1e4 N beside yd' ~ 1e-2 m/s, is ~1e11 V^2,
// useless as a gain. What the robust term has to dominate is |vartheta~^T varphi + Delta~|,
// which is bounded by sum_i vartheta_M,i |varphi_i| + delta_d; we use
//   h = (sum_i vartheta_M,i |varphi_i|)^2 + delta_d^2,   vartheta_M = vartheta_max - vartheta_min
// (dimensionally V^2), which satisfies the same inequality z1 (-h z1 / (4 eps) + w) <= eps for
// every |w|^2 <= h, so Yao's robust-performance argument is unchanged.
// "k1 = 1" (sec. IV): with u in volts and z1 in newtons that is 1 V/N, a loop pole at
// k1 / vartheta1 = 1.5e6 rad/s, unstable at any sampling rate a PC reaches; the paper says
// "other controller parameters in FLC and ARC are correspondingly identical" with APRISE, so
// we use APRISE's proportional gain kr = 3.2e-4 V/N as the default k1.

#include <array>
#include <memory>
#include <span>
#include <string_view>

#include "control/force_model_001.hpp"
#include "control/projection.hpp"
#include "rig/config.hpp"
#include "rig/control/controller.hpp"
#include "rig/control/factory.hpp"

namespace rig::control {

struct ArcParams {
  double k1 = 3.2e-4;       // V/N
  double epsilon = 5000.0;  // V N
  double delta_d_V = 0.5;
  Theta gamma = Theta::Zero();  // zero for flc
  Theta theta0 = Theta::Zero();
  Box<4> box;
  double output_limit_V = 10.0;
  bool adaptive = true;  // false: flc
};

// `adaptive` = false reads the flc keys (no gamma) and sets Gamma = 0.
ArcParams read_arc_params(config::Reader& r, const ChannelContext& channel, bool adaptive);

class Arc final : public Controller {
 public:
  explicit Arc(const ArcParams& params) noexcept;

  [[nodiscard]] std::string_view type() const noexcept override {
    return p_.adaptive ? "arc" : "flc";
  }
  void reset(const ChannelSample& y) noexcept override;
  [[nodiscard]] StepStatus step(const StepInput& in, ChannelCommand& out) noexcept override;
  [[nodiscard]] std::span<const std::string_view> internal_names() const noexcept override;
  void internals(std::span<double> out) const noexcept override;

  // The estimate the next step will use.
  [[nodiscard]] const Theta& theta() const noexcept { return theta_; }
  // h of eq. (26) at regressor varphi.
  [[nodiscard]] double h(const Theta& reg) const noexcept;

 private:
  ArcParams p_;
  Theta theta_;
  std::array<double, 7> internals_{};
};

std::unique_ptr<Controller> make_arc(config::Reader& r, const ChannelContext& channel);
std::unique_ptr<Controller> make_flc(config::Reader& r, const ChannelContext& channel);

}  // namespace rig::control
