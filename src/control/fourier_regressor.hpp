#pragma once
// The Fourier regressor of paper 001 eq. (11): phi = [1, cos wt, sin wt, ..., cos mwt, sin mwt]
// with w = 2 pi / T of the known reference period T, and its analytic time derivative. Sized
// for a compile-time maximum of kMaxHarmonics; entries above the configured m stay zero, so the
// fixed-size vectors cost nothing to carry and nothing allocates. RT: noexcept.

#include <Eigen/Core>
#include <cmath>

namespace rig::control {

inline constexpr int kMaxHarmonics = 8;
inline constexpr int kFourierSize = 1 + 2 * kMaxHarmonics;
using FourierVector = Eigen::Matrix<double, kFourierSize, 1>;

struct FourierRegressor {
  int harmonics = 2;       // m
  double omega_radps = 0;  // w = 2 pi / T

  // phi(t), phi'(t) and phi''(t). Component 0 is the constant A_0/2 term, whose derivatives
  // are 0.
  void evaluate(double t_s, FourierVector& phi, FourierVector& dphi,
                FourierVector& ddphi) const noexcept {
    phi.setZero();
    dphi.setZero();
    ddphi.setZero();
    phi(0) = 1.0;
    for (int n = 1; n <= harmonics; ++n) {
      const double w = n * omega_radps;
      const double c = std::cos(w * t_s);
      const double s = std::sin(w * t_s);
      phi(2 * n - 1) = c;
      phi(2 * n) = s;
      dphi(2 * n - 1) = -w * s;
      dphi(2 * n) = w * c;
      ddphi(2 * n - 1) = -w * w * c;
      ddphi(2 * n) = -w * w * s;
    }
  }
};

}  // namespace rig::control
