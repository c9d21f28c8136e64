#include "sim/eha_plant.hpp"

#include <algorithm>
#include <cmath>

#include "sim/rk4.hpp"

namespace rig::sim {
namespace {

enum Index : std::size_t { kX, kV, kPh, kPr, kOmega, kTheta, kIntegral };

}  // namespace

EhaPlant::EhaPlant(const EhaParams& params, const EhaInitial& initial)
    : params_(params), drive_(params.drive) {
  reset(initial);
}

void EhaPlant::reset(const EhaInitial& initial, double t_s) noexcept {
  const auto& c = params_.cylinder;
  t_ = t_s;
  drive_.reset({0.0, initial.motor_position_rad, 0.0});
  state_.position_m = initial.position_m;
  state_.velocity_mps = initial.velocity_mps;
  const double f0 = load_at(t_s, initial.position_m, initial.velocity_mps);
  const double res = params_.reservoir_Pa;
  const double ph = f0 >= 0.0 ? (f0 + res * c.area_b_m2) / c.area_a_m2 : res;
  const double pr = f0 >= 0.0 ? res : (res * c.area_a_m2 - f0) / c.area_b_m2;
  state_.pressure_head_Pa = std::isnan(initial.pressure_head_Pa) ? ph : initial.pressure_head_Pa;
  state_.pressure_rod_Pa = std::isnan(initial.pressure_rod_Pa) ? pr : initial.pressure_rod_Pa;
}

void EhaPlant::set_external_force_N(double force_N) noexcept {
  held_force_N_ = std::isfinite(force_N) ? force_N : 0.0;
}

void EhaPlant::set_load(std::unique_ptr<Trajectory> load_N) {
  load_ = std::move(load_N);
}

double EhaPlant::load_at(double t, double x, double v) const noexcept {
  double f = held_force_N_;
  if (load_) f += load_->at(t).value;
  if (coupling_ != nullptr) f += coupling_->force_N(t, x, v);
  return f;
}

double EhaPlant::load_force_N() const noexcept {
  return load_at(t_, state_.position_m, state_.velocity_mps);
}

EhaFlows EhaPlant::flows() const noexcept {
  return eha_flows(params_, drive_.speed_radps(), state_.pressure_head_Pa, state_.pressure_rod_Pa);
}

double EhaPlant::hydraulic_force_N() const noexcept {
  const auto& c = params_.cylinder;
  return c.area_a_m2 * state_.pressure_head_Pa - c.area_b_m2 * state_.pressure_rod_Pa;
}

EhaPlant::Vec EhaPlant::derivative(double t, const Vec& s) const noexcept {
  const auto& p = params_;
  const auto& c = p.cylinder;
  const auto& m = p.mechanics;
  const auto dp = eha_chamber_rates(p, s[kX], s[kV], s[kOmega], s[kPh], s[kPr]);
  const double force = c.area_a_m2 * s[kPh] - c.area_b_m2 * s[kPr] -
                       friction_force(m.friction, s[kV]) +
                       end_stop_force(m, 0.5 * c.stroke_m, s[kX], s[kV]) - load_at(t, s[kX], s[kV]);
  const auto dd =
      drive_.rates({s[kOmega], s[kTheta], s[kIntegral]}, pump_torque_Nm(p.pump, s[kPh], s[kPr]));
  return {s[kV],          force / m.mass_kg, dp.dpa,         dp.dpb,
          dd.speed_radps, dd.position_rad,   dd.integral_rad};
}

void EhaPlant::step(double h) noexcept {
  const auto& d = drive_.state();
  Vec s{state_.position_m, state_.velocity_mps, state_.pressure_head_Pa, state_.pressure_rod_Pa,
        d.speed_radps,     d.position_rad,      d.integral_rad};
  s = rk4_step([this](double t, const Vec& x) { return derivative(t, x); }, t_, s, h);
  // chamber_rates holds a pressure at the cavitation floor; this removes a step's overshoot.
  const double floor = params_.cylinder.cavitation_Pa;
  state_ = {s[kX], s[kV], std::max(s[kPh], floor), std::max(s[kPr], floor)};
  drive_.commit({s[kOmega], s[kTheta], s[kIntegral]});
  t_ += h;
}

bool EhaPlant::advance_to(double t_s, double max_step_s) noexcept {
  const auto sub = substeps(t_s - t_, max_step_s);
  if (!sub) return false;
  if (sub->n == 0) return true;
  for (long i = 0; i < sub->n; ++i) step(sub->h);
  t_ = t_s;
  const auto& s = state_;
  const auto& d = drive_.state();
  return std::isfinite(s.position_m) && std::isfinite(s.velocity_mps) &&
         std::isfinite(s.pressure_head_Pa) && std::isfinite(s.pressure_rod_Pa) &&
         std::isfinite(d.speed_radps) && std::isfinite(d.position_rad);
}

}  // namespace rig::sim
