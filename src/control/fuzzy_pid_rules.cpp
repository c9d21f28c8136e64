#include "control/fuzzy_pid_rules.hpp"

#include <algorithm>
#include <cmath>

namespace rig::control::fuzzy {
namespace {

// Centroid grid over [-3, 3]: 0.05 label steps. A step this fine keeps the discretisation error
// of the centroid well below what the scaling factors resolve.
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
  double num = 0.0;
  double den = 0.0;
  for (std::size_t n = 0; n < kGridPoints; ++n) {
    const double u = -kUniverse + 2.0 * kUniverse * static_cast<double>(n) /
                                      static_cast<double>(kGridPoints - 1);
    double mu = 0.0;
    for (std::size_t k = 0; k < kLabels; ++k) {
      if (level[k] > 0.0) mu = std::max(mu, std::min(level[k], triangle(centre(k), u)));
    }
    // Trapezoidal weights: exact for the piecewise-linear aggregate between grid points.
    const double weight = (n == 0 || n + 1 == kGridPoints) ? 0.5 : 1.0;
    num += weight * mu * u;
    den += weight * mu;
  }
  // A partition of unity makes some rule fire with strength >= 1/4 everywhere, so den > 0.
  return den > 0.0 ? num / den : 0.0;
}

}  // namespace rig::control::fuzzy
