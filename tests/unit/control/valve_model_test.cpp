// The nominal valve model against hand computations on paper 000's valve (38 L/min at 70 bar).
#include "control/valve_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/read_section.hpp"

namespace rig::control {
namespace {

ValveModel paper000_valve() {
  auto p = testing::read_section(
      "valve: {rated_flow_L_per_min: 38, rated_drop_Pa: 7.0e6, supply_Pa: 8.0e6, "
      "return_Pa: 1.0e5}\n",
      "valve", [](config::Reader& r) { return read_valve_model(r); });
  EXPECT_EQ(p.errors, "");
  return p.cfg;
}

TEST(ValveModel, RatedInputAtRatedDropGivesRatedFlow) {
  ValveModel v = paper000_valve();
  // With p_S - p_R equal to the rated drop and no load, full input passes the rated flow.
  v.supply_Pa = 7.0e6 + v.return_Pa;
  EXPECT_NEAR(v.load_flow(10.0, 0.0), 38.0 / 60000.0, 1e-12);
  EXPECT_NEAR(v.load_flow(-5.0, 0.0), -19.0 / 60000.0, 1e-12);
}

TEST(ValveModel, LoadPressureReducesFlowOnlyInItsOwnDirection) {
  const ValveModel v = paper000_valve();
  const double kv = 38.0 / 60000.0 / (10.0 * std::sqrt(3.5e6));
  const double pl = 2.0e6;
  // Extending against +P_L: sqrt((8e6 - 1e5 - 2e6) / 2); retracting is helped by it.
  EXPECT_NEAR(v.load_flow(4.0, pl), 4.0 * kv * std::sqrt(0.5 * 5.9e6), 1e-12);
  EXPECT_NEAR(v.load_flow(-4.0, pl), -4.0 * kv * std::sqrt(0.5 * 9.9e6), 1e-12);
}

TEST(ValveModel, InverseRecoversTheInputAcrossSignsAndLoads) {
  const ValveModel v = paper000_valve();
  for (double pl : {-6.0e6, -1.0e6, 0.0, 2.5e6, 7.0e6}) {
    for (double u : {-9.5, -3.0, -0.01, 0.0, 0.02, 4.0, 9.9}) {
      EXPECT_NEAR(v.command_for_load_flow(v.load_flow(u, pl), pl, 10.0), u, 1e-9)
          << "u " << u << " P_L " << pl;
    }
  }
}

TEST(ValveModel, InverseSaturatesWhereNoInputCanDeliverTheFlow) {
  const ValveModel v = paper000_valve();
  // P_L beyond p_S - p_R: no extending flow is possible at all.
  EXPECT_DOUBLE_EQ(v.command_for_load_flow(1e-4, 8.0e6, 10.0), 10.0);
  // A flow larger than the full-open flow asks for more than the limit.
  EXPECT_DOUBLE_EQ(v.command_for_load_flow(-1.0, 0.0, 10.0), -10.0);
}

}  // namespace
}  // namespace rig::control
