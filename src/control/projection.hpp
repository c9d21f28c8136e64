#pragma once
// Box projection of adaptive estimates onto Omega = {p : p_min <= p <= p_max} (paper 001,
// assumption 3, eq. (12)), shared by aprise and arc. RT: noexcept, fixed-size Eigen.

#include <Eigen/Core>

namespace rig::control {

template <int N>
struct Box {
  Eigen::Matrix<double, N, 1> lo;
  Eigen::Matrix<double, N, 1> hi;

  // The nearest point of the box (component-wise clamp). For any p* inside the box,
  // |clamp(p)_i - p*_i| <= |p_i - p*_i| for every i: projecting never increases an estimation
  // error, which is what keeps the Lyapunov terms of both laws bounded.
  [[nodiscard]] Eigen::Matrix<double, N, 1> clamp(
      const Eigen::Matrix<double, N, 1>& p) const noexcept {
    return p.cwiseMax(lo).cwiseMin(hi);
  }
  [[nodiscard]] bool contains(const Eigen::Matrix<double, N, 1>& p) const noexcept {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
};

// The discontinuous projection of ARC (Yao's Proj, paper 001 sec. IV-2): the i-th component of
// the update rate `rate` is zeroed where the estimate sits on (or beyond) a bound and the rate
// points outward; elsewhere it passes unchanged.
template <int N>
[[nodiscard]] Eigen::Matrix<double, N, 1> project_rate(
    const Box<N>& box, const Eigen::Matrix<double, N, 1>& estimate,
    const Eigen::Matrix<double, N, 1>& rate) noexcept {
  Eigen::Matrix<double, N, 1> out = rate;
  for (int i = 0; i < N; ++i) {
    if ((estimate(i) >= box.hi(i) && rate(i) > 0.0) || (estimate(i) <= box.lo(i) && rate(i) < 0.0))
      out(i) = 0.0;
  }
  return out;
}

}  // namespace rig::control
