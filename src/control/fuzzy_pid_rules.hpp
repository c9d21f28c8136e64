#pragma once
// The Mamdani inference of `fuzzy_pid` (fuzzy_pid.hpp): memberships, rule tables, centroid.
//
// Universe. Both inputs are scaled into [-3, 3] (E = e_scale e, EC = de_scale de/dt, clamped,
// so beyond the range the outer label holds fully) and covered by seven triangles
// NB NM NS ZO PS PM PB centred at -3 .. 3 with half-width 1: at any point at most two labels
// are active and their degrees sum to 1 (a partition of unity).
//
// Rules. The classic self-tuning tables in the form most fuzzy-PID papers reproduce (Liu
// Jinkun, "Advanced PID control and MATLAB simulation", 2nd ed., 2004, sec. 4.x "fuzzy
// self-tuning PID", tables for dKp, dKi, dKd; e = r - y, ec = de/dt; rows e NB..PB, columns ec
// NB..PB). Their design intent, which the tests check: dKp falls monotonically along e and
// along ec (large negative e and ec: raise Kp; positive: lower it), dKi rises monotonically
// along both, dKp and dKi are ZO at (ZO, ZO) and odd about it to within one label, and dKd is
// small (|dKd| <= PS) for e in {ZO, PS}.
//
// Inference: rule strength = min(mu_e, mu_ec); each rule clips its consequent triangle at its
// strength; max aggregation; centroid over the output universe [-3, 3], on kGridPoints.

#include <array>
#include <cstddef>

namespace rig::control::fuzzy {

inline constexpr std::size_t kLabels = 7;  // NB NM NS ZO PS PM PB
inline constexpr double kUniverse = 3.0;
using Table = std::array<std::array<int, kLabels>, kLabels>;  // [e][ec], label index - 3

enum : int { NB = -3, NM = -2, NS = -1, ZO = 0, PS = 1, PM = 2, PB = 3 };

// clang-format off
inline constexpr Table kDeltaKp{{
    {PB, PB, PM, PM, PS, ZO, ZO},
    {PB, PB, PM, PS, PS, ZO, NS},
    {PM, PM, PM, PS, ZO, NS, NS},
    {PM, PM, PS, ZO, NS, NM, NM},
    {PS, PS, ZO, NS, NS, NM, NM},
    {PS, ZO, NS, NM, NM, NM, NB},
    {ZO, ZO, NM, NM, NM, NB, NB}}};
inline constexpr Table kDeltaKi{{
    {NB, NB, NM, NM, NS, ZO, ZO},
    {NB, NB, NM, NS, NS, ZO, ZO},
    {NB, NM, NS, NS, ZO, PS, PS},
    {NM, NM, NS, ZO, PS, PM, PM},
    {NM, NS, ZO, PS, PS, PM, PB},
    {ZO, ZO, PS, PS, PM, PB, PB},
    {ZO, ZO, PS, PM, PM, PB, PB}}};
inline constexpr Table kDeltaKd{{
    {PS, NS, NB, NB, NB, NM, PS},
    {PS, NS, NB, NM, NM, NS, ZO},
    {ZO, NS, NM, NM, NS, NS, ZO},
    {ZO, NS, NS, NS, NS, NS, ZO},
    {ZO, ZO, ZO, ZO, ZO, ZO, ZO},
    {PB, NS, PS, PS, PS, PS, PB},
    {PB, PM, PM, PM, PS, PS, PB}}};
// clang-format on

// RT. Degree of label k (0 = NB .. 6 = PB) at x, x clamped to [-3, 3].
[[nodiscard]] double membership(std::size_t k, double x) noexcept;

// RT. Mamdani min-max inference of `table` at the scaled inputs, centroid-defuzzified: a value
// in [-3, 3] (label units).
[[nodiscard]] double infer(const Table& table, double e_scaled, double ec_scaled) noexcept;

}  // namespace rig::control::fuzzy
