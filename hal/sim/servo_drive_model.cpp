#include "sim/servo_drive_model.hpp"

#include <algorithm>
#include <cmath>

namespace rig::sim {

ServoDriveModel::ServoDriveModel(const ServoDriveParams& params) noexcept
    : params_(params),
      kp_(2.0 * M_PI * params.speed_loop_gain_Hz * params.inertia_kg_m2),
      ki_(params.integral_time_s > 0.0 ? kp_ / params.integral_time_s : 0.0) {}

void ServoDriveModel::reset(const ServoDriveState& state) noexcept {
  state_ = state;
  command_ = 0.0;
  enabled_ = true;
  overspeed_ = false;
}

void ServoDriveModel::set_speed_command_radps(double omega) noexcept {
  const double lim = params_.speed_limit_radps;
  command_ = std::isfinite(omega) ? std::clamp(omega, -lim, lim) : 0.0;
}

void ServoDriveModel::set_enabled(bool enabled) noexcept {
  if (enabled && !enabled_) state_.integral_rad = 0.0;
  enabled_ = enabled;
}

double ServoDriveModel::unsaturated_torque_Nm(const ServoDriveState& s) const noexcept {
  return kp_ * (command_ - s.speed_radps) + ki_ * s.integral_rad;
}

double ServoDriveModel::motor_torque_Nm(const ServoDriveState& s) const noexcept {
  if (!enabled_ || overspeed_) return 0.0;
  const double lim = params_.torque_limit_Nm;
  return std::clamp(unsaturated_torque_Nm(s), -lim, lim);
}

ServoDriveState ServoDriveModel::rates(const ServoDriveState& s,
                                       double load_torque_Nm) const noexcept {
  const double torque = motor_torque_Nm(s);
  const double error = command_ - s.speed_radps;
  const double t_raw = unsaturated_torque_Nm(s);
  const bool pushing_into_limit = std::abs(t_raw) > params_.torque_limit_Nm && error * t_raw > 0.0;
  const bool integrating = enabled_ && !overspeed_ && !pushing_into_limit;
  const double accel = (torque - load_torque_Nm - params_.viscous_Nm_per_radps * s.speed_radps) /
                       params_.inertia_kg_m2;
  return {accel, s.speed_radps, integrating ? error : 0.0};
}

void ServoDriveModel::commit(const ServoDriveState& s) noexcept {
  state_ = s;
  if (std::abs(s.speed_radps) > params_.overspeed_radps) overspeed_ = true;
}

void ServoDriveModel::advance(double dt_s, double load_torque_Nm, double max_step_s) noexcept {
  if (!(dt_s > 0.0) || !(max_step_s > 0.0)) return;
  const double n = std::ceil(dt_s / max_step_s - 1e-9);
  const double h = dt_s / n;
  auto axpy = [](const ServoDriveState& a, double k, const ServoDriveState& b) {
    return ServoDriveState{a.speed_radps + k * b.speed_radps, a.position_rad + k * b.position_rad,
                           a.integral_rad + k * b.integral_rad};
  };
  for (long i = 0; i < static_cast<long>(n); ++i) {
    const ServoDriveState& s = state_;
    const auto k1 = rates(s, load_torque_Nm);
    const auto k2 = rates(axpy(s, 0.5 * h, k1), load_torque_Nm);
    const auto k3 = rates(axpy(s, 0.5 * h, k2), load_torque_Nm);
    const auto k4 = rates(axpy(s, h, k3), load_torque_Nm);
    const ServoDriveState sum{
        k1.speed_radps + 2.0 * (k2.speed_radps + k3.speed_radps) + k4.speed_radps,
        k1.position_rad + 2.0 * (k2.position_rad + k3.position_rad) + k4.position_rad,
        k1.integral_rad + 2.0 * (k2.integral_rad + k3.integral_rad) + k4.integral_rad};
    commit(axpy(s, h / 6.0, sum));
  }
}

double ServoDriveModel::suggested_step_s() const noexcept {
  const double j = params_.inertia_kg_m2;
  const double omega = std::sqrt(ki_ / j);
  const double lambda = (kp_ + params_.viscous_Nm_per_radps) / j;
  return std::min(omega > 0.0 ? 0.05 / omega : 1.0, lambda > 0.0 ? 0.5 / lambda : 1.0);
}

ServoDriveParams read_servo_drive(config::Reader& r) {
  using config::Range;
  ServoDriveParams d;
  d.inertia_kg_m2 = r.number("inertia_kg_m2", Range::positive());
  d.viscous_Nm_per_radps = r.number("viscous_Nm_per_radps", Range::non_negative(), 0.0);
  d.torque_limit_Nm = r.number("torque_limit_Nm", Range::positive());
  d.speed_limit_radps = r.number("speed_limit_radps", Range::positive());
  d.overspeed_radps = r.number("overspeed_radps", Range::positive(), 1.1 * d.speed_limit_radps);
  d.speed_loop_gain_Hz = r.number("speed_loop_gain_Hz", Range::closed(0.1, 5000.0), 40.0);
  d.integral_time_s = r.number("integral_time_s", Range::closed(1.0e-4, 10.0), 0.02);
  if (d.overspeed_radps <= d.speed_limit_radps) {
    r.error("overspeed_radps", "must be above speed_limit_radps");
  }
  r.done();
  return d;
}

}  // namespace rig::sim
