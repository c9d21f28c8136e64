#pragma once
// `type: pid` — the PID of commercial servo-hydraulic controllers, with the additions that make
// it usable on a load simulator: reference and far-end velocity feed-forward, and load-pressure
// (delta-P) stabilising feedback.
//
//   controller:
//     type: pid
//     kp: 5e-5                  # V/N (V/m for a position loop)
//     ki: 1e-3                  # V/(N s)
//     kd: 0                     # V/(N/s), on the measurement
//     derivative_filter_Hz: 100 # (0, Nyquist]
//     anti_windup_gain: 1000    # Kt, 1/s, Kt * period_s <= 1; 0 = off; default 1/period_s
//     integrator_limit_V: 10    # default output_limit_V
//     output_limit_V: 10        # default and maximum: the channel's valve limit
//     kff: 0                    # V/(N/s) of the reference rate
//     velocity_ff: 0            # V/(m/s) of the far-end velocity (paper 001 VPID, paper 003)
//     delta_p_gain: 1e-6        # V/Pa of P_L = p_A - p_B, subtracted
//     delta_p_highpass_Hz: 10   # 0 = static
//
// Units. The error is e = r.target.value - y, where y is force_N or position_m according to
// ChannelContext::controlled, so kp is in V/N for a force loop and V/m for a position loop
// ("unit" below means N or m); ki in V/(unit s), kd in V/(unit/s).
//
// Discrete law, one step with T = StepInput::dt_s (backward Euler throughout, see first_order.hpp):
//   p_V   = kp e_k
//   I_k   = clamp(I_{k-1}' + ki e_k T, +/- integrator_limit_V)    (I' = after back-calculation)
//   d_V   = -kd D_k,  D_k = tau/(tau+T) D_{k-1} + (y_k - y_{k-1})/(tau+T),
//           tau = 1/(2 pi derivative_filter_Hz)
//   ff_V  = kff r.target.d1 + velocity_ff r.far_end.d1
//   dp_V  = delta_p_gain H_k,   H_k = P_L (static) or its first-order high-pass (backward Euler)
//   unsaturated_V = p_V + I_k + d_V + ff_V - dp_V;   valve_V = clamp(unsaturated_V, +/- limit)
//   I_k'  = clamp(I_k + min(Kt T, 1) (valve_V - unsaturated_V), +/- integrator_limit_V)
//
// Derivative on the measurement, not on e: for a constant reference d(e)/dt = -dy/dt, but a step
// in r would put an impulse of kd * step / (tau + T) volts into one sample (the "derivative
// kick") and slam the spool; differentiating y alone leaves only the response to motion.
//
// Anti-windup by back-calculation (Astrom & Murray, Feedback Systems, 10.4): the continuous law
// dI/dt = ki e + Kt (valve_V - unsaturated_V) with Kt = anti_windup_gain [1/s], Kt = 1/Tt.
// While saturated the integrator is pulled back so the unsaturated output tracks the limit with
// time constant Tt; Kt T = 1 (the default, Kt = 1/period_s) re-seats it exactly on the limit in
// one sample, Kt = 0 disables anti-windup. Kt T > 1 would overshoot the correction and is
// rejected. integrator_limit_V additionally bounds the integrator on its own (paper 003's PID has
// such an "integral limit" of 200, units not stated); it defaults to the output limit.
//
// Feed-forward, as the papers use it:
//  - Paper 001's VPID ("PID with velocity synchronisation", Fig. 3, baseline 4): the EHLS valve
//    gets, besides the PID on the force error M_r - M_f, the velocity command of the motion
//    actuator (the d/dt of its displacement command theta_r) times a "synchronisation
//    coefficient", 1 in their tests (with kp 0.1, ki 0.05, kd 0 in their normalised units). The
//    point: the loading cylinder is driven to follow the far end so the valve itself supplies
//    the flow A_p * xdot_far the motion would otherwise draw from the oil column as extraneous
//    force. Here that is `velocity_ff` times r.far_end.d1 (the commanded, analytic far-end
//    velocity, as in Fig. 3, not the noisy estimate). The ideal gain is A_p / K_q in V/(m/s)
//    (K_q = valve flow gain, m^3/(s V)), which is what a synchronisation coefficient of 1 means
//    once both commands are scaled to volts; for paper 000's rig A_p / K_q = 25.7 V/(m/s).
//    The sign depends on how far_end_position is measured: positive if it is measured along the
//    same axis as the piston position (far end moving +x unloads the specimen, the piston must
//    follow +x); paper 000 writes F_L = k_f (x_f + x_p), i.e. opposite axes, a negative gain.
//  - Paper 003's "PID based on velocity feed-forward" (Section 4, P 0.036 / I 0.003 / D 0.01,
//    feed-forward coefficient 0.081 resp. 0.076, integral limit 200) feeds the testing system's
//    velocity (0.01 m/s) forward the same way; their units are not stated, so their numbers do
//    not transfer, only the structure: velocity_ff again.
//  - kff [V/(unit/s)] feeds r.target.d1 forward: in a force loop the valve must deliver the flow
//    that changes the force at dF/dt, A_p dF/dt / (K_q K_e), so kff = A_p / (K_q K_e) cancels the
//    lag of the integrating plant (K_e: series stiffness of oil column and specimen).
//
// Delta-P feedback (the "delta-P"/"S" stabilisation of MTS and Instron controllers): the force
// loop of a stiff specimen is an integrator in series with the lightly damped mass/oil-column
// mode (omega_n = sqrt((k_s + K_h)/m), zeta ~ B_p / (2 sqrt((k_s + K_h) m)), 0.015 for paper
// 000's rig). Subtracting delta_p_gain * P_L from the command makes the valve behave like one
// with a large flow-pressure coefficient K_c = K_q * delta_p_gain, which damps the mode the way
// leakage would, without its power loss. At steady state P_L = F/A_p, so a static delta-P
// term is also extra force feedback that the integrator must overcome; the high-pass
// (`delta_p_highpass_Hz` > 0, below the resonance) keeps only the dynamic part so it damps the
// resonance without fighting the steady force.
//
// Tuning for paper 000's rig (Table 1: A_p 1.88e-3 m^2, Q_r 38 L/min at 10 V and P_r 6 MPa,
// P_s 8 MPa, m_p 500 kg, V_t 0.38e-3 m^3, beta_e 6.9e8 Pa, B_p 7500 N s/m) on a stiff specimen
// k_s = 1e8 N/m (force loop):
//   K_q = Q_r/10 V * sqrt(P_s/P_r) = 7.3e-5 m^3/(s V) (no load);  K_h = 4 beta_e A_p^2/V_t
//   = 2.6e7 N/m; K_e = k_s K_h/(k_s + K_h) = 2.0e7 N/m; omega_n = sqrt((k_s+K_h)/m_p) = 500 rad/s
//   (80 Hz). Below the mode F/u = K_v/s with K_v = K_q K_e/A_p = 7.9e5 N/(V s), so with a P term
//   the crossover is omega_c = kp K_v. Gain margin of K/(s (s^2/w^2 + 2 z s/w + 1)) is 1 at
//   K = 2 zeta omega_n, which with B_p as the only damping is B_p/m_p = 15 rad/s:
//   kp < 1.9e-5 V/N without damping aids (omega_c < 15 rad/s: sluggish). An eigenvalue check of
//   this linear model with a 1.5 ms loop delay (ZOH + one sample, Pade) and no valve dynamics
//   agrees: kp_max ~ 2-3e-5 V/N at delta_p_gain 0; with delta_p_gain = 1e-6 V/Pa (10 V per
//   10 MPa; K_c = 7e-11 m^3/(s Pa)) high-passed at 10 Hz, kp_max ~ 1-2e-4 V/N and the mode's
//   damping at kp = 5e-5 rises from 0.01 to 0.08 (a stiff specimen limits what delta-P can do:
//   P_L is mostly F/A_p there). Suggested start: without delta-P kp = 1e-5 V/N, ki = 2e-4
//   V/(N s); with delta-P kp = 5e-5 V/N, ki = 1e-3 V/(N s), kd = 0, and raise kp only while the
//   telemetry shows no ringing near 80 Hz. Paper 000's experimental PI (Kp 0.0012, KI 0.03) is
//   unstable in this model on 1e8 N/m (poles at +277 +/- 501j); its force-sensor stiffness is not
//   given, and read as V/kN (1.2e-6 V/N, 3e-5 V/(N s)) the same numbers are stable but slow.

