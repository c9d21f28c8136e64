#pragma once
// The two-layer network of paper 003 (eq. (12), after Lewis et al. 1996): U(z) = W^T sigma(V^T z)
// with In inputs, Hidden sigmoid neurons and one output, its Taylor-linearised error (Lemma 2,
// eq. (13)) and the sigma-modification adaptation laws of eqs. (20)-(21), (27)-(28), (35)-(36).
// Sizes are compile-time (fixed-size Eigen): nothing allocates.
//
// sigma(a) = 1 / (1 + e^{-10 a}) elementwise (eq. (12)), so sigma'(a) = 10 sigma (1 - sigma); the
// paper's sigma_hat' is diag(sigma'(V_hat^T z)).
//
// Adaptation. With the network output N_hat entering the closed-loop error dynamics of z_i as
// z_i' = ... + (N_hat - N*) (the sign the control laws (19), (26), (34) give it, see
// adaptive_nn_law.hpp), Lemma 2 splits N_hat - N* = W~^T (s - s' V_hat^T z) + W_hat^T s' V~^T z
// + d_r, and the BLF term phi_i z_i' of V_i' carries phi_i times that. The laws that cancel the
// first two products in V_i' = ... + W~^T F^{-1} W_hat' + tr(V~^T Gamma^{-1} V_hat') are
//   W_hat' = -F     [phi (s - s' V_hat^T z) + o W_hat]                       (20), (27), (35)
//   V_hat' = -Gamma [phi z (s' W_hat)^T      + gamma V_hat]                   (21), (28), (36)
// The printed laws lose every minus sign: read with a plus on the phi terms they are the laws
// of a network entering with the opposite sign, and a plus on o W_hat / gamma V_hat would make
// the "sigma-modification" an anti-leak that grows the weights exponentially; the -o W_hat,
// -gamma V_hat leak is what eq. (40)-(41) use (-o W~^T W_hat <= -o/2 |W~|^2 + o/2 |W*|^2).
// F_i = F I and Gamma_i = Gamma I (section 4), so both are scalars here.
//
// The robust magnitudes of eq. (19)/(26)/(34): |z W_hat^T s'|_F^2 = |z|^2 |s' W_hat|^2 (a rank-one
// outer product) and |s' V_hat^T z|^2.

#include <Eigen/Core>
#include <cmath>

namespace rig::control {

inline constexpr double kNnSlope = 10.0;  // the 10 of sigma(x) = 1 / (1 + e^{-10 x})

template <int In, int Hidden>
struct NnLayer {
  using Input = Eigen::Matrix<double, In, 1>;
  using Neurons = Eigen::Matrix<double, Hidden, 1>;
  using InnerWeights = Eigen::Matrix<double, In, Hidden>;

  struct Eval {
    Neurons a;            // V_hat^T z
    Neurons s;            // sigma(a)
    Neurons ds;           // sigma'(a), the diagonal of s'
    double out = 0.0;     // W_hat^T s
    double robust = 0.0;  // |z W_hat^T s'|_F^2 + |s' V_hat^T z|^2
  };
  struct Rates {
    Neurons w_dot;
    InnerWeights v_dot;
  };

  Neurons w = Neurons::Zero();            // W_hat
  InnerWeights v = InnerWeights::Zero();  // V_hat (the paper's theta_hat)

  [[nodiscard]] Eval eval(const Input& z) const noexcept {
    Eval e;
    e.a = v.transpose() * z;
    e.s = (1.0 + (-kNnSlope * e.a.array()).exp()).inverse().matrix();
    e.ds = (kNnSlope * e.s.array() * (1.0 - e.s.array())).matrix();
    e.out = w.dot(e.s);
    e.robust =
        z.squaredNorm() * e.ds.cwiseProduct(w).squaredNorm() + e.ds.cwiseProduct(e.a).squaredNorm();
    return e;
  }

  // The continuous laws above at this state, for BLF term phi.
  [[nodiscard]] Rates rates(const Input& z, const Eval& e, double phi, double f_gain, double o,
                            double gamma_gain, double gamma) const noexcept {
    Rates r;
    r.w_dot = -f_gain * (phi * (e.s - e.ds.cwiseProduct(e.a)) + o * w);
    r.v_dot = -gamma_gain * (phi * z * e.ds.cwiseProduct(w).transpose() + gamma * v);
    return r;
  }

  // Forward Euler over one period: the rates were evaluated at the start of the period.
  void integrate(const Rates& r, double dt) noexcept {
    w += dt * r.w_dot;
    v += dt * r.v_dot;
  }

  [[nodiscard]] bool finite() const noexcept { return w.allFinite() && v.allFinite(); }
};

}  // namespace rig::control
