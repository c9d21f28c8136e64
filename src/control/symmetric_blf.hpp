#pragma once
// The time-varying bounds k_bi(t) of paper 003's symmetric barrier Lyapunov functions
// V_i = 1/2 ln(k_bi^2 / (k_bi^2 - z_i^2)) (eqs. (22), (29), (36)) and the BLF term
// phi_i = z_i / (k_bi^2 - z_i^2) of the control laws.
//
// Section 4 prints the bounds with the operators between terms partly lost:
//   4.1  "k b 1 = k b 3 = 400 + 100 e 2 * t 10 e sin ( π t / 4 ) , k b 2 = 0.5 + e 5 t"
//   4.2  "k b 1 = k b 3 = 200 + 100 e 2 * t 10 e sin ( π t / 4 ) 5 e sin ( π t / 2 )"
// The extraction keeps every "+" and drops every minus sign (as in eqs. (19)-(36)), so we read
//   k_b1(t) = k_b3(t) = 400 + 100 e^{-2t} - 10 e^{sin(pi t / 4)}                      (4.1)
//   k_b1(t) = k_b3(t) = 200 + 100 e^{-2t} - 10 e^{sin(pi t / 4)} - 5 e^{sin(pi t / 2)}  (4.2)
//   k_b2(t) = 0.5 + e^{-5t}
// (e^{+2t}, e^{+5t} would make the bounds grow without limit, i.e. no constraint at all). The
// general form shipped is
//   k_b(t) = base + transient e^{-rate t} - sum_j ripple_j e^{sin(omega_j t)},   j <= 2,
// in the unit of its error: kN for z1 = F_s - y_d and z3 = F_P - alpha2 (the paper's force
// unit, see adaptive_nn.hpp), m/s for z2 = xdot_L - alpha1. t is the time since the controller
// was armed. Its minimum over t is base - e sum_j ripple_j (transient >= 0), which must be > 0.
// The paper omits the k_b' term of V_i' (the time-varying BLF's -z^2 k_b'/(k_b (k_b^2 - z^2)));
// so do we: |k_b'/k_b| < 0.03 /s after the first second for all three bounds.

#include <array>
#include <cstddef>

#include "rig/config.hpp"

namespace rig::control {

struct SymmetricBound {
  struct Ripple {
    double amplitude = 0.0;
    double radps = 0.0;
  };
  double base = 1.0;
  double transient = 0.0;
  double transient_rate_per_s = 0.0;
  std::array<Ripple, 2> ripples{};

  [[nodiscard]] double at(double t_s) const noexcept;
  [[nodiscard]] double floor() const noexcept;  // the smallest value at(t) can take
};

// The barrier never lets |z| reach k_b: beyond kBlfMaxRatio k_b the error is held there (the
// term then stays finite, see clamp_to_barrier) and the violation is reported by the caller.
inline constexpr double kBlfMaxRatio = 0.99;

// phi = z / (k_b^2 - z^2) with z clamped to +/- kBlfMaxRatio k_b (the clamped z is returned in
// z_used). RT.
[[nodiscard]] double blf_term(double z, double kb, double& z_used) noexcept;

// Reads {base, transient: 0, transient_rate_per_s: 0, ripples: [{amplitude, radps}] (<= 2)};
// reports a bound that can reach zero. Calls r.done(). Non-RT.
SymmetricBound read_symmetric_bound(config::Reader& r);

}  // namespace rig::control
