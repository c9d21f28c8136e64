#include "sim/plant.hpp"

#include <algorithm>
#include <cmath>

#include "sim/rk4.hpp"

namespace rig::sim {
namespace {

enum Index : std::size_t { kX, kV, kPa, kPb, kSpool, kSpoolRate };

}  // namespace

Plant::Plant(const PlantParams& params, const InitialState& initial)
    : params_(params),
      supply_Pa_(params.supply_Pa),
      valve_(params.valve),
      specimen_(params.mechanics.specimen) {
  const auto& c = params_.cylinder;
  d2_to_flow_ = (c.volume_a_m3 + c.volume_b_m3) / (4.0 * c.bulk_modulus_Pa);
  reset(initial);
}

void Plant::reset(const InitialState& initial, double t_s) noexcept {
  const auto& c = params_.cylinder;
  t_ = t_s;
  command_ = 0.0;
  far_ = {t_s, initial.far_end_position_m, 0.0, 0.0};
  state_ = {};
  state_.position_m = initial.position_m;
  state_.velocity_mps = initial.velocity_mps;
  const double f0 = specimen_force(params_.mechanics.specimen, initial.position_m,
                                   initial.velocity_mps, initial.far_end_position_m, 0.0);
  const double sum = params_.supply_Pa + params_.return_Pa;
  const double pa_bal = (f0 + c.area_b_m2 * sum) / (c.area_a_m2 + c.area_b_m2);
  const double lo = c.cavitation_Pa;
  const double hi = params_.supply_Pa;
  state_.pressure_a_Pa =
      std::isnan(initial.pressure_a_Pa) ? std::clamp(pa_bal, lo, hi) : initial.pressure_a_Pa;
  state_.pressure_b_Pa =
      std::isnan(initial.pressure_b_Pa) ? std::clamp(sum - pa_bal, lo, hi) : initial.pressure_b_Pa;
}

void Plant::set_spool_command(double u) noexcept {
  command_ = std::isfinite(u) ? std::clamp(u, -1.0, 1.0) : 0.0;
}

void Plant::set_far_end(const Derivatives& far) noexcept {
  far_ = {t_, far.value, far.d1, far.d2};
}

void Plant::set_disturbance(std::unique_ptr<Trajectory> d1_N, std::unique_ptr<Trajectory> d2_Paps) {
  d1_ = std::move(d1_N);
  d2_ = std::move(d2_Paps);
}

void Plant::set_disturbance_offset(double d1_N, double d2_Paps) noexcept {
  d1_offset_ = d1_N;
  d2_offset_ = d2_Paps;
}

void Plant::set_supply_Pa(double supply_Pa) noexcept {
  if (std::isfinite(supply_Pa)) supply_Pa_ = supply_Pa;
}

void Plant::set_valve_null_shift(double shift) noexcept {
  valve_.null_offset = params_.valve.null_offset + (std::isfinite(shift) ? shift : 0.0);
}

void Plant::set_spool_frozen(bool frozen) noexcept {
  if (frozen && !spool_frozen_) state_.spool_rate = 0.0;
  spool_frozen_ = frozen;
}

void Plant::set_specimen_scale(double factor) noexcept {
  const double f = std::isfinite(factor) ? std::max(factor, 0.0) : 1.0;
  specimen_.stiffness_N_per_m = f * params_.mechanics.specimen.stiffness_N_per_m;
  specimen_.damping_Ns_per_m = f * params_.mechanics.specimen.damping_Ns_per_m;
}

double Plant::disturbance(const Trajectory* d, double offset, double t) const noexcept {
  return offset + (d != nullptr ? d->at(t).value : 0.0);
}

double Plant::d1_N() const noexcept {
  return disturbance(d1_.get(), d1_offset_, t_);
}
double Plant::d2_Paps() const noexcept {
  return disturbance(d2_.get(), d2_offset_, t_);
}

double Plant::far_end_position_m() const noexcept {
  const double tau = t_ - far_.t0;
  return far_.x + far_.v * tau + 0.5 * far_.a * tau * tau;
}

double Plant::far_end_velocity_mps() const noexcept {
  return far_.v + far_.a * (t_ - far_.t0);
}

double Plant::force_N() const noexcept {
  return specimen_force(specimen_, state_.position_m, state_.velocity_mps, far_end_position_m(),
                        far_end_velocity_mps());
}

Plant::Vec Plant::derivative(double t, const Vec& s) const noexcept {
  const auto& p = params_;
  const auto& c = p.cylinder;
  const auto& m = p.mechanics;
  const double tau = t - far_.t0;
  const double x_far = far_.x + far_.v * tau + 0.5 * far_.a * tau * tau;
  const double v_far = far_.v + far_.a * tau;

  const auto q = valve_flows(valve_, s[kSpool], s[kPa], s[kPb], supply_Pa_, p.return_Pa);
  const double extra_flow = d2_to_flow_ * disturbance(d2_.get(), d2_offset_, t);
  const auto dp = chamber_rates(c, s[kX], s[kV], s[kPa], s[kPb], q.into_a, q.out_of_b, extra_flow);

  const double force =
      c.area_a_m2 * s[kPa] - c.area_b_m2 * s[kPb] -
      specimen_force(specimen_, s[kX], s[kV], x_far, v_far) - friction_force(m.friction, s[kV]) +
      end_stop_force(m, 0.5 * c.stroke_m, s[kX], s[kV]) + disturbance(d1_.get(), d1_offset_, t);

  const double wn = 2.0 * M_PI * p.valve.bandwidth_Hz;
  if (spool_frozen_) return {s[kV], force / m.mass_kg, dp.dpa, dp.dpb, 0.0, 0.0};
  const double spool_acc =
      wn * wn * (command_ - s[kSpool]) - 2.0 * p.valve.damping * wn * s[kSpoolRate];
  return {s[kV], force / m.mass_kg, dp.dpa, dp.dpb, s[kSpoolRate], spool_acc};
}

// The spool stops on its end stops (rated stroke) and a chamber's pressure cannot fall below
// the cavitation floor; chamber_rates() already holds a floored pressure, this removes the
// overshoot within one step.
void Plant::project(Vec& s) const noexcept {
  if (s[kSpool] > 1.0 || s[kSpool] < -1.0) {
    s[kSpool] = std::clamp(s[kSpool], -1.0, 1.0);
    s[kSpoolRate] = 0.0;
  }
  s[kPa] = std::max(s[kPa], params_.cylinder.cavitation_Pa);
  s[kPb] = std::max(s[kPb], params_.cylinder.cavitation_Pa);
}

void Plant::step(double h) noexcept {
  Vec s{state_.position_m,    state_.velocity_mps, state_.pressure_a_Pa,
        state_.pressure_b_Pa, state_.spool,        state_.spool_rate};
  s = rk4_step([this](double t, const Vec& x) { return derivative(t, x); }, t_, s, h);
  project(s);
  state_ = {s[kX], s[kV], s[kPa], s[kPb], s[kSpool], s[kSpoolRate]};
  t_ += h;
}

bool Plant::advance_to(double t_s, double max_step_s) noexcept {
  const auto sub = substeps(t_s - t_, max_step_s);
  if (!sub) return false;
  if (sub->n == 0) return true;
  for (long i = 0; i < sub->n; ++i) step(sub->h);
  t_ = t_s;
  const auto& s = state_;
  return std::isfinite(s.position_m) && std::isfinite(s.velocity_mps) &&
         std::isfinite(s.pressure_a_Pa) && std::isfinite(s.pressure_b_Pa) &&
         std::isfinite(s.spool) && std::isfinite(s.spool_rate);
}

}  // namespace rig::sim
