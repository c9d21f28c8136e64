#pragma once
// AC servo motor + drive in speed mode, driving the EHA's pump (paper 002, sec. IV-A: a
// Yaskawa SGDM-50ADA servopack; the controller's output is the motor speed command omega).
//
// Speed loop: PI on the speed error, the way a servopack's speed loop is parameterised
// (Yaskawa Pn100 speed loop gain Kv in Hz, Pn101 integral time Ti in s):
//   T_m = clamp(kp e + ki I, +/- torque_limit),  e = omega_cmd - omega,  dI/dt = e,
//   kp = 2 pi Kv J,  ki = kp / Ti,
//   J domega/dt = T_m - T_load - B omega,  dtheta/dt = omega.
// With the load torque constant and unsaturated, the closed loop is J s^2 + kp s + ki: for
// Ti >> 1/(2 pi Kv) a first-order speed response with bandwidth Kv, and no steady error. The
// torque limit is the acceleration limit ((T_max - T_load) / J); the integrator stops while the
// torque is saturated in the direction the error pushes (conditional integration, no windup).
// The command is clamped to +/- speed_limit. Above overspeed_radps (an overrunning load can
// back-drive the pump past the limit) the drive latches an over-speed fault and removes the
// torque (coasts) until clear_fault(); disabled (not Operation Enabled) also coasts.

#include "rig/config.hpp"

namespace rig::sim {

struct ServoDriveParams {
  double inertia_kg_m2 = 0.0;  // rotor + coupling + pump
  double viscous_Nm_per_radps = 0.0;
  double torque_limit_Nm = 0.0;  // the drive's peak torque
  double speed_limit_radps = 0.0;
  double overspeed_radps = 0.0;      // > speed_limit_radps
  double speed_loop_gain_Hz = 40.0;  // Kv
  double integral_time_s = 0.02;     // Ti
};

struct ServoDriveState {
  double speed_radps = 0.0;
  double position_rad = 0.0;  // integrated motor angle (the motor encoder)
  double integral_rad = 0.0;  // integral of the speed error
};

class ServoDriveModel {
 public:
  explicit ServoDriveModel(const ServoDriveParams& params) noexcept;

  // Non-RT. Standstill at `state`, enabled, no fault, command zero.
  void reset(const ServoDriveState& state = {}) noexcept;

  // RT. Clamped to +/- speed_limit_radps; a non-finite command is taken as zero.
  void set_speed_command_radps(double omega) noexcept;
  // RT. Disabling removes the torque; enabling starts the integrator from zero.
  void set_enabled(bool enabled) noexcept;
  // RT. Clears the over-speed latch (it sets again at the next step if still over speed).
  void clear_fault() noexcept { overspeed_ = false; }

  [[nodiscard]] double speed_command_radps() const noexcept { return command_; }
  [[nodiscard]] bool enabled() const noexcept { return enabled_; }
  [[nodiscard]] bool overspeed() const noexcept { return overspeed_; }
  [[nodiscard]] double speed_radps() const noexcept { return state_.speed_radps; }
  [[nodiscard]] double position_rad() const noexcept { return state_.position_rad; }
  // Motor torque the loop applies at the current state, N m.
  [[nodiscard]] double torque_Nm() const noexcept { return motor_torque_Nm(state_); }
  [[nodiscard]] const ServoDriveState& state() const noexcept { return state_; }
  [[nodiscard]] const ServoDriveParams& params() const noexcept { return params_; }

  // RT. Time derivative of `s` under a load torque opposing positive speed (the pump's
  // D (P_H - P_R)); for an integrator that carries the drive in a larger state (EhaPlant).
  [[nodiscard]] ServoDriveState rates(const ServoDriveState& s,
                                      double load_torque_Nm) const noexcept;
  [[nodiscard]] double motor_torque_Nm(const ServoDriveState& s) const noexcept;
  // RT. Takes an integrated state as the drive's own and latches over-speed.
  void commit(const ServoDriveState& s) noexcept;
  // RT. Stand-alone integration (RK4, equal substeps <= max_step_s) under a constant load torque.
  void advance(double dt_s, double load_torque_Nm, double max_step_s) noexcept;

  // Fastest rates of the loop alone: 0.05 rad per step on sqrt(ki / J), 0.5 on (kp + B) / J.
  [[nodiscard]] double suggested_step_s() const noexcept;

 private:
  [[nodiscard]] double unsaturated_torque_Nm(const ServoDriveState& s) const noexcept;

  ServoDriveParams params_;
  double kp_;  // N m / (rad/s)
  double ki_;  // N m / rad
  ServoDriveState state_;
  double command_ = 0.0;
  bool enabled_ = true;
  bool overspeed_ = false;
};

// Keys: inertia_kg_m2, viscous_Nm_per_radps (0), torque_limit_Nm, speed_limit_radps,
// overspeed_radps (1.1 x speed_limit_radps), speed_loop_gain_Hz (40), integral_time_s (0.02).
// Calls r.done().
ServoDriveParams read_servo_drive(config::Reader& r);

}  // namespace rig::sim
