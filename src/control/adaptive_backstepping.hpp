#pragma once
// `type: adaptive_backstepping` — paper 002's adaptive backstepping position control of a
// pump-controlled EHA (Ahn, Nam, Jin, IEEE/ASME TMech 2014, sec. III). The command is the pump
// motor speed (drive channels only). The law, its derivation and the fixes to the extracted
// equations are in adaptive_backstepping_law.hpp.
//
//   controller:
//     type: adaptive_backstepping
//     k1: 10                   # 1/s (IV-B)
//     k3: 4                    # (IV-B), on the scaled g (see the law's scaling note)
//     k4: 5                    # (IV-B)
//     H_mps2: 2.5              # sup |d - d_hat|, d = -F/m (IV-B: H = 2.5, unit not given)
//     delta_mps: 0.4           # acceptable |z2| (IV-B); k2 = H / delta
//     sign_smoothing: sat      # sign (the paper) | sat (z34 / w clamped) | tanh (z34 / w)
//     sign_width_mps2: 1.0     # w, the boundary layer of the smoothed sign
//     Tg: [1, 1e-2, 0]         # (IV-B) diagonal, on the scaled a_g
//     Th1: 0.1                 # (IV-B)
//     Th2: [0, 10, 1e-3, 1e-4, 1e-3]   # (IV-B) diagonal, on the scaled a_h2
//     projection_fraction: 0.5 # (38)-(39): a_g1, a_g3 and a_h1 stay >= this x their nominal
//     load_compensation: none  # none (the paper) | measured_force: d_hat = -force_N / m
//     model:                   # the nominal model of eqs. (1)-(8), required
//       {area_a_m2, area_b_m2, volume_a_m3, volume_b_m3, bulk_modulus_Pa, mass_kg: 50,
//        leakage_m3_per_s_Pa (k_leakage + C_t), displacement_m3_per_rad,
//        check_flow_a_m3ps: 0, check_flow_b_m3ps: 0}     # Qv1, Qv2
//     output_limit_radps: ...  # default and maximum: the channel's drive speed limit
//
// What the paper leaves open, decided here:
//  - Units of the IV-B gains: not stated; they act on the estimates scaled by 1/(V01 V02),
//    where k3 is a rate (law header).
//  - (38) asks for positive lower bounds on a_g and a_h1 but gives no numbers. a_g1 = V01 V02,
//    a_g3 = 1 (scaled 1/g0) and a_h1 = a3 are positive by construction, so their bounds are a
//    fraction of the nominal. a_g2 = V02 A_H - V01 A_R has either sign depending on the
//    geometry (the slope of g at x1 = 0), so it is left unbounded.
//  - sign(z34) in w2 chatters at the loop rate; the default is its saturation over a boundary
//    layer (z34 is then held within about w of zero, instead of exactly at it). `sign` is the
//    paper's law.
//  - The d of (28) is unknown; x34d' uses d = d_hat (0 unless load_compensation is
//    measured_force, which also puts d_hat in x34d, see the law header for why a load needs it).
//  - Adaptation: forward Euler over StepInput::dt_s; a_h1's rate uses the applied (saturated)
//    command, the speed the pump actually received.
//
// Signals: x1 = position_m, x2 = velocity_mps (the position-derived estimate of src/estimate),
// x3 = pressure_a_Pa (head), x4 = pressure_b_Pa (rod); reference derivatives from
// r.target.d1..d3. Internals: z1_m, z2_mps, z34_mps2, omega1, omega2, omega_unsat_radps, g_hat,
// a_g1, a_g2, a_h1, a_h2_v (a5), a_h2_c (a8): the estimates scaled as in the law header.

#include <array>
#include <memory>
#include <span>
#include <string_view>

#include "control/adaptive_backstepping_law.hpp"
#include "rig/config.hpp"
#include "rig/control/controller.hpp"
#include "rig/control/factory.hpp"

namespace rig::control {

enum class LoadCompensation : unsigned char { none, measured_force };

struct AdaptiveBacksteppingConfig {
  AbModel model;
  AbGains gains;
  double projection_fraction = 0.5;
  LoadCompensation load = LoadCompensation::none;
  double output_limit_radps = 0.0;

  [[nodiscard]] AbBounds bounds() const noexcept;
};

// Reads the keys above (calls r.done()). Non-RT. Reports a force-controlled channel.
AdaptiveBacksteppingConfig read_adaptive_backstepping_config(config::Reader& r,
                                                             const ChannelContext& channel);
AbModel read_ab_model(config::Reader& r);

class AdaptiveBackstepping final : public Controller {
 public:
  explicit AdaptiveBackstepping(const AdaptiveBacksteppingConfig& config);

  [[nodiscard]] std::string_view type() const noexcept override { return "adaptive_backstepping"; }
  // Estimates back to the nominal model's.
  void reset(const ChannelSample& y) noexcept override;
  // Returns error, leaving every state untouched, when position, a chamber pressure (or the
  // force, with measured_force) is invalid or non-finite, the reference is non-finite, dt <= 0,
  // or the command or an estimate comes out non-finite.
  [[nodiscard]] StepStatus step(const StepInput& in, ChannelCommand& out) noexcept override;
  [[nodiscard]] std::span<const std::string_view> internal_names() const noexcept override;
  [[nodiscard]] std::uint32_t feedbacks() const noexcept override {
    return kPistonStateSignals |
           (c_.load == LoadCompensation::measured_force ? signal_bit(Signal::force) : 0u);
  }
  void internals(std::span<double> out) const noexcept override;

  [[nodiscard]] const AbEstimates& estimates() const noexcept { return est_; }
  [[nodiscard]] const AdaptiveBacksteppingConfig& config() const noexcept { return c_; }

 private:
  enum Internal : std::size_t {
    kZ1,
    kZ2,
    kZ34,
    kOmega1,
    kOmega2,
    kOmegaUnsat,
    kGHat,
    kAg1,
    kAg2,
    kAh1,
    kAh2V,
    kAh2C,
    kCount
  };

  AdaptiveBacksteppingConfig c_;
  AbBounds bounds_;
  AbEstimates est_;
  std::array<double, kCount> internals_{};
};

std::unique_ptr<Controller> make_adaptive_backstepping(config::Reader& r,
                                                       const ChannelContext& channel);

}  // namespace rig::control