#include <array>
#include <memory>
#include <span>
#include <string_view>

#include "control/first_order.hpp"
#include "rig/config.hpp"
#include "rig/control/controller.hpp"
#include "rig/control/factory.hpp"

namespace rig::control {

struct PidGains {
  double kp = 0.0;  // V/unit
  double ki = 0.0;  // V/(unit s)
  double kd = 0.0;  // V/(unit/s), on the measurement
  double derivative_filter_Hz = 100.0;
  double anti_windup_gain = 1000.0;  // Kt, 1/s; Kt * dt <= 1
  double output_limit_V = 10.0;
  double integrator_limit_V = 10.0;
  double kff = 0.0;                  // V/(unit/s) of r.target.d1
  double velocity_ff = 0.0;          // V/(m/s) of r.far_end.d1
  double delta_p_gain = 0.0;         // V/Pa of P_L
  double delta_p_highpass_Hz = 0.0;  // 0 = static delta-P feedback
};

// Reads the keys above (defaults: derivative_filter_Hz 100, anti_windup_gain 1/period_s,
// output_limit_V and integrator_limit_V the channel's valve limit, all others 0). Non-RT.
PidGains read_pid_gains(config::Reader& r, const ChannelContext& channel);

class Pid final : public Controller {
 public:
  // The command goes to the actuator's field (valve_V or drive_speed_radps; the gains and limits
  // are then in volts or rad/s per unit of the controlled variable).
  Pid(const PidGains& gains, ControlledVariable controlled, Actuator actuator = Actuator::valve);

