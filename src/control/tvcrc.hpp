#pragma once
// `type: tvcrc` — paper 000's time-varying-constraint robust controller (Zang et al., Symmetry
// 2021, sec. 3): backstepping on x = [F_L, piston velocity, P_L] with a barrier Lyapunov
// function that keeps the force error inside k_b(t), and two disturbance observers (DOs) for
// the velocity and load-pressure dynamics. The law is in tvcrc_law.hpp (with its derivation),
// the DOs in tvcrc_observer.hpp, the bound in barrier_bound.hpp.
//
//   controller:
//     type: tvcrc
//     kappa1: 190              # 1/s (paper sec. 4.1: 190, 100, 190)
//     kappa2: 100              # 1/s
//     kappa3: 190              # 1/s
//     lambda1: 0.001           # s, DO1 time constant (paper: 0.001)
//     lambda2: 0.0014285714    # s, DO2 time constant (paper: 1/700)
//     disturbance_observers: true   # false: "TVCRC without two DOs", d1_hat = d2_hat = 0
//     model:                   # nominal model the law inverts (required)
//       {area_m2, total_volume_m3, bulk_modulus_Pa, leakage_m3_per_s_Pa: 0, mass_kg,
//        viscous_Ns_per_m, sensor_stiffness_N_per_m}   # the last is k_f (eq. 1)
//     valve: {rated_flow_L_per_min, rated_drop_Pa, supply_Pa, return_Pa, rated_V}  # required
//     barrier: {kc_N: 3000, kc_ripple_N: 300, kc_ripple_radps: 1, yd_scale_N: 1000}
//     output_limit_V: 10       # default the channel's valve limit
//
// Signals. x1 = force_N, x3 = load_pressure_Pa(); x2 = velocity_mps, the position-derived
// estimate of src/estimate (a state-variable filter, 30 Hz in config/sim.yaml). The other
// candidate, x2 = (F' - f1) / k_f from eq. (5)'s first row, needs the derivative of the force,
// whose noise k_f amplifies in the wrong direction (1/k_f times a force-rate noise of order
// noise_N / T), and it is a model inversion of the very stiffness the law relies on; the
// position derivative is independent of both. Its lag (2 x 1/(2 pi 30 Hz) = 11 ms at low
// frequency) is what limits kappa2; raise the filter cutoff when the position noise allows.
// The far-end velocity and its derivatives are the commanded analytic motion (r.far_end).
//
// Output. The law's Q_L (eq. 46) goes through the inverse of the nominal valve law (the sign-
// dependent square root, control::ValveModel) at the measured P_L, saturated at output_limit_V.
// DO2 is fed the flow the valve model says the saturated command delivers, so a saturated valve
// does not show up as a disturbance (observer wind-up).
//
// Constraint. Internal `z1_over_kb` = z1 / k_b; `constraint_violated` latches to 1 the first
// cycle |z1| >= k_b (cleared by reset()); beyond |z1| = 0.99 k_b the barrier term is held finite
// (tvcrc_law.hpp) so a violation never produces a non-finite command.
//
// Internal d1_hat_N is m_p d1_hat: the sim's d1 hook is in newtons (hal/sim/plant.hpp).

#include <array>
#include <memory>
#include <span>
#include <string_view>

#include "control/barrier_bound.hpp"
#include "control/tvcrc_law.hpp"
#include "control/tvcrc_observer.hpp"
#include "control/valve_model.hpp"
#include "rig/config.hpp"
#include "rig/control/controller.hpp"
#include "rig/control/factory.hpp"

namespace rig::control {

struct TvcrcConfig {
  TvcrcGains gains;
  double lambda1_s = 0.001;
  double lambda2_s = 1.0 / 700.0;
  bool disturbance_observers = true;
  TvcrcModel model;
  ValveModel valve;
  BarrierBound barrier;
  double output_limit_V = 10.0;
};

// Reads the keys above (calls r.done()). Non-RT. Reports a position-controlled channel.
TvcrcConfig read_tvcrc_config(config::Reader& r, const ChannelContext& channel);
TvcrcModel read_tvcrc_model(config::Reader& r);

class Tvcrc final : public Controller {
 public:
  explicit Tvcrc(const TvcrcConfig& config);

  [[nodiscard]] std::string_view type() const noexcept override { return "tvcrc"; }
  // Re-initialises both DOs at the measured state (d1_hat = d2_hat = 0) and clears the latch.
  void reset(const ChannelSample& y) noexcept override;
  // Returns error, leaving every state untouched, when force, position (velocity) or a chamber
  // pressure is invalid or non-finite, the reference is non-finite, dt <= 0, or the command
  // comes out non-finite.
  [[nodiscard]] StepStatus step(const StepInput& in, ChannelCommand& out) noexcept override;
  [[nodiscard]] std::span<const std::string_view> internal_names() const noexcept override;
  [[nodiscard]] std::uint32_t feedbacks() const noexcept override {
    return kPistonStateSignals | signal_bit(Signal::force);
  }
  void internals(std::span<double> out) const noexcept override;

  [[nodiscard]] bool constraint_violated() const noexcept { return violated_; }
  [[nodiscard]] std::string_view latched_warning() const noexcept override {
    return violated_ ? "|z1| reached the barrier k_b(t): the output constraint did not hold" : "";
  }
  [[nodiscard]] double d1_hat() const noexcept { return d1_hat_; }  // m/s^2
  [[nodiscard]] double d2_hat() const noexcept { return d2_hat_; }  // Pa/s
  [[nodiscard]] const TvcrcConfig& config() const noexcept { return c_; }

 private:
  enum Internal : std::size_t {
    kZ1,
    kKb,
    kZ1OverKb,
    kAlpha1,
    kZ2,
    kAlpha2,
    kZ3,
    kD1Hat,
    kD2Hat,
    kLoadFlow,
    kViolated,
    kCount
  };
  struct State {
    double x1 = 0.0, x2 = 0.0, x3 = 0.0;
  };
  [[nodiscard]] double velocity_model(const State& s) const noexcept;            // g2 x3 + f2
  [[nodiscard]] double pressure_model(const State& s, double q) const noexcept;  // g3 q + f3

  TvcrcConfig c_;
  DisturbanceObserver do1_;
  DisturbanceObserver do2_;
  State prev_;
  double q_applied_prev_ = 0.0;  // m^3/s the valve model delivers at the last command
  double d1_hat_ = 0.0;
  double d2_hat_ = 0.0;
  bool primed_ = false;
  bool violated_ = false;
  std::array<double, kCount> internals_{};
};

std::unique_ptr<Controller> make_tvcrc(config::Reader& r, const ChannelContext& channel);

}  // namespace rig::control
