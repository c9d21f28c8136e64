#include "control/arc.hpp"

#include <algorithm>
#include <cmath>

#include "control/output_limit.hpp"

namespace rig::control {

ArcParams read_arc_params(config::Reader& r, const ChannelContext& channel, bool adaptive) {
  using config::Range;
  ArcParams p;
  p.adaptive = adaptive;
  p.k1 = r.number("k1", Range::non_negative(), 3.2e-4);
  p.epsilon = r.number("epsilon", Range::positive(), 5000.0);
  p.delta_d_V = r.number("delta_d_V", Range::non_negative(), 0.5);
  if (adaptive) p.gamma = read_theta(r, "gamma", Range::non_negative(), Theta::Zero());
  p.box.lo = read_theta(r, "theta_min", Range::any(), Theta(0.0, 0.0, 10.0, 0.0));
  p.box.hi = read_theta(r, "theta_max", Range::any(), Theta(2e-6, 4e-5, 52.0, 0.01));
  p.theta0 = read_theta(r, "theta0", Range::any(), p.box.lo);
  p.output_limit_V = read_output_limit(r, channel);
  if ((p.box.lo.array() > p.box.hi.array()).any()) {
    r.error("theta_min", "lower bound above theta_max");
  } else if (!p.box.contains(p.theta0)) {
    r.error("theta0", "initial estimate outside [theta_min, theta_max]");
  }
  r.done();
  return p;
}

Arc::Arc(const ArcParams& params) noexcept : p_(params), theta_(params.theta0) {}

void Arc::reset(const ChannelSample& y) noexcept {
  (void)y;
  theta_ = p_.theta0;
  internals_.fill(0.0);
}

double Arc::h(const Theta& reg) const noexcept {
  const double w = (p_.box.hi - p_.box.lo).cwiseProduct(reg.cwiseAbs()).sum();
  return w * w + p_.delta_d_V * p_.delta_d_V;
}

StepStatus Arc::step(const StepInput& in, ChannelCommand& out) noexcept {
  const ChannelReference& r = in.r;
  const double force = in.y.force_N;
  if (!in.y.valid(Signal::force) || !std::isfinite(force) || !std::isfinite(r.target.value) ||
      !std::isfinite(r.target.d1) || !std::isfinite(r.far_end.d1) || !std::isfinite(r.far_end.d2)) {
    return StepStatus::error;
  }
  const double z1 = force - r.target.value;
  const Theta reg = varphi(r);
  const double robust_gain = h(reg) / (4.0 * p_.epsilon);
  const double u_a = theta_.dot(reg);
  const double u = saturate(u_a - (p_.k1 + robust_gain) * z1, p_.output_limit_V);
  const Theta rate = project_rate(p_.box, theta_, Theta(-p_.gamma.cwiseProduct(reg) * z1));
  const Theta next = p_.box.clamp(theta_ + rate * in.dt_s);
  if (!std::isfinite(u) || !next.allFinite()) return StepStatus::error;

  internals_ = {z1, u_a, robust_gain, theta_(0), theta_(1), theta_(2), theta_(3)};
  theta_ = next;
  out.valve_V = u;
  return StepStatus::ok;
}

std::span<const std::string_view> Arc::internal_names() const noexcept {
  static constexpr std::array<std::string_view, 7> kNames{
      "z1_N", "ua_V", "robust_gain_V_per_N", "theta1", "theta2", "theta3", "theta4"};
  return kNames;
}

void Arc::internals(std::span<double> out) const noexcept {
  std::copy_n(internals_.begin(), std::min(out.size(), internals_.size()), out.begin());
}

std::unique_ptr<Controller> make_arc(config::Reader& r, const ChannelContext& channel) {
  return std::make_unique<Arc>(read_arc_params(r, channel, true));
}
std::unique_ptr<Controller> make_flc(config::Reader& r, const ChannelContext& channel) {
  return std::make_unique<Arc>(read_arc_params(r, channel, false));
}

}  // namespace rig::control
