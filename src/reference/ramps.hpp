#pragma once
// Piecewise-linear profile through points (t_i, y_i), holding y_0 before t_0 and y_n after t_n.
//
// blend_s = 0: sharp corners. d1 is the segment slope (0 while holding) and d2 = d3 = 0; the
// impulses of d2 at the corners are not represented, so a controller that feeds forward d2 sees
// none of them.
// blend_s > 0: each corner i (the end points too) is rounded over [t_i - b/2, t_i + b/2] by a
// quintic smoothstep of the slope, d1 = s_before + (s_after - s_before) S(u),
// S(u) = 10u^3 - 15u^4 + 6u^5, u = (t - t_i + b/2)/b. S' and S'' vanish at u = 0 and 1, so d1, d2
// and d3 are continuous everywhere (d3 bounded by 5.77 |ds| / b^2). The value integrates d1:
// y = y_i - s_before b/2 + s_before (t - t_a) + ds b I(u), I(u) = 2.5u^4 - 3u^5 + u^6, which
// meets the straight segments at both window ends and passes 5/64 ds b off the corner point.

#include <memory>
#include <vector>

#include "rig/config.hpp"
#include "rig/trajectory.hpp"

namespace rig::reference {

class Ramps final : public Trajectory {
 public:
  // t_s strictly increasing, same size as values (>= 1); blend_s no longer than any segment.
  Ramps(std::vector<double> t_s, std::vector<double> values, double blend_s);
  [[nodiscard]] Derivatives at(double t_s) const noexcept override;

 private:
  [[nodiscard]] Derivatives blend(std::size_t corner, double t_s) const noexcept;
  [[nodiscard]] double slope_before(std::size_t corner) const noexcept;
  [[nodiscard]] double slope_after(std::size_t corner) const noexcept;
  std::vector<double> t_;
  std::vector<double> y_;
  std::vector<double> slope_;  // of segment k, between points k and k + 1
  double blend_s_;
};

// Keys: points: [{t_s, value}, ...] (2..10000, t_s strictly increasing), blend_s = 0 (no longer
// than the shortest segment).
std::unique_ptr<Trajectory> make_ramps(config::Reader& r);

}  // namespace rig::reference
