#pragma once
// One valve-controlled force-loading channel integrated on a fixed step: servovalve spool
// (2nd order), four-land orifice flows, two chamber pressures, piston + load mass on a specimen
// whose far end follows a prescribed motion.
//
// State: x (m), v (m/s), p_a, p_b (Pa abs), spool (fraction of rated stroke), spool rate (1/s).
//
// Disturbances (paper 000, sec. 2 eq. (5) and sec. 4.1). d1 enters the velocity dynamics and
// d2 the load-pressure dynamics:
//   m dv/dt = A_a p_a - A_b p_b - F_specimen - F_friction + d1            d1 in N
//   dP_L/dt = (4 beta / V_t) (Q_L - A v - C_tl P_L) + d2                  d2 in Pa/s
// The paper writes d1 as an acceleration, but its test cases (d1 = 800, 2000 sin 4 pi t) would
// then be 0.4-1 MN on its 500 kg piston, 25-60 x the rig's stall force P_s A_p = 15 kN, which no
// controller could reject with the 17 N errors it reports; as forces (N) they are plausible
// friction / structural-vibration levels. d2 = 5e7 Pa/s is, through V_t / (4 beta), a load-flow
// error of 0.41 L/min: a plausible leakage / flow-gain error, so d2 stays in Pa/s.
// In the two-chamber model d2 becomes the equivalent load flow dQ = d2 V_t / (4 beta) (V_t =
// V_a0 + V_b0) pushed into A and drawn from B. At mid-stroke of a symmetric cylinder this adds
// +d2/2 to dp_a/dt and -d2/2 to dp_b/dt, i.e. exactly d2 to dP_L/dt; elsewhere it acts as a
// flow, scaled by each chamber's own compliance, which is what a flow error does physically.

#include <array>
#include <limits>
#include <memory>

#include "rig/signals.hpp"
#include "rig/trajectory.hpp"
#include "sim/plant_params.hpp"

namespace rig::sim {

struct PlantState {
  double position_m = 0.0;
  double velocity_mps = 0.0;
  double pressure_a_Pa = 0.0;
  double pressure_b_Pa = 0.0;
  double spool = 0.0;       // fraction of rated stroke, in [-1, 1]
  double spool_rate = 0.0;  // 1/s
};

// Where a channel starts. NaN pressures mean "balanced": p_a A_a - p_b A_b equals the initial
// specimen force and (p_a + p_b) / 2 = (p_S + p_R) / 2 (the null pressures of a matched valve).
struct InitialState {
  double position_m = 0.0;
  double velocity_mps = 0.0;
  double pressure_a_Pa = std::numeric_limits<double>::quiet_NaN();
  double pressure_b_Pa = std::numeric_limits<double>::quiet_NaN();
  double far_end_position_m = 0.0;
};

class Plant {
 public:
  explicit Plant(const PlantParams& params, const InitialState& initial = {});

  // Non-RT. Back to `initial` at time t_s with the valve input at zero.
  void reset(const InitialState& initial, double t_s = 0.0) noexcept;

  // RT. Spool command held (zero-order hold) from now on, fraction of rated stroke; clamped to
  // [-1, 1] like the torque motor's saturation.
  void set_spool_command(double u) noexcept;
  // RT. Far-end motion from now on: x(t) = value + d1 tau + d2 tau^2 / 2, tau = t - now.
  void set_far_end(const Derivatives& far) noexcept;
  // Non-RT. Disturbance trajectories (null = none), evaluated at the plant's time.
  void set_disturbance(std::unique_ptr<Trajectory> d1_N, std::unique_ptr<Trajectory> d2_Paps);
  // RT. Constant disturbances added to the trajectories (tests, fault injection).
  void set_disturbance_offset(double d1_N, double d2_Paps) noexcept;

  // RT. Pressure at the valve's P port from now on, Pa absolute (the HPU's output, see
  // sim/hpu.hpp); params().supply_Pa until set.
  void set_supply_Pa(double supply_Pa) noexcept;
  // RT, fault injection. Added to the valve's null offset (fraction of rated stroke).
  void set_valve_null_shift(double shift) noexcept;
  // RT, fault injection. A frozen spool stays where it is (rate zero) whatever the command.
  void set_spool_frozen(bool frozen) noexcept;
  // RT, fault injection. Specimen stiffness and damping multiplied by `factor` (a cracked or
  // broken specimen: 1 = intact).
  void set_specimen_scale(double factor) noexcept;

  // RT. Integrates from time_s() to t_s with RK4 on substeps of at most max_step_s. Returns
  // false (and stops) if the state becomes non-finite or t_s lies in the past.
  [[nodiscard]] bool advance_to(double t_s, double max_step_s) noexcept;

  [[nodiscard]] double time_s() const noexcept { return t_; }
  [[nodiscard]] const PlantState& state() const noexcept { return state_; }
  // The configured parameters; the supply and the injected faults act on top of them.
  [[nodiscard]] const PlantParams& params() const noexcept { return params_; }
  [[nodiscard]] double supply_Pa() const noexcept { return supply_Pa_; }
  [[nodiscard]] bool spool_frozen() const noexcept { return spool_frozen_; }
  // Load-cell (specimen) force, N.
  [[nodiscard]] double force_N() const noexcept;
  [[nodiscard]] double far_end_position_m() const noexcept;
  [[nodiscard]] double far_end_velocity_mps() const noexcept;
  [[nodiscard]] double spool_command() const noexcept { return command_; }
  // d1 (N) and d2 (Pa/s) acting now.
  [[nodiscard]] double d1_N() const noexcept;
  [[nodiscard]] double d2_Paps() const noexcept;

 private:
  using Vec = std::array<double, 6>;
  struct FarEnd {
    double t0 = 0.0, x = 0.0, v = 0.0, a = 0.0;
  };
  [[nodiscard]] Vec derivative(double t, const Vec& s) const noexcept;
  void step(double h) noexcept;
  void project(Vec& s) const noexcept;
  [[nodiscard]] double disturbance(const Trajectory* d, double offset, double t) const noexcept;

  PlantParams params_;
  PlantState state_;
  double t_ = 0.0;
  double command_ = 0.0;
  FarEnd far_;
  std::unique_ptr<Trajectory> d1_;
  std::unique_ptr<Trajectory> d2_;
  double d1_offset_ = 0.0;
  double d2_offset_ = 0.0;
  double d2_to_flow_ = 0.0;  // V_t / (4 beta), m^3 per Pa
  // The acting supply, valve and specimen: params_ with the HPU output and injected faults.
  double supply_Pa_ = 0.0;
  ValveParams valve_;
  SpecimenParams specimen_;
  bool spool_frozen_ = false;
};

}  // namespace rig::sim
