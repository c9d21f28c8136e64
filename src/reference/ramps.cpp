#include "reference/ramps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace rig::reference {

Ramps::Ramps(std::vector<double> t_s, std::vector<double> values, double blend_s)
    : t_(std::move(t_s)), y_(std::move(values)), blend_s_(blend_s) {
  for (std::size_t k = 0; k + 1 < t_.size(); ++k) {
    slope_.push_back((y_[k + 1] - y_[k]) / (t_[k + 1] - t_[k]));
  }
}

double Ramps::slope_before(std::size_t corner) const noexcept {
  return corner == 0 ? 0.0 : slope_[corner - 1];
}

double Ramps::slope_after(std::size_t corner) const noexcept {
  return corner + 1 == t_.size() ? 0.0 : slope_[corner];
}

Derivatives Ramps::blend(std::size_t corner, double t_s) const noexcept {
  const double b = blend_s_;
  const double t_a = t_[corner] - 0.5 * b;
  const double u = (t_s - t_a) / b;
  const double s0 = slope_before(corner);
  const double ds = slope_after(corner) - s0;
  const double smooth = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
  const double smooth1 = 30.0 * u * u * (1.0 - u) * (1.0 - u);
  const double smooth2 = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u);
  const double integral = u * u * u * u * (2.5 + u * (-3.0 + u));
  return {y_[corner] - 0.5 * s0 * b + s0 * (t_s - t_a) + ds * b * integral, s0 + ds * smooth,
          ds * smooth1 / b, ds * smooth2 / (b * b)};
}

Derivatives Ramps::at(double t_s) const noexcept {
  // Index of the first point after t_s: t_s lies in segment next - 1.
  const auto next =
      static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t_s) - t_.begin());
  if (blend_s_ > 0.0) {
    const double half = 0.5 * blend_s_;
    if (next > 0 && t_s - t_[next - 1] < half) return blend(next - 1, t_s);
    if (next < t_.size() && t_[next] - t_s < half) return blend(next, t_s);
  }
  if (next == 0) return {y_.front(), 0.0, 0.0, 0.0};
  if (next == t_.size()) return {y_.back(), 0.0, 0.0, 0.0};
  const std::size_t k = next - 1;
  return {y_[k] + slope_[k] * (t_s - t_[k]), slope_[k], 0.0, 0.0};
}

std::unique_ptr<Trajectory> make_ramps(config::Reader& r) {
  std::vector<double> t, y;
  auto points = r.list("points", 2, 10000);
  double shortest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    auto& p = points[i];
    const double ti = p.number("t_s", config::Range::any());
    const double yi = p.number("value", config::Range::any());
    p.done();
    if (!t.empty()) {
      if (!(ti > t.back())) {
        p.error("t_s", "must be after the previous point's t_s");
        continue;
      }
      shortest = std::min(shortest, ti - t.back());
    }
    t.push_back(ti);
    y.push_back(yi);
  }
  double blend = r.number("blend_s", config::Range::non_negative(), 0.0);
  if (blend > shortest) {
    r.error("blend_s", "must not exceed the shortest segment (" + std::to_string(shortest) +
                           " s): corner blends would overlap");
    blend = 0.0;
  }
  if (t.empty())
    return std::make_unique<Ramps>(std::vector<double>{0.0}, std::vector<double>{0.0}, 0.0);
  return std::make_unique<Ramps>(std::move(t), std::move(y), blend);
}

}  // namespace rig::reference
