#pragma once
// Natural cubic spline through knots (t_i, y_i): C2, with y'' = 0 at both ends. Built once
// (allocates); evaluation is a binary search plus a cubic, RT-safe. Outside [t_0, t_n] the end
// values hold with zero derivatives (so d1 steps at the ends unless the data start and end flat).
//
// Second derivatives M_i from the tridiagonal system (Thomas algorithm, diagonally dominant)
//   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (D_i - D_{i-1}),  D_i = dy_i / h_i,
// and per segment, with u = t - t_i:
//   y = y_i + b u + c u^2 + d u^3,  b = D_i - h_i (2 M_i + M_{i+1}) / 6,  c = M_i / 2,
//   d = (M_{i+1} - M_i) / (6 h_i);  d3 = 6 d is piecewise constant.

#include <vector>

#include "rig/signals.hpp"

namespace rig::reference {

class CubicSpline {
 public:
  // t strictly increasing, t.size() == y.size() >= 2.
  CubicSpline(std::vector<double> t, const std::vector<double>& y);
  [[nodiscard]] Derivatives at(double t) const noexcept;
  [[nodiscard]] double front_t() const noexcept { return t_.front(); }
  [[nodiscard]] double back_t() const noexcept { return t_.back(); }

 private:
  struct Segment {
    double a, b, c, d;
  };
  std::vector<double> t_;
  std::vector<Segment> segments_;  // one per interval, plus the last knot's value in a
};

}  // namespace rig::reference
