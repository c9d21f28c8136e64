#pragma once
// Paper 002's two-actuator rig (sec. IV-A): a load channel (valve-controlled Plant, force
// control) whose specimen's far end is an EHA's rod. The two face each other rod to rod, so
// the EHA extending (+y) pushes the far end towards the load piston:
//   x_far = x_far0 - (y - y0)          (x_far0, y0: the initial far end and EHA position)
// and the specimen force F = specimen_force(k_s, c_s; x_L, v_L, x_far, v_far) (positive =
// compressed) is the EHA's external load (positive opposing extension): the load cell between
// the two measures the same F on both channels.
//
// Numerical step: both plants advance on the same substeps h (advance_to below), staggered
// (Gauss-Seidel, explicit in the coupling):
//   1. the EHA steps t0 -> t0 + h with F evaluated at every RK4 stage from its own stage
//      position/velocity and the load piston extrapolated at constant velocity,
//      x_L(t) = x_L(t0) + v_L(t0) (t - t0): the specimen spring acts on the EHA as a spring,
//      implicitly in the EHA's motion, which keeps the stiff k_s / m_EHA mode well resolved;
//   2. the load plant steps t0 -> t0 + h with the far end moving as the quadratic through the
//      EHA's step: x_far(t0), v_far = -y'(t0), a_far = -(y'(t0 + h) - y'(t0)) / h.
// Per step the coupling is exact to O(h^2) in the load piston's motion; the substep (coupled_
// step_s) resolves the coupled modes with the margins of the plants' own suggested steps.

#include "sim/eha_plant.hpp"
#include "sim/plant.hpp"

namespace rig::sim {

class SpecimenCoupling final : public ExternalForce {
 public:
  // Non-RT. Both plants at the same time, in their initial states; `load` keeps no far-end
  // trajectory of its own from now on (the EHA is its far end). Installs itself as the EHA's
  // coupling; both plants must outlive it.
  SpecimenCoupling(Plant& load, EhaPlant& eha) noexcept;
  ~SpecimenCoupling() override;
  SpecimenCoupling(const SpecimenCoupling&) = delete;
  SpecimenCoupling& operator=(const SpecimenCoupling&) = delete;

  // RT. Specimen stiffness and damping factor (the load plant's specimen_failure injection).
  void set_specimen_scale(double factor) noexcept { scale_ = factor; }
  // RT. Advances both plants to t_s on equal substeps of at most max_step_s; false as soon as
  // either fails (non-finite state, time in the past).
  [[nodiscard]] bool advance_to(double t_s, double max_step_s) noexcept;
  // RT. The far end position for the EHA at y, m (load channel coordinates).
  [[nodiscard]] double far_end_m(double y_m) const noexcept { return offset_m_ - y_m; }

  [[nodiscard]] double force_N(double t_s, double position_m,
                               double velocity_mps) const noexcept override;

 private:
  void hold_load_state() noexcept;

  Plant& load_;
  EhaPlant& eha_;
  double offset_m_ = 0.0;  // x_far0 + y0
  double scale_ = 1.0;
  // Load piston at the start of the current substep.
  double t0_ = 0.0, x_load_ = 0.0, v_load_ = 0.0;
};

// Substep for a coupled pair: the smaller of both plants' suggested steps and the coupled
// modes' (the specimen spring adds k_s / m to the EHA's oil-column mode and couples the two
// masses: omega^2 <= omega_EHA^2 + k_s / m_EHA + k_s / m_load; damping c_s (1/m_EHA + 1/m_load)),
// with the same 0.05 rad / 0.5 margins.
double coupled_step_s(const PlantParams& load, const EhaParams& eha) noexcept;

}  // namespace rig::sim
