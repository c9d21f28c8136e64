#pragma once
// The Mamdani inference of `fuzzy_pid` (fuzzy_pid.hpp): memberships, rule tables, centroid.
//
// Universe. Both inputs are scaled into [-3, 3] (E = e_scale e, EC = de_scale de/dt, clamped,
// so beyond the range the outer label holds fully) and covered by seven triangles
// NB NM NS ZO PS PM PB centred at -3 .. 3 with half-width 1: at any point at most two labels
// are active and their degrees sum to 1 (a partition of unity).
//
// Rules. The classic self-tuning tables for dKp, dKi, dKd that most fuzzy-PID papers reproduce
// (Liu Jinkun, "Advanced PID control and MATLAB simulation", 2nd ed., 2004, "fuzzy self-tuning
// PID"; e = r - y, ec = de/dt; rows e NB..PB, columns ec NB..PB), with one correction: their
// rows e > 0 are replaced by the mirror image of their rows e < 0, T[6-i][6-j] = T[i][j].
// Why. The tables come with verbal rules that depend only on |e|, |ec| and sign(e ec) (error
// growing or shrinking): |e| large -> Kp up, Ki down (no windup), Kd down; e ec > 0 (error
// growing) -> Kp up more; e ec < 0 (error already shrinking) -> Kp at or below base. Such
// rules are even under (e, ec) -> (-e, -ec). The published rows e < 0 follow them; the
// published rows e > 0 are (to within a label) their negatives, an odd table, which contradicts
// them: at (PB, ZO) it lowers Kp by NM. Because the scheduled gain multiplies e, an odd
// dKp(e) ~ -c e makes Kp e = kp e - c e^2 a one-signed, rectifying term (the loop is then stiffer
// for e < 0 than for e > 0), and an odd dKi ~ +c e integrates c e^2 >= 0 whatever the sign of e,
// a drift the loop must balance with a mean error. With even tables the law is odd, u(-e) =
// -u(e), as a PID's is. The ZO rows of the published dKp and dKi tables (PM PM PS ZO NS NM NM,
// NM NM NS ZO PS PM PM) are odd along ec and become ZO, the mean of each row and its mirror, so
// on e = 0 the base gains act; the published dKd ZO row is already even.
// What the tests check: even symmetry; dKp = dKi = 0 on the row e = ZO; where the error grows
// (e ec >= 0) dKp does not fall and dKi does not rise with |e|; in every row dKp does not rise
// and dKi does not fall from "growing" to "shrinking"; dKd <= 0 except at the extreme rates
// |EC| = PB (Kd is lowered at large |e|, where the D term on dy/dt only slows the response).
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
    {ZO, ZO, ZO, ZO, ZO, ZO, ZO},
    {NS, NS, ZO, PS, PM, PM, PM},
    {NS, ZO, PS, PS, PM, PB, PB},
    {ZO, ZO, PS, PM, PM, PB, PB}}};
inline constexpr Table kDeltaKi{{
    {NB, NB, NM, NM, NS, ZO, ZO},
    {NB, NB, NM, NS, NS, ZO, ZO},
    {NB, NM, NS, NS, ZO, PS, PS},
    {ZO, ZO, ZO, ZO, ZO, ZO, ZO},
    {PS, PS, ZO, NS, NS, NM, NB},
    {ZO, ZO, NS, NS, NM, NB, NB},
    {ZO, ZO, NS, NM, NM, NB, NB}}};
inline constexpr Table kDeltaKd{{
    {PS, NS, NB, NB, NB, NM, PS},
    {PS, NS, NB, NM, NM, NS, ZO},
    {ZO, NS, NM, NM, NS, NS, ZO},
    {ZO, NS, NS, NS, NS, NS, ZO},
    {ZO, NS, NS, NM, NM, NS, ZO},
    {ZO, NS, NM, NM, NB, NS, PS},
    {PS, NM, NB, NB, NB, NS, PS}}};
// clang-format on

// RT. Degree of label k (0 = NB .. 6 = PB) at x, x clamped to [-3, 3].
[[nodiscard]] double membership(std::size_t k, double x) noexcept;

// RT. Mamdani min-max inference of `table` at the scaled inputs, centroid-defuzzified: a value
// in [-3, 3] (label units).
[[nodiscard]] double infer(const Table& table, double e_scaled, double ec_scaled) noexcept;

}  // namespace rig::control::fuzzy
