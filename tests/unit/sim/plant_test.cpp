// Plant physics against hand-computed invariants.
#include "sim/plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sim_test_util.hpp"

namespace rig::sim {
namespace {

using testing::frictionless;
using testing::load_rig;

TEST(Cylinder, BlockedPortPressureRiseIsBetaQOverV) {
  const auto p = load_rig("paper000");
  const auto& c = p.cylinder;
  const double q = 1.0e-5;
  for (double x : {-0.03, 0.0, 0.02}) {
    const auto r = chamber_rates(c, x, 0.0, 4.0e6, 4.0e6, q, 0.0, 0.0);
    EXPECT_NEAR(r.dpa, c.bulk_modulus_Pa * q / (c.volume_a_m3 + c.area_a_m2 * x), 1.0) << x;
  }
}

TEST(Plant, BlockedPistonPressureRisesAtBetaQOverV) {
  // A piston too heavy to move, large chambers so that the pressure changes slowly while the
  // spool settles; then dp_a/dt must equal beta * K x sqrt(p_S - p_a) / V_a.
  auto p = frictionless(load_rig("paper000"));
  p.mechanics.mass_kg = 1.0e12;
  p.mechanics.specimen.stiffness_N_per_m = 0.0;
  p.cylinder.volume_a_m3 = p.cylinder.volume_b_m3 = 1.0;
  Plant plant(p, {});
  plant.set_spool_command(0.2);
  ASSERT_TRUE(plant.advance_to(0.1, 1e-5));  // spool at 120 Hz has settled
  ASSERT_NEAR(plant.state().spool, 0.2, 1e-6);
  const double pa0 = plant.state().pressure_a_Pa;
  const double h = 1.0e-3;
  ASSERT_TRUE(plant.advance_to(0.1 + h, 1e-5));
  const double pa1 = plant.state().pressure_a_Pa;
  const double pm = 0.5 * (pa0 + pa1);
  const double by_hand = p.cylinder.bulk_modulus_Pa * p.valve.k[0] * 0.2 *
                         std::sqrt(p.supply_Pa - pm) / p.cylinder.volume_a_m3;
  EXPECT_NEAR((pa1 - pa0) / h, by_hand, 1e-3 * by_hand);
}

// Period of a free oscillation from the upward zero crossings of the velocity.
double measured_omega(Plant& plant, double duration, double h) {
  std::vector<double> crossings;
  double prev = plant.state().velocity_mps;
  const double dt = 1.0e-5;
  for (double t = dt; t <= duration; t += dt) {
    EXPECT_TRUE(plant.advance_to(t, h));
    const double v = plant.state().velocity_mps;
    if (prev < 0.0 && v >= 0.0) crossings.push_back(t - dt * v / (v - prev));
    prev = v;
  }
  EXPECT_GE(crossings.size(), 3u);
  if (crossings.size() < 2) return 0.0;
  const double period =
      (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  return 2.0 * M_PI / period;
}

TEST(Plant, FreeOscillationHasHydraulicNaturalFrequency) {
  for (const char* rig : {"paper000", "paper003", "paper004"}) {
    const auto p = frictionless(load_rig(rig));
    const auto& c = p.cylinder;
    // k = beta A_a^2 / V_a + beta A_b^2 / V_b + k_specimen (closed valve, small motion).
    const double k = c.bulk_modulus_Pa * (c.area_a_m2 * c.area_a_m2 / c.volume_a_m3 +
                                          c.area_b_m2 * c.area_b_m2 / c.volume_b_m3) +
                     p.mechanics.specimen.stiffness_N_per_m;
    const double by_hand = std::sqrt(k / p.mechanics.mass_kg);
    InitialState init;
    init.velocity_mps = 1.0e-3;
    Plant plant(p, init);
    const double omega = measured_omega(plant, 20.0 * 2.0 * M_PI / by_hand, suggested_step_s(p));
    EXPECT_NEAR(omega, by_hand, 0.02 * by_hand) << rig;
    EXPECT_NEAR(natural_frequency_radps(p), by_hand, 1e-9 * by_hand) << rig;
  }
}

TEST(Plant, LeakageEqualisesLockedChambersWithTimeConstant) {
  // Locked piston, closed valve: d(p_a - p_b)/dt = -beta C_L (1/V_a + 1/V_b) (p_a - p_b).
  auto p = frictionless(load_rig("paper004"));
  p.mechanics.mass_kg = 1.0e12;
  p.mechanics.specimen.stiffness_N_per_m = 0.0;
  const auto& c = p.cylinder;
  const double tau = 0.05;
  p.cylinder.leakage_m3_per_s_Pa =
      1.0 / (tau * c.bulk_modulus_Pa * (1.0 / c.volume_a_m3 + 1.0 / c.volume_b_m3));
  InitialState init;
  init.pressure_a_Pa = 10.0e6;
  init.pressure_b_Pa = 2.0e6;
  Plant plant(p, init);
  ASSERT_TRUE(plant.advance_to(tau, suggested_step_s(p)));
  const double dp = plant.state().pressure_a_Pa - plant.state().pressure_b_Pa;
  EXPECT_NEAR(dp, 8.0e6 * std::exp(-1.0), 1e-3 * 8.0e6);
  // Leakage only moves oil from A to B: the compliance-weighted sum is conserved.
  const double sum0 = 10.0e6 * c.volume_a_m3 + 2.0e6 * c.volume_b_m3;
  const double sum =
      plant.state().pressure_a_Pa * c.volume_a_m3 + plant.state().pressure_b_Pa * c.volume_b_m3;
  EXPECT_NEAR(sum, sum0, 1e-6 * sum0);
}

TEST(Plant, NullOffsetDrivesTheActuatorAtZeroCommand) {
  auto p = load_rig("paper000");
  p.valve.null_offset = 0.02;
  Plant plant(p, {});
  const double pa0 = plant.state().pressure_a_Pa;
  ASSERT_TRUE(plant.advance_to(0.2, suggested_step_s(p)));
  EXPECT_GT(plant.state().pressure_a_Pa, pa0 + 1.0e5);
  EXPECT_GT(plant.force_N(), 100.0);  // pushes on the specimen
}

TEST(Plant, OverlapHoldsTheActuatorForSmallCommands) {
  auto p = load_rig("paper000");
  p.valve.lap.fill(-0.05);
  p.cylinder.leakage_m3_per_s_Pa = 0.0;
  Plant plant(p, {});
  plant.set_spool_command(0.04);  // inside the 5 % overlap
  const auto before = plant.state();
  ASSERT_TRUE(plant.advance_to(0.3, suggested_step_s(p)));
  EXPECT_EQ(plant.state().pressure_a_Pa, before.pressure_a_Pa);
  EXPECT_EQ(plant.state().pressure_b_Pa, before.pressure_b_Pa);
  plant.set_spool_command(0.08);
  ASSERT_TRUE(plant.advance_to(0.5, suggested_step_s(p)));
  EXPECT_GT(plant.force_N(), 100.0);
}

TEST(Plant, ConstantD1IsAForceInNewtons) {
  // Closed critically-centred valve: d1 compresses oil and specimen in parallel, so the load
  // cell sees k_s / (k_h + k_s) of it once the motion has died out.
  auto p = load_rig("paper000");
  p.mechanics.friction = FrictionParams{};
  p.mechanics.friction.viscous_Ns_per_m = 2.0e4;  // settle quickly
  p.cylinder.leakage_m3_per_s_Pa = 0.0;
  Plant plant(p, {});
  plant.set_disturbance_offset(800.0, 0.0);
  ASSERT_TRUE(plant.advance_to(1.0, suggested_step_s(p)));
  const double kh = hydraulic_stiffness(p.cylinder, 0.0);
  const double ks = p.mechanics.specimen.stiffness_N_per_m;
  EXPECT_NEAR(plant.force_N(), 800.0 * ks / (kh + ks), 0.01 * 800.0 * ks / (kh + ks));
  EXPECT_NEAR(plant.d1_N(), 800.0, 0.0);
}

TEST(Plant, ConstantD2RaisesLoadPressureAtD2PaPerSecond) {
  auto p = frictionless(load_rig("paper000"));
  p.mechanics.mass_kg = 1.0e12;  // locked piston at mid-stroke
  p.mechanics.specimen.stiffness_N_per_m = 0.0;
  Plant plant(p, {});
  plant.set_disturbance_offset(0.0, 5.0e7);
  const auto s0 = plant.state();
  ASSERT_TRUE(plant.advance_to(0.01, suggested_step_s(p)));
  const auto& s = plant.state();
  const double dpl = (s.pressure_a_Pa - s.pressure_b_Pa) - (s0.pressure_a_Pa - s0.pressure_b_Pa);
  EXPECT_NEAR(dpl / 0.01, 5.0e7, 1e-3 * 5.0e7);
  EXPECT_NEAR((s.pressure_a_Pa - s0.pressure_a_Pa) / 0.01, 2.5e7, 1e-3 * 2.5e7);
}

TEST(Plant, FarEndFollowsTheCommandedPolynomialWithinACycle) {
  Plant plant(load_rig("paper000"), {});
  plant.set_far_end({0.001, 0.01, 2.0, 0.0});
  ASSERT_TRUE(plant.advance_to(0.004, 1e-5));
  EXPECT_NEAR(plant.far_end_position_m(), 0.001 + 0.01 * 0.004 + 0.5 * 2.0 * 0.004 * 0.004, 1e-15);
  EXPECT_NEAR(plant.far_end_velocity_mps(), 0.01 + 2.0 * 0.004, 1e-15);
}

TEST(Plant, PressuresStayPhysicalUnderViolentCommands) {
  for (const char* rig : {"paper000", "paper003", "paper004"}) {
    const auto p = load_rig(rig);
    Plant plant(p, {});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double floor = p.cylinder.cavitation_Pa;
    const double ceiling = p.cylinder.relief.cracking_Pa + p.cylinder.relief.override_Pa;
    double lowest = 1e300, highest = 0.0;
    const double h = suggested_step_s(p);
    for (int cycle = 1; cycle <= 3000; ++cycle) {
      if (cycle % 7 == 0) plant.set_spool_command(u(rng) > 0.0 ? 1.0 : -1.0);  // bang-bang
      if (cycle % 50 == 0) plant.set_far_end({plant.far_end_position_m(), 0.1 * u(rng), 0.0, 0.0});
      ASSERT_TRUE(plant.advance_to(1.0e-3 * cycle, h)) << rig << " cycle " << cycle;
      const auto& s = plant.state();
      lowest = std::min({lowest, s.pressure_a_Pa, s.pressure_b_Pa});
      highest = std::max({highest, s.pressure_a_Pa, s.pressure_b_Pa});
      ASSERT_LE(std::abs(s.spool), 1.0);
    }
    EXPECT_GE(lowest, floor) << rig;
    EXPECT_LE(highest, ceiling) << rig;
    // The commands were violent enough to reach both bounds' neighbourhoods.
    EXPECT_LT(lowest, 0.35 * p.supply_Pa) << rig;
    EXPECT_GT(highest, 0.65 * p.supply_Pa) << rig;
  }
}

TEST(Plant, RejectsTimeGoingBackwards) {
  Plant plant(load_rig("paper000"), {});
  ASSERT_TRUE(plant.advance_to(0.01, 1e-5));
  EXPECT_FALSE(plant.advance_to(0.005, 1e-5));
  EXPECT_TRUE(plant.advance_to(0.01, 1e-5));
}

}  // namespace
}  // namespace rig::sim
