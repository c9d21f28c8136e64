#pragma once
// Piston + load mass, friction, end stops and the specimen / load cell between the piston and
// the far end (paper 000 eq. (1) F_L = k_f (x_f + x_p); paper 003 eq. (2) F_s = K (x_L - x_R)).

#include "rig/config.hpp"

namespace rig::sim {

struct FrictionParams {
  double viscous_Ns_per_m = 0.0;
  double coulomb_N = 0.0;
  double static_N = 0.0;  // breakaway (Stribeck peak); >= coulomb_N
  double stribeck_velocity_mps = 0.01;
  // Coulomb's sgn(v) is replaced by tanh(v / smoothing): a discontinuity would force an explicit
  // integrator to chatter around v = 0. The smoothed law is a steep viscous slope
  // static_N / smoothing near rest; smoothing << any velocity of interest keeps it faithful.
  double smoothing_velocity_mps = 1.0e-3;
};

struct SpecimenParams {
  double stiffness_N_per_m = 0.0;  // specimen + load cell + fixture in series
  double damping_Ns_per_m = 0.0;
};

struct MechanicsParams {
  double mass_kg = 0.0;  // piston, rod, fixture and oil
  FrictionParams friction;
  SpecimenParams specimen;
  // Penalty end stops at +/- stroke/2; 0 = derived at load time (Plant) from the stiffest spring.
  double end_stop_N_per_m = 0.0;
  double end_stop_Ns_per_m = 0.0;
};

// Smoothed Stribeck friction force opposing v, N.
double friction_force(const FrictionParams& f, double v) noexcept;
// Specimen force on the piston: positive when compressed (the actuator pushes), N. The far end
// moves along the piston's axis: positive = in the extending direction (away from the piston).
// Paper 000's position-cylinder x_p points the other way: x_p = -far_end.
double specimen_force(const SpecimenParams& s, double x, double v, double x_far,
                      double v_far) noexcept;
// End-stop contact force, acting towards the stroke centre, N.
double end_stop_force(const MechanicsParams& m, double half_stroke, double x, double v) noexcept;

// Keys: mass_kg, friction {viscous_Ns_per_m, coulomb_N, static_N, stribeck_velocity_mps,
// smoothing_velocity_mps}, specimen {stiffness_N_per_m, damping_Ns_per_m},
// end_stop {stiffness_N_per_m, damping_Ns_per_m}. Calls r.done() on the sub-maps only: mass
// and the sub-maps live in the plant file's `mechanics` map, which the caller closes.
MechanicsParams read_mechanics(config::Reader& r);

}  // namespace rig::sim
