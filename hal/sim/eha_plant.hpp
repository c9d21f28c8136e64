#pragma once
// One pump-controlled EHA (paper 002, sec. II) integrated on a fixed step together with its
// servo drive: the speed command goes to the drive's speed loop (sim/servo_drive_model.hpp),
// whose motor turns the pump against the pressure torque D (P_H - P_R).
//
// State: y (m, +extends), y' (m/s), P_H, P_R (Pa abs), motor speed omega (rad/s), motor angle
// (rad), speed-loop integral. Hydraulics: sim/eha_circuit.hpp (eqs. (2)-(4)). Mechanics,
// eq. (1) with friction and end stops added:
//   m y'' = P_H A_H - P_R A_R - F_fric(y') + F_stop(y, y') - F
// F_fric = viscous b y' + Coulomb/Stribeck level * tanh(y' / v_eps) (sim/mechanics.hpp: tanh
// in place of sgn so that RK4 sees a smooth if steep law). F_stop: penalty spring + damper at
// +/- stroke/2 (sim/mechanics.hpp end_stop_force; default stiffness 10 x the oil columns').
// F, the external load, positive opposing extension (eq. (1)'s sign: a compressive load on
// the rod), is the sum of a held value (set_external_force_N), a trajectory in t (set_load:
// paper 002's 0, 10 kN, 2.5 -> 11 -> 12 -> 8 kN) and a coupling (set_coupling: e.g. a second
// channel's force through a load cell), all evaluated at every RK4 stage.

#include <array>
#include <limits>
#include <memory>

#include "rig/trajectory.hpp"
#include "sim/eha_circuit.hpp"
#include "sim/eha_params.hpp"
#include "sim/servo_drive_model.hpp"

namespace rig::sim {

struct EhaState {
  double position_m = 0.0;
  double velocity_mps = 0.0;
  double pressure_head_Pa = 0.0;
  double pressure_rod_Pa = 0.0;
};

// NaN pressures mean "balanced": the lower chamber at the reservoir pressure, the other one
// carrying the initial load F0 (P_H A_H - P_R A_R = F0), as a circuit at rest with its check
// valves settles.
struct EhaInitial {
  double position_m = 0.0;
  double velocity_mps = 0.0;
  double pressure_head_Pa = std::numeric_limits<double>::quiet_NaN();
  double pressure_rod_Pa = std::numeric_limits<double>::quiet_NaN();
  double motor_position_rad = 0.0;
};

// A load force from outside the plant, evaluated at every RK4 stage. N, positive opposing
// extension. Must be RT-safe (noexcept, no allocation) and pure in its arguments over a step.
class ExternalForce {
 public:
  virtual ~ExternalForce() = default;
  [[nodiscard]] virtual double force_N(double t_s, double position_m,
                                       double velocity_mps) const noexcept = 0;
};

class EhaPlant {
 public:
  explicit EhaPlant(const EhaParams& params, const EhaInitial& initial = {});

  // Non-RT. Back to `initial` at t_s; the drive at standstill, enabled, command zero. The
  // balanced pressures use the load acting at (t_s, initial position).
  void reset(const EhaInitial& initial, double t_s = 0.0) noexcept;

  // The drive: speed command, enable, over-speed, encoder (the simulated CiA 402 drive's
  // motor). RT accessors, see ServoDriveModel.
  [[nodiscard]] ServoDriveModel& drive() noexcept { return drive_; }
  [[nodiscard]] const ServoDriveModel& drive() const noexcept { return drive_; }
  // RT. Shorthand for drive().set_speed_command_radps.
  void set_speed_command_radps(double omega) noexcept { drive_.set_speed_command_radps(omega); }

  // RT. Held load force from now on, N (added to the trajectory and the coupling).
  void set_external_force_N(double force_N) noexcept;
  // Non-RT. Load trajectory in the plant's time (null = none).
  void set_load(std::unique_ptr<Trajectory> load_N);
  // RT. Non-owning; null = none. The object must outlive its use by advance_to.
  void set_coupling(const ExternalForce* coupling) noexcept { coupling_ = coupling; }

  // RT. Integrates from time_s() to t_s with RK4 on equal substeps of at most max_step_s.
  // False (and stops) if the state becomes non-finite or t_s lies in the past.
  [[nodiscard]] bool advance_to(double t_s, double max_step_s) noexcept;

  [[nodiscard]] double time_s() const noexcept { return t_; }
  [[nodiscard]] const EhaState& state() const noexcept { return state_; }
  [[nodiscard]] const EhaParams& params() const noexcept { return params_; }
  // RT. External load F at the current time and state, N.
  [[nodiscard]] double load_force_N() const noexcept;
  // RT. Circuit flows at the current state (telemetry, tests).
  [[nodiscard]] EhaFlows flows() const noexcept;
  // RT. Hydraulic force on the piston P_H A_H - P_R A_R, N.
  [[nodiscard]] double hydraulic_force_N() const noexcept;

 private:
  using Vec = std::array<double, 7>;
  [[nodiscard]] Vec derivative(double t, const Vec& s) const noexcept;
  [[nodiscard]] double load_at(double t, double x, double v) const noexcept;
  void step(double h) noexcept;

  EhaParams params_;
  ServoDriveModel drive_;
  EhaState state_;
  double t_ = 0.0;
  double held_force_N_ = 0.0;
  std::unique_ptr<Trajectory> load_;
  const ExternalForce* coupling_ = nullptr;
};

}  // namespace rig::sim
