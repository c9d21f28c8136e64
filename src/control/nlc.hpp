#pragma once
// `type: nlc` — paper 004's near input-output linearising force controller (Section 3,
// eqs. (8)-(18)), and its load-force variant (Section 3.3, eqs. (19)-(22)).
//
//   controller:
//     type: nlc
//     variant: pressure_force   # | load_force
//     k0: 750                   # 1/s, pole of the force error dynamics (17) (k1 of (22))
//     sign: previous            # | exact: how sgn(i_v) in eq. (18) is resolved, see below
//     offset_current_mA: 0      # i_voff (eq. 1), added to the law's net command
//     output_limit_V: 10
//     # the nominal model (Table 1), see nlc_model.hpp:
//     area_m2: 5.08e-4
//     volume_b_m3: 40.48e-6     # chamber b = our A
//     volume_t_m3: 34.42e-6     # chamber t = our B
//     bulk_modulus_Pa: 8.5e8
//     leakage_m3_per_s_Pa: 5e-13
//     valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75
//     rated_current_mA: 62      # the current of +/-rated_V (10 V)
//     supply_Pa: 13.85e6
//     return_Pa: 0.101e6
//     # load_force only:
//     mass_kg: 5.7
//     specimen_stiffness_N_per_m: 5e6
//     friction: {viscous_Ns_per_m: 300, coulomb_N: 30, smoothing_velocity_mps: 1e-3}
//
// Controlled force. `pressure_force` (the paper's NLC) tracks r.target with the pressure force
// F_p = A_p (p_a - p_b) (eq. 30 with b = A, t = B); the rig's metrics compare r.target with the
// load cell (y.force_N), which differs by friction and inertia (eq. 19): at rest by less than
// the static friction. `load_force` tracks the load-cell force F_L = y.force_N itself.
//
// Law (eq. 18): i = i_voff + (dF_d/dt - k0 (F_p - F_d) - f_F) / g_F(sgn(i - i_voff)), with
// f_F, g_F of eqs. (12)-(13) at the measured x_p, v_p (the 30 Hz velocity estimate, as the
// paper's filtered LVDT derivative) and p_L, and dF_d/dt the reference's analytic derivative.
// Since g_F > 0 wherever the valve can move the force, sgn(i - i_voff) = sgn(numerator): the
// equation has exactly one solution. `sign: previous` is the paper's digital implementation (the
// sign of the previous net command; the numerator's on the first step, when that is 0);
// `sign: exact` uses the numerator's sign of the same step. Where g_F = 0 (|p_L| >= p_S - p_R
// against the flow) the command is the limit in the numerator's direction.
// mA -> V: i_voff [V] = offset_current_mA * rated_V / rated_current_mA.
//
// Load-force variant. Differentiating eq. (19) (g drops out) and using (11):
//   dF_L/dt = f_F + g_F i - dF_f/dt - m_p x_p'''                                        (20)
// so the law that gives (22) is
//   i = (dF_L,d/dt - k1 (F_L - F_L,d) - f_F + dF_f/dt + m_p x_p''') / g_F               (21)
// (the extraction prints "- dF_f/dt - m_p x'''", which contradicts (20): the terms must cancel).
// Estimates: x''' and dF_f/dt cannot be measured; differentiating y twice more is noise, and
// any estimate built from measured F_p - F_L (= F_f + m a by (19)) feeds the specimen mode back
// positively. They are taken along the desired motion instead: with F_L = k_s (x_p - x_far),
// x_d = x_far + F_L,d / k_s, so x_d''' = r.far_end.d3 + F_L,d''' / k_s and, with the smoothed
// friction F_f = B v + F_c tanh(v / v_s), dF_f/dt = (B + F_c / v_s sech^2(v_d / v_s)) a_d.
// Stability: a Routh check on m s^3 + c s^2 + k_s s + k1 k_s (F_p tracked ideally, F_L reached
// through the specimen mode) suggests k1 < c / m_p (~105 1/s on config/rigs/paper004.yaml).
// That bound is conservative: the pressure loop does not track ideally and the specimen's
// damping, friction and the oil column add phase margin; on the sim the variant tracks a 5 Hz
// sine stably at k1 = 750 (tests/integration/nlc_load_force_test.cpp). The paper does not pursue
// the variant experimentally.

#include <array>
#include <memory>
#include <span>
#include <string_view>

#include "control/nlc_model.hpp"
#include "rig/config.hpp"
#include "rig/control/controller.hpp"
#include "rig/control/factory.hpp"

namespace rig::control {

enum class NlcVariant : unsigned char { pressure_force, load_force };
enum class NlcSign : unsigned char { previous, exact };

struct NlcFriction {
  double viscous_Ns_per_m = 0.0;
  double coulomb_N = 0.0;
  double smoothing_velocity_mps = 1e-3;
};

struct NlcParams {
  NlcModel model;
  NlcVariant variant = NlcVariant::pressure_force;
  NlcSign sign = NlcSign::previous;
  double k0 = 750.0;      // 1/s
  double offset_V = 0.0;  // i_voff in volts
  double output_limit_V = 10.0;
  double mass_kg = 0.0;                     // load_force only
  double specimen_stiffness_N_per_m = 0.0;  // load_force only
  NlcFriction friction;                     // load_force only
};

NlcParams read_nlc_params(config::Reader& r, const ChannelContext& channel);

class Nlc final : public Controller {
 public:
  explicit Nlc(const NlcParams& params) noexcept : p_(params) {}

  [[nodiscard]] std::string_view type() const noexcept override { return "nlc"; }
  void reset(const ChannelSample& y) noexcept override;
  // Returns error (state untouched) when a used signal is non-finite or invalid.
  [[nodiscard]] StepStatus step(const StepInput& in, ChannelCommand& out) noexcept override;
  [[nodiscard]] std::span<const std::string_view> internal_names() const noexcept override;
  [[nodiscard]] std::uint32_t feedbacks() const noexcept override {
    return p_.variant == NlcVariant::load_force ? kPistonStateSignals | signal_bit(Signal::force)
                                                : kPistonStateSignals;
  }
  void internals(std::span<double> out) const noexcept override;

  // The sign of the last net command (i - i_voff): -1, 0 (after reset) or +1.
  [[nodiscard]] double previous_sign() const noexcept { return previous_sign_; }

 private:
  enum Internal : std::size_t { kForce, kError, kF, kG, kV, kNet, kSign, kCount };

  NlcParams p_;
  double previous_sign_ = 0.0;
  std::array<double, kCount> internals_{};
};

std::unique_ptr<Controller> make_nlc(config::Reader& r, const ChannelContext& channel);

}  // namespace rig::control
