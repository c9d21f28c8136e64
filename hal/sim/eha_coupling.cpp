#include "sim/eha_coupling.hpp"

#include <algorithm>
#include <cmath>

#include "sim/mechanics.hpp"

namespace rig::sim {

SpecimenCoupling::SpecimenCoupling(Plant& load, EhaPlant& eha) noexcept
    : load_(load), eha_(eha), offset_m_(load.far_end_position_m() + eha.state().position_m) {
  load_.set_far_end({far_end_m(eha_.state().position_m), -eha_.state().velocity_mps, 0.0, 0.0});
  hold_load_state();
  eha_.set_coupling(this);
}

SpecimenCoupling::~SpecimenCoupling() {
  eha_.set_coupling(nullptr);
}

void SpecimenCoupling::hold_load_state() noexcept {
  t0_ = load_.time_s();
  x_load_ = load_.state().position_m;
  v_load_ = load_.state().velocity_mps;
}

double SpecimenCoupling::force_N(double t_s, double position_m,
                                 double velocity_mps) const noexcept {
  const auto& spec = load_.params().mechanics.specimen;
  const SpecimenParams acting{scale_ * spec.stiffness_N_per_m, scale_ * spec.damping_Ns_per_m};
  const double x_load = x_load_ + v_load_ * (t_s - t0_);
  return specimen_force(acting, x_load, v_load_, far_end_m(position_m), -velocity_mps);
}

bool SpecimenCoupling::advance_to(double t_s, double max_step_s) noexcept {
  const double span = t_s - eha_.time_s();
  if (!std::isfinite(span) || span < -1e-12 || !(max_step_s > 0.0)) return false;
  if (span <= 0.0) return true;
  const double steps = std::ceil(span / max_step_s - 1e-9);
  if (steps > 1.0e8) return false;  // a clock jump, not a cycle
  const auto n = static_cast<long>(steps);
  const double h = span / static_cast<double>(n);
  const double start = eha_.time_s();
  for (long i = 1; i <= n; ++i) {
    const double t1 = i == n ? t_s : start + h * static_cast<double>(i);
    hold_load_state();
    const double y0 = eha_.state().position_m;
    const double v0 = eha_.state().velocity_mps;
    const double dt = t1 - eha_.time_s();
    if (!eha_.advance_to(t1, dt)) return false;
    const double a = (eha_.state().velocity_mps - v0) / dt;
    load_.set_far_end({far_end_m(y0), -v0, -a, 0.0});
    if (!load_.advance_to(t1, dt)) return false;
  }
  hold_load_state();
  // The far end's state at t_s for the measurement (the next substep resets it anyway).
  load_.set_far_end({far_end_m(eha_.state().position_m), -eha_.state().velocity_mps, 0.0, 0.0});
  return true;
}

double coupled_step_s(const PlantParams& load, const EhaParams& eha) noexcept {
  const auto& spec = load.mechanics.specimen;
  const double m_e = eha.mechanics.mass_kg;
  const double m_l = load.mechanics.mass_kg;
  const double w_e = natural_frequency_radps(eha);
  const double omega = std::sqrt(w_e * w_e + spec.stiffness_N_per_m * (1.0 / m_e + 1.0 / m_l));
  const double lambda = spec.damping_Ns_per_m * (1.0 / m_e + 1.0 / m_l);
  double h = std::min(suggested_step_s(load), suggested_step_s(eha));
  h = std::min(h, 0.05 / omega);
  if (lambda > 0.0) h = std::min(h, 0.5 / lambda);
  return h;
}

}  // namespace rig::sim
