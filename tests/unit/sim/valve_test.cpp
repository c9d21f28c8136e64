#include "sim/valve.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rig::sim {
namespace {

ValveParams g761() {
  ValveParams v;
  v.k.fill(land_coefficient(19.0 / 60000.0, 70.0e5));
  return v;
}

TEST(Orifice, FlowFollowsSquareRootLawAwayFromZeroDrop) {
  const double k = 3.0e-7;
  for (double dp : {1.0e6, 3.5e6, 7.9e6}) {
    const double by_hand = k * 0.4 * std::sqrt(dp);
    // The documented regularisation error (dp_t / dp)^2 / 4: 2.5e-5 at 10 bar, 2e-6 at 35 bar.
    const double tol = 1.01 * 0.25 * (1.0e4 / dp) * (1.0e4 / dp) * by_hand;
    EXPECT_NEAR(orifice_flow(k, 0.4, dp, 1.0e4), by_hand, tol) << dp;
    EXPECT_NEAR(orifice_flow(k, 0.4, -dp, 1.0e4), -by_hand, tol) << dp;
  }
}

TEST(Orifice, ClosedLandPassesNothing) {
  EXPECT_EQ(orifice_flow(3.0e-7, 0.0, 5.0e6, 1.0e4), 0.0);
  EXPECT_EQ(orifice_flow(3.0e-7, -0.2, 5.0e6, 1.0e4), 0.0);
}

TEST(Orifice, IsLinearAndFiniteSlopedAtZeroDrop) {
  const double k = 3.0e-7;
  const double dpt = 1.0e4;
  // Slope k / sqrt(dp_t) for |dp| << dp_t.
  EXPECT_NEAR(orifice_flow(k, 1.0, 1.0, dpt), k / std::sqrt(dpt), 1e-6 * k / std::sqrt(dpt));
  EXPECT_EQ(orifice_flow(k, 1.0, 0.0, dpt), 0.0);
}

TEST(Valve, RatedFlowAtRatedDropWithFullOpening) {
  // No-load flow through both lands at 70 bar total: 35 bar per land, 19 L/min through each.
  const auto v = g761();
  const double ret = 1.0e5;
  const double supply = ret + 70.0e5;
  const double mid = 0.5 * (supply + ret);
  const auto q = valve_flows(v, 1.0, mid, mid, supply, ret);
  EXPECT_NEAR(q.into_a * 60000.0, 19.0, 1e-3);
  EXPECT_NEAR(q.out_of_b * 60000.0, 19.0, 1e-3);
  const auto qn = valve_flows(v, -1.0, mid, mid, supply, ret);
  EXPECT_NEAR(qn.into_a * 60000.0, -19.0, 1e-3);
}

TEST(Valve, BlockedSpoolOfCriticallyCentredValvePassesNothing) {
  const auto q = valve_flows(g761(), 0.0, 3.0e6, 9.0e6, 12.0e6, 1.0e5);
  EXPECT_EQ(q.into_a, 0.0);
  EXPECT_EQ(q.out_of_b, 0.0);
}

TEST(Valve, UnderlapLeaksAtNullTowardsTheMidPressure) {
  auto v = g761();
  v.lap.fill(0.02);
  const double ps = 12.0e6, pr = 1.0e5, pa = 8.0e6;
  const double k = v.k[0];
  // Eq. (26) at x_v = 0: both lands of port A open by u = 0.02.
  const double by_hand = k * 0.02 * (std::sqrt(ps - pa) - std::sqrt(pa - pr));
  const auto q = valve_flows(v, 0.0, pa, pa, ps, pr);
  EXPECT_NEAR(q.into_a, by_hand, 1e-4 * std::abs(by_hand));
  EXPECT_LT(q.into_a, 0.0);  // above mid pressure, A drains
}

TEST(Valve, OverlapIsADeadBand) {
  auto v = g761();
  v.lap.fill(-0.05);
  const double ps = 12.0e6, pr = 1.0e5, mid = 6.05e6;
  EXPECT_EQ(valve_flows(v, 0.04, mid, mid, ps, pr).into_a, 0.0);
  // Past the overlap only (x - 0.05) of the land is open.
  const double by_hand = v.k[0] * 0.03 * std::sqrt(ps - mid);
  EXPECT_NEAR(valve_flows(v, 0.08, mid, mid, ps, pr).into_a, by_hand, 1e-4 * by_hand);
}

TEST(Valve, NullOffsetShiftsTheSpool) {
  auto v = g761();
  v.null_offset = 0.05;
  const double ps = 12.0e6, pr = 1.0e5, mid = 6.05e6;
  auto centred = g761();
  const auto shifted = valve_flows(v, 0.0, mid, mid, ps, pr);
  const auto moved = valve_flows(centred, 0.05, mid, mid, ps, pr);
  EXPECT_DOUBLE_EQ(shifted.into_a, moved.into_a);
  EXPECT_GT(shifted.into_a, 0.0);
}

}  // namespace
}  // namespace rig::sim