  [[nodiscard]] std::string_view type() const noexcept override { return "pid"; }
  void reset(const ChannelSample& y) noexcept override;
  // Returns error, leaving every state untouched, when an input it uses is non-finite or marked
  // invalid (the controlled signal; both chamber pressures when delta_p_gain != 0) or dt <= 0.
  [[nodiscard]] StepStatus step(const StepInput& in, ChannelCommand& out) noexcept override;
  [[nodiscard]] std::span<const std::string_view> internal_names() const noexcept override;
  [[nodiscard]] std::uint32_t feedbacks() const noexcept override {
    return g_.delta_p_gain != 0.0 ? signal_bit(Signal::pressure_a) | signal_bit(Signal::pressure_b)
                                  : 0u;
  }
  void internals(std::span<double> out) const noexcept override;
  // Bumpless takeover (controller.hpp). The filters restart at y (so the first step sees no
  // derivative or high-pass transient), and that step back-calculates its integrator from the
  // command it must continue: I = last_output - (p_V + d_V + ff_V - dp_V) with this step's
  // terms under the new gains, clamped to +/- integrator_limit_V instead of accumulating
  // ki e T. The first command equals last_output unless that clamp or the new output limit
  // binds; from the second step on the law is the ordinary one.
  [[nodiscard]] bool bumpless_capable() const noexcept override { return true; }
  void bumpless_from(double last_output, const ChannelSample& y,
                     const ChannelReference& ref) noexcept override;

  [[nodiscard]] double integrator_V() const noexcept { return integrator_V_; }

 private:
  enum Internal : std::size_t { kP, kI, kD, kFf, kDp, kUnsaturated, kCount };

  PidGains g_;
  ControlledVariable controlled_;
  Actuator actuator_;
  FilteredDerivative derivative_;
  Highpass delta_p_highpass_;
  double integrator_V_ = 0.0;
  bool primed_ = false;            // filters seeded with a finite measurement since reset
  bool bumpless_pending_ = false;  // the next step continues bumpless_output_V_
  double bumpless_output_V_ = 0.0;
  std::array<double, kCount> internals_{};
};

std::unique_ptr<Controller> make_pid(config::Reader& r, const ChannelContext& channel);

}  // namespace rig::control
