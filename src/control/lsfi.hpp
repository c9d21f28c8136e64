#pragma once
// `type: lsfi` — paper 004's linear state feedback with integral (Section 4.1, Fig. 3): the same
// measured states as the NLC (x_p, v_p, p_L, here as F_p = A_p p_L) plus the integral of the force
// error, with gains from pole placement on the Jacobian linearisation of the reduced model of
// Section 3.1 (eqs. (31), (32), (8), see nlc_model.hpp) at an operating force.
//
//   controller:
//     type: lsfi
//     integral_of: pressure_force     # | load_force: the force whose error is integrated
//     operating_force_N: 0            # linearisation point F_0 (specimen at rest under F_0)
//     poles:                          # 4 closed-loop poles, 1/s; {re, im} is a conjugate pair
//       - {re: -40}
//       - {re: -60}
//       - {re: -400, im: 1700}
//     output_limit_V: 10
//     mass_kg: 5.7
//     specimen_stiffness_N_per_m: 5e6
//     specimen_damping_Ns_per_m: 300
//     viscous_Ns_per_m: 300           # piston friction, linearised
//     # + the nominal model keys of nlc (area_m2 ... return_Pa, Table 1)
//
// Model (state xi = [x_p, v_p, F_p, z], input u = valve_V, far end at rest at 0):
//   x' = v,   m v' = F_p - k_s x - (c_s + B) v          (31), (32): F_L = k_s x + c_s v, F_f = B v
//   F_p' = f_F(x, v, p_L) + g_F(x, p_L, sgn u) u         (11)
//   z' = F - F_d,   F = F_p (pressure_force) or F_L (load_force)
// linearised at x_0 = F_0 / k_s, v_0 = 0, F_p0 = F_0 and the u_0 that holds it against leakage
// (F_p' = 0: u_0 = -f_F / g_F). The Jacobian of F_p' is taken by central differences of the
// model functions in the constructor. The law, in deviations from that point:
//   u = u_0 - K (xi - xi_0),    K by Ackermann's formula on the diagonally scaled (A, B).
//
// Poles. The open-loop poles on config/rigs/paper004.yaml (F_0 = 0) are the integrator at 0,
// the leakage/velocity pole at -6.8 1/s and the lightly damped hydraulic/specimen pair at
// -61 +/- 1716j 1/s (273 Hz, zeta 0.035). Paper 004 reports that ITAE or Bessel placements
// "resulted in a very oscillatory response ... for closed-loop bandwidth choices as small as
// 10 Hz": placing all poles fast demands large gains on x and v, which the 1 kHz loop, the 30 Hz
// velocity estimate and the unmodelled 100 Hz valve cannot deliver. So, as the paper does, only
// the near-axis poles are moved (integrator and leakage pole to -80 and -160 1/s in
// config/scenarios/paper004-*.yaml) and the hydraulic pair is left where it is.
//
// Anti-windup: the integral is held while the command is saturated in the direction it pushes.

#include <Eigen/Core>
#include <array>
#include <complex>
#include <memory>
#include <span>
#include <string_view>

#include "control/nlc_model.hpp"
#include "rig/config.hpp"
#include "rig/control/controller.hpp"
#include "rig/control/factory.hpp"

namespace rig::control {

enum class LsfiIntegral : unsigned char { pressure_force, load_force };

struct LsfiParams {
  NlcModel model;
  LsfiIntegral integral_of = LsfiIntegral::pressure_force;
  double operating_force_N = 0.0;
  std::array<std::complex<double>, 4> poles{};
  double output_limit_V = 10.0;
  double mass_kg = 0.0;
  double specimen_stiffness_N_per_m = 0.0;
  double specimen_damping_Ns_per_m = 0.0;
  double viscous_Ns_per_m = 0.0;
};

LsfiParams read_lsfi_params(config::Reader& r, const ChannelContext& channel);

// The linearised model and its operating point, as the constructor computes them.
struct LsfiDesign {
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  Eigen::Vector4d xi0 = Eigen::Vector4d::Zero();  // [x_0, 0, F_0, 0]
  double u0_V = 0.0;
  Eigen::RowVector4d k = Eigen::RowVector4d::Zero();
  bool ok = false;  // false: (A, B) not controllable, or non-finite gains
};

// Non-RT. Linearises and places the poles.
LsfiDesign design_lsfi(const LsfiParams& p);

class Lsfi final : public Controller {
 public:
  // Throws std::invalid_argument if the design fails (use make_lsfi for YAML errors instead).
  explicit Lsfi(const LsfiParams& params);

  [[nodiscard]] std::string_view type() const noexcept override { return "lsfi"; }
  void reset(const ChannelSample& y) noexcept override;
  [[nodiscard]] StepStatus step(const StepInput& in, ChannelCommand& out) noexcept override;
  [[nodiscard]] std::span<const std::string_view> internal_names() const noexcept override;
  [[nodiscard]] std::uint32_t feedbacks() const noexcept override {
    return p_.integral_of == LsfiIntegral::load_force
               ? kPistonStateSignals | signal_bit(Signal::force)
               : kPistonStateSignals;
  }
  void internals(std::span<double> out) const noexcept override;

  [[nodiscard]] const LsfiDesign& design() const noexcept { return d_; }

 private:
  enum Internal : std::size_t { kForce, kError, kIntegral, kUnsaturated, kCount };

  LsfiParams p_;
  LsfiDesign d_;
  double integral_Ns_ = 0.0;
  std::array<double, kCount> internals_{};
};

std::unique_ptr<Controller> make_lsfi(config::Reader& r, const ChannelContext& channel);

}  // namespace rig::control
