#pragma once
// `type: adaptive_nn` — paper 003's adaptive multilayer-NN backstepping force controller with
// symmetric time-varying barrier Lyapunov functions (Chen et al., Actuators 2024, sec. 3), for
// a single-rod cylinder. The law and its re-derivation are in adaptive_nn_law.hpp, the networks
// and adaptation laws in nn_layer.hpp, the bounds k_bi(t) in symmetric_blf.hpp.
//
//   controller:
//     type: adaptive_nn
//     force_unit_N: 1000        # the paper's force unit (kN): bounds, gains and weights use it
//     k: [30, 150, 400]         # k1 [1/s], k2 [1/s], k3 [1/s] (not given in the paper)
//     o: [0.35, 0.3, 0.4]       # sec. 4.1 (4.2: 0.55, 0.42, 0.35)
//     gamma: [0.3, 0.3, 0.3]    # sec. 4.1 (4.2: 0.2 each)
//     a: [0.3, 0.5, 0.4]        # sec. 4.1 (4.2: 0.3, 0.35, 0.35)
//     f_gain: 2.5               # F_i = 2.5 I (4.2: 2)
//     gamma_gain: 1.5           # Gamma_i = 1.5 I (4.2: 2)
//     initial_weights: {w1: 1.16, v1: [2], w2: 0.6, v2: [7], w3: 0.91, v3: [9]}
//     bounds: {kb1: <bound>, kb2: <bound>, kb3: <bound>}   # symmetric_blf.hpp
//     model: {area_a_m2, area_b_m2, volume_a_m3, volume_b_m3, bulk_modulus_Pa,
//             leakage_m3_per_s_Pa: 0, mass_kg, viscous_Ns_per_m, stiffness_N_per_m,
//             coulomb_N: 0, smoothing_velocity_mps: 0.001}
//     valve: {rated_flow_L_per_min, rated_drop_Pa, supply_Pa, return_Pa, rated_V}
//     coupling: 1              # scale on the BLF cross-term cancellations, [0, 1]
//     output_limit_V: 10
//
// Signals. x1 = force_N, x2 = velocity_mps (the channel's velocity estimate), x3 = A_a p_a - A_b
// p_b with p_a the rodless chamber (the sim's chamber A, config/rigs/paper003.yaml), x_L =
// position_m; x_R and its derivatives are the commanded far-end motion r.far_end (the "testing
// system" of the paper), on the piston's axis, so F_s = K (x_L - x_R) as in the sim.
//
// Output. The paper's u is a servo-valve voltage (its Fig. 5: 1.5-4 V). Here u is valve_V
// directly: psi(u) is built from the per-land valve coefficient of control::ValveModel in
// m^3/s per V per sqrt(Pa), so one volt of u is one volt of valve_V; saturated at
// output_limit_V.
//
// Weights. sigma-modification (o_i, gamma_i) keeps them bounded (nn_layer.hpp); reset() puts
// back W_hat(0), V_hat(0) and starts the bounds' clock again (t = 0 at the first step after
// arming). A weight that comes out non-finite makes step() return error (the loop faults).
//
// Constraint. Internals z1_over_kb, z2_over_kb, z3_over_kb = z_i / k_bi(t);
// `constraint_violated` latches to 1 the first cycle any |z_i| >= k_bi (cleared by reset());
// beyond 0.99 k_bi the BLF terms use z_i held at 0.99 k_bi, so they stay finite.

#include <array>
#include <memory>
#include <span>
#include <string_view>

#include "control/adaptive_nn_law.hpp"
#include "control/symmetric_blf.hpp"
#include "control/valve_model.hpp"
#include "rig/config.hpp"
#include "rig/control/controller.hpp"
#include "rig/control/factory.hpp"

namespace rig::control {

struct AdaptiveNnConfig {
  AdaptiveNnModel model;
  ValveModel valve;
  std::array<AdaptiveNnStepGains, 3> gains{};
  std::array<SymmetricBound, 3> bounds{};
  AdaptiveNnNets initial;
  double output_limit_V = 10.0;
};

// Reads the keys above (calls r.done()). Non-RT. Reports a position-controlled channel.
AdaptiveNnConfig read_adaptive_nn_config(config::Reader& r, const ChannelContext& channel);

class AdaptiveNn final : public Controller {
 public:
  explicit AdaptiveNn(const AdaptiveNnConfig& config);

  [[nodiscard]] std::string_view type() const noexcept override { return "adaptive_nn"; }
  void reset(const ChannelSample& y) noexcept override;
  // Returns error, leaving every state untouched, when force, position or a chamber pressure is
  // invalid or non-finite, the reference is non-finite, dt <= 0, or the command or an updated
  // weight comes out non-finite.
  [[nodiscard]] StepStatus step(const StepInput& in, ChannelCommand& out) noexcept override;
  [[nodiscard]] std::span<const std::string_view> internal_names() const noexcept override;
  [[nodiscard]] std::uint32_t feedbacks() const noexcept override {
    return kPistonStateSignals | signal_bit(Signal::force);
  }
  void internals(std::span<double> out) const noexcept override;

  [[nodiscard]] bool constraint_violated() const noexcept { return violated_; }
  [[nodiscard]] std::string_view latched_warning() const noexcept override {
    return violated_ ? "some |z_i| reached its barrier k_bi(t): the state constraint did not hold"
                     : "";
  }
  [[nodiscard]] const AdaptiveNnNets& nets() const noexcept { return nets_; }
  [[nodiscard]] const AdaptiveNnConfig& config() const noexcept { return c_; }
  // Overwrites the current weights (tests: fault injection). Non-RT.
  void set_nets(const AdaptiveNnNets& nets) noexcept { nets_ = nets; }
  // The law's input at this measurement, in the paper's units (as step() builds it).
  [[nodiscard]] AdaptiveNnLawInput law_input(const StepInput& in,
                                             double t_since_arm_s) const noexcept;

 private:
  enum Internal : std::size_t {
    kZ1,
    kZ1OverKb,
    kZ2OverKb,
    kZ3OverKb,
    kAlpha1,
    kAlpha2,
    kNn1,
    kNn2,
    kNn3,
    kW3,
    kViolated,
    kCount
  };

  AdaptiveNnConfig c_;
  AdaptiveNnNets nets_;
  double t0_s_ = 0.0;
  bool started_ = false;
  bool violated_ = false;
  std::array<double, kCount> internals_{};
};

std::unique_ptr<Controller> make_adaptive_nn(config::Reader& r, const ChannelContext& channel);

}  // namespace rig::control
