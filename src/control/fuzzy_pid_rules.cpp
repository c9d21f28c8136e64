#include "control/fuzzy_pid_rules.hpp"

#include <algorithm>
#include <cmath>

namespace rig::control::fuzzy {
namespace {

// Centroid grid over [-3, 3]: 0.05 label steps. A step this fine keeps the discretisation error
// of the centroid (corners of the aggregate between grid points) well below what the scaling
// factors resolve.
constexpr std::size_t kGridPoints = 121;

double centre(std::size_t k) {
  return static_cast<double>(k) - kUniverse;
}

double triangle(double c, double x) {
  return std::max(0.0, 1.0 - std::abs(x - c));
}

}  // namespace

double membership(std::size_t k, double x) noexcept {
  return triangle(centre(k), std::clamp(x, -kUniverse, kUniverse));
}

double infer(const Table& table, double e_scaled, double ec_scaled) noexcept {
  // Only the (at most) two labels next to each input fire; collect the clipping level of every
  // output label (max over the rules that conclude it).
  std::array<double, kLabels> level{};
  for (std::size_t i = 0; i < kLabels; ++i) {
    const double mu_e = membership(i, e_scaled);
    if (mu_e <= 0.0) continue;
    for (std::size_t j = 0; j < kLabels; ++j) {
      const double mu_ec = membership(j, ec_scaled);
      if (mu_ec <= 0.0) continue;
      const auto out = static_cast<std::size_t>(table[i][j] + 3);
      level[out] = std::max(level[out], std::min(mu_e, mu_ec));
    }
  }
  // The aggregate is evaluated on the grid and taken as linear between grid points; area and
  // first moment are integrated exactly for that piecewise-linear function (the moment of a
  // linear mu on [u0, u1] is h (mu0 (2 u0 + u1) + mu1 (u0 + 2 u1)) / 6). When every corner of
  // the aggregate is a grid point (rule strengths that are multiples of 0.05, as in the tests'
  // hand cases) the centroid is exact; the plain trapezoidal moment is not (Euler-Maclaurin: its
  // error is h^2/12 times the jumps of d(u mu)/du, which need not cancel).
  const double h = 2.0 * kUniverse / static_cast<double>(kGridPoints - 1);
  const auto aggregate = [&level](double u) {
    double mu = 0.0;
    for (std::size_t k = 0; k < kLabels; ++k) {
      if (level[k] > 0.0) mu = std::max(mu, std::min(level[k], triangle(centre(k), u)));
    }
    return mu;
  };
  double num = 0.0;
  double den = 0.0;
  double u0 = -kUniverse;
  double mu0 = aggregate(u0);
  for (std::size_t n = 1; n < kGridPoints; ++n) {
    const double u1 = -kUniverse + h * static_cast<double>(n);
    const double mu1 = aggregate(u1);
    den += 0.5 * h * (mu0 + mu1);
    num += h * (mu0 * (2.0 * u0 + u1) + mu1 * (u0 + 2.0 * u1)) / 6.0;
    u0 = u1;
    mu0 = mu1;
  }
  // A partition of unity makes some rule fire with strength >= 1/4 everywhere, so den > 0.
  return den > 0.0 ? num / den : 0.0;
}

}  // namespace rig::control::fuzzy
