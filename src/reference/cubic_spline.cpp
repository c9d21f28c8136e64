#include "reference/cubic_spline.hpp"

#include <algorithm>
#include <utility>

namespace rig::reference {

CubicSpline::CubicSpline(std::vector<double> t, const std::vector<double>& y) : t_(std::move(t)) {
  const std::size_t n = t_.size();
  std::vector<double> h(n - 1), slope(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = t_[i + 1] - t_[i];
    slope[i] = (y[i + 1] - y[i]) / h[i];
  }
  // Interior unknowns M_1 .. M_{n-2}; forward elimination then back substitution.
  std::vector<double> m(n, 0.0), diag(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    diag[i] = 2.0 * (h[i - 1] + h[i]);
    rhs[i] = 6.0 * (slope[i] - slope[i - 1]);
    if (i > 1) {
      const double w = h[i - 1] / diag[i - 1];
      diag[i] -= w * h[i - 1];
      rhs[i] -= w * rhs[i - 1];
    }
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m[i] = (rhs[i] - h[i] * m[i + 1]) / diag[i];
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    segments_.push_back({y[i], slope[i] - h[i] * (2.0 * m[i] + m[i + 1]) / 6.0, 0.5 * m[i],
                         (m[i + 1] - m[i]) / (6.0 * h[i])});
  }
  segments_.push_back({y[n - 1], 0.0, 0.0, 0.0});
}

Derivatives CubicSpline::at(double t) const noexcept {
  if (!(t >= t_.front())) return {segments_.front().a, 0.0, 0.0, 0.0};
  if (!(t < t_.back())) return {segments_.back().a, 0.0, 0.0, 0.0};
  const auto i =
      static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  const Segment& s = segments_[i];
  const double u = t - t_[i];
  return {s.a + u * (s.b + u * (s.c + u * s.d)), s.b + u * (2.0 * s.c + 3.0 * u * s.d),
          2.0 * s.c + 6.0 * u * s.d, 6.0 * s.d};
}

}  // namespace rig::reference
