#include "sim/mechanics.hpp"

#include <cmath>

namespace rig::sim {

double friction_force(const FrictionParams& f, double v) noexcept {
  const double ratio = v / f.stribeck_velocity_mps;
  const double level = f.coulomb_N + (f.static_N - f.coulomb_N) * std::exp(-ratio * ratio);
  return level * std::tanh(v / f.smoothing_velocity_mps) + f.viscous_Ns_per_m * v;
}

double specimen_force(const SpecimenParams& s, double x, double v, double x_far,
                      double v_far) noexcept {
  return s.stiffness_N_per_m * (x - x_far) + s.damping_Ns_per_m * (v - v_far);
}

double end_stop_force(const MechanicsParams& m, double half_stroke, double x, double v) noexcept {
  if (x > half_stroke) {
    // Damping only while pressing into the stop, so the stop never pulls the piston back in.
    const double f = -m.end_stop_N_per_m * (x - half_stroke) - m.end_stop_Ns_per_m * v;
    return std::min(f, 0.0);
  }
  if (x < -half_stroke) {
    const double f = -m.end_stop_N_per_m * (x + half_stroke) - m.end_stop_Ns_per_m * v;
    return std::max(f, 0.0);
  }
  return 0.0;
}

MechanicsParams read_mechanics(config::Reader& r) {
  using config::Range;
  MechanicsParams m;
  m.mass_kg = r.number("mass_kg", Range::positive());
  if (auto f = r.optional_child("friction")) {
    m.friction.viscous_Ns_per_m = f->number("viscous_Ns_per_m", Range::non_negative(), 0.0);
    m.friction.coulomb_N = f->number("coulomb_N", Range::non_negative(), 0.0);
    m.friction.static_N = f->number("static_N", Range::non_negative(), m.friction.coulomb_N);
    m.friction.stribeck_velocity_mps = f->number("stribeck_velocity_mps", Range::positive(), 0.01);
    m.friction.smoothing_velocity_mps =
        f->number("smoothing_velocity_mps", Range::positive(), 1.0e-3);
    if (m.friction.static_N < m.friction.coulomb_N) {
      f->error("static_N", "must be >= coulomb_N (the Stribeck peak is the breakaway force)");
    }
    f->done();
  }
  if (auto s = r.optional_child("specimen")) {
    m.specimen.stiffness_N_per_m = s->number("stiffness_N_per_m", Range::non_negative(), 0.0);
    m.specimen.damping_Ns_per_m = s->number("damping_Ns_per_m", Range::non_negative(), 0.0);
    s->done();
  }
  if (auto e = r.optional_child("end_stop")) {
    m.end_stop_N_per_m = e->number("stiffness_N_per_m", Range::positive(), 0.0);
    m.end_stop_Ns_per_m = e->number("damping_Ns_per_m", Range::non_negative(), 0.0);
    e->done();
  }
  return m;
}

}  // namespace rig::sim
