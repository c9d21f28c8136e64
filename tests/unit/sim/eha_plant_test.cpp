// Paper 002's pump-controlled EHA against hand-computed invariants.
#include "sim/eha_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "eha_test_util.hpp"

namespace rig::sim {
namespace {

using testing::load_eha;

EhaParams leak_free(EhaParams p) {
  p.pump.leakage_m3_per_s_Pa = 0.0;
  p.cylinder.leakage_m3_per_s_Pa = 0.0;
  return p;
}

double step_of(const EhaParams& p) {
  return suggested_step_s(p);
}

TEST(EhaParams, Paper002LoadsAndItsStepResolvesTheHydraulicMode) {
  const auto p = load_eha();
  EXPECT_DOUBLE_EQ(p.mechanics.mass_kg, 50.0);
  // omega_h at x = 0 from the rig file's own numbers: beta (A_H^2/V01 + A_R^2/V02) / m.
  const auto& c = p.cylinder;
  const double k0 = c.bulk_modulus_Pa * (c.area_a_m2 * c.area_a_m2 / c.volume_a_m3 +
                                         c.area_b_m2 * c.area_b_m2 / c.volume_b_m3);
  EXPECT_GE(natural_frequency_radps(p), std::sqrt(k0 / 50.0));
  EXPECT_LE(step_of(p), 0.05 / natural_frequency_radps(p));
  EXPECT_GT(step_of(p), 5.0e-6);  // stays usable at 1 kHz
}

TEST(EhaParams, RequiresTheReliefValvesAndRejectsASpecimen) {
  const std::string yaml = R"(
reservoir_Pa: 3e5
pump: {displacement_m3_per_rad: 1.6e-6}
check_valves: {gain_m3_per_s_Pa: 2e-9}
cylinder: {area_a_m2: 2e-3, area_b_m2: 1.3e-3, volume_a_m3: 4e-4, volume_b_m3: 3e-4,
           stroke_m: 0.3, bulk_modulus_Pa: 7e8}
mechanics: {mass_kg: 50, specimen: {stiffness_N_per_m: 1e6}}
drive: {inertia_kg_m2: 7e-3, torque_limit_Nm: 70, speed_limit_radps: 314}
)";
  auto doc = config::load_text(yaml, "test.yaml", {});
  read_eha(*doc.root);
  const auto report = config::report(*doc.context);
  EXPECT_NE(report.find("relief"), std::string::npos) << report;
  EXPECT_NE(report.find("specimen"), std::string::npos) << report;
}

TEST(EhaPlant, InitialPressuresBalanceTheLoadWithTheLowSideAtReservoir) {
  const auto p = load_eha();
  EhaPlant plant(p);
  plant.set_external_force_N(8000.0);
  plant.reset({});
  const auto& s = plant.state();
  EXPECT_NEAR(plant.hydraulic_force_N(), 8000.0, 1e-6);
  EXPECT_DOUBLE_EQ(s.pressure_rod_Pa, p.reservoir_Pa);
  plant.set_external_force_N(-8000.0);
  plant.reset({});
  EXPECT_NEAR(plant.hydraulic_force_N(), -8000.0, 1e-6);
  EXPECT_DOUBLE_EQ(plant.state().pressure_head_Pa, p.reservoir_Pa);
}

TEST(EhaPlant, PumpStoppedLeakFreeHoldsALoadStepAtStaticEquilibrium) {
  const auto p = leak_free(load_eha());
  EhaPlant plant(p);
  const double f = 10000.0;
  plant.set_external_force_N(f);  // a 10 kN step onto a rod balanced at F = 0
  ASSERT_TRUE(plant.advance_to(3.0, step_of(p)));
  const auto& s = plant.state();
  EXPECT_NEAR(s.velocity_mps, 0.0, 1e-7);
  EXPECT_NEAR(plant.drive().speed_radps(), 0.0, 1e-6);
  // Eq. (1) at rest: P_H A_H - P_R A_R = F; the rod side, the lower line, is on the shuttle at
  // P_res.
  EXPECT_NEAR(plant.hydraulic_force_N(), f, 1.0);
  EXPECT_NEAR(s.pressure_rod_Pa, p.reservoir_Pa, 1.0);
  const auto& c = p.cylinder;
  EXPECT_NEAR(s.pressure_head_Pa, (f + p.reservoir_Pa * c.area_b_m2) / c.area_a_m2, 1.0e3);
  // The trapped head oil was compressed: the rod gave way by V01 dP / (beta A_H) and the motor
  // was pushed back only transiently (its integral pulled it back).
  const double dp = s.pressure_head_Pa - p.reservoir_Pa;
  const double give = -p.cylinder.volume_a_m3 * dp / (c.bulk_modulus_Pa * c.area_a_m2);
  EXPECT_LT(s.position_m, 0.0);
  EXPECT_NEAR(s.position_m, give, 0.3 * std::abs(give));
}

// Runs at a constant speed command from x0 until the hydraulic transient has died out.
EhaPlant run_at_speed(const EhaParams& p, double omega, double x0, double t) {
  EhaPlant plant(p, {x0});
  plant.set_speed_command_radps(omega);
  EXPECT_TRUE(plant.advance_to(t, step_of(p)));
  return plant;
}

TEST(EhaPlant, ExtendingVelocityIsPumpFlowOverHeadArea) {
  const auto p = load_eha();
  const auto plant = run_at_speed(p, 100.0, -0.12, 1.0);
  const auto& s = plant.state();
  const double w = plant.drive().speed_radps();
  EXPECT_NEAR(w, 100.0, 1e-3);
  // Head-chamber continuity, eqs. (2)-(4), at constant pressure: A_H v = D w - (k + C_t) dP.
  const double dp = s.pressure_head_Pa - s.pressure_rod_Pa;
  const double leak = (p.pump.leakage_m3_per_s_Pa + p.cylinder.leakage_m3_per_s_Pa) * dp;
  const double by_hand = (p.pump.displacement_m3_per_rad * w - leak) / p.cylinder.area_a_m2;
  EXPECT_NEAR(s.velocity_mps, by_hand, 1e-4 * by_hand);
  EXPECT_GT(leak, 0.0);
}

TEST(EhaPlant, RetractingVelocityIsPumpFlowOverRodArea) {
  const auto p = load_eha();
  const auto plant = run_at_speed(p, -100.0, 0.12, 1.0);
  const auto& s = plant.state();
  const double w = plant.drive().speed_radps();
  // Rod-chamber continuity: -A_R v = -(D w - (k + C_t) dP)  (eq. (2), second line).
  const double dp = s.pressure_head_Pa - s.pressure_rod_Pa;
  const double leak = (p.pump.leakage_m3_per_s_Pa + p.cylinder.leakage_m3_per_s_Pa) * dp;
  const double by_hand = (p.pump.displacement_m3_per_rad * w - leak) / p.cylinder.area_b_m2;
  EXPECT_NEAR(s.velocity_mps, by_hand, 1e-4 * std::abs(by_hand));
  // The surplus head oil, (A_H - A_R) |v|, leaves through the shuttle (v1's path) into the
  // reservoir.
  const double surplus = (p.cylinder.area_a_m2 - p.cylinder.area_b_m2) * s.velocity_mps;
  EXPECT_NEAR(plant.flows().v1_m3ps, surplus, 2e-3 * std::abs(surplus));
}

TEST(EhaPlant, RetractsFasterThanItExtendsByTheAreaRatio) {
  const auto p = leak_free(load_eha());
  const double v_out = run_at_speed(p, 150.0, -0.12, 1.0).state().velocity_mps;
  const double v_in = run_at_speed(p, -150.0, 0.12, 1.0).state().velocity_mps;
  EXPECT_NEAR(-v_in / v_out, p.cylinder.area_a_m2 / p.cylinder.area_b_m2, 1e-4);
}

TEST(EhaPlant, CheckValveFeedsTheSuckedRodChamberFromTheReservoir) {
  auto p = load_eha();
  p.check_valves.shuttle = false;  // the paper's plain check valves
  const auto plant = run_at_speed(p, 200.0, -0.12, 1.0);
  const auto& s = plant.state();
  const auto& c = p.cylinder;
  // Rod continuity: Q_v2 = Q_pump - A_R v - C_t dP, through v2 at P_res - P_crack - Q_v2 / K.
  const double dp = s.pressure_head_Pa - s.pressure_rod_Pa;
  const double q_pump =
      pump_flow_m3ps(p.pump, plant.drive().speed_radps(), s.pressure_head_Pa, s.pressure_rod_Pa);
  const double q_v2 = q_pump - c.area_b_m2 * s.velocity_mps - c.leakage_m3_per_s_Pa * dp;
  EXPECT_GT(q_v2, 0.0);
  const double by_hand =
      p.reservoir_Pa - p.check_valves.cracking_Pa - q_v2 / p.check_valves.gain_m3_per_s_Pa;
  EXPECT_NEAR(s.pressure_rod_Pa, by_hand, 0.01 * p.reservoir_Pa);
  EXPECT_GT(s.pressure_rod_Pa, 0.5 * p.reservoir_Pa);

  // Without v2 the same extension drains the rod chamber to the cavitation floor.
  p.check_valves.gain_m3_per_s_Pa = 0.0;
  const auto dry = run_at_speed(p, 200.0, -0.12, 1.0);
  EXPECT_LT(dry.state().pressure_rod_Pa, 2.0 * c.cavitation_Pa);
}

TEST(EhaPlant, ReliefCapsTheHeadPressureAgainstTheEndStop) {
  const auto p = load_eha();
  const auto plant = run_at_speed(p, 200.0, 0.10, 1.5);  // reaches +150 mm after ~0.3 s
  const auto& s = plant.state();
  const auto& r = p.cylinder.relief;
  EXPECT_GT(s.position_m, 0.5 * p.cylinder.stroke_m);
  EXPECT_NEAR(s.velocity_mps, 0.0, 1e-6);
  // At rest the whole pump flow (less the piston leakage) leaves through v3:
  // P_H = P_set + Q_v3 override / full_flow.
  const double dp = s.pressure_head_Pa - s.pressure_rod_Pa;
  const double q_v3 =
      pump_flow_m3ps(p.pump, plant.drive().speed_radps(), s.pressure_head_Pa, s.pressure_rod_Pa) -
      p.cylinder.leakage_m3_per_s_Pa * dp;
  const double by_hand = r.cracking_Pa + q_v3 * r.override_Pa / r.full_flow_m3ps;
  EXPECT_NEAR(s.pressure_head_Pa, by_hand, 1.0e3);
  EXPECT_LT(s.pressure_head_Pa, r.cracking_Pa + r.override_Pa);
  EXPECT_NEAR(plant.flows().v3_m3ps, q_v3, 1e-3 * q_v3);
}

// Potential energy of a closed chamber under dP = -beta dV / V (the model's own law):
// P = P0 - beta ln(V / V0), U = -int P dV = -P0 (V - V0) + beta (V ln(V / V0) - V + V0).
double chamber_energy_J(double p0, double beta, double v0, double v) {
  return -p0 * (v - v0) + beta * (v * std::log(v / v0) - v + v0);
}

TEST(EhaPlant, BlockedLosslessCylinderConservesOilAndEnergy) {
  auto p = leak_free(load_eha());
  p.pump.displacement_m3_per_rad = 0.0;
  p.check_valves.gain_m3_per_s_Pa = 0.0;
  p.cylinder.relief.cracking_Pa = 1.0e9;
  p.mechanics.friction = FrictionParams{};
  const auto& c = p.cylinder;
  const double p0 = 5.0e6, v0 = 0.05;
  EhaPlant plant(p, {0.0, v0, p0, p0});
  const double e0 = 0.5 * p.mechanics.mass_kg * v0 * v0;
  double worst_e = 0.0, worst_p = 0.0;
  for (int k = 1; k <= 200; ++k) {
    ASSERT_TRUE(plant.advance_to(1.0e-3 * k, step_of(p)));
    const auto& s = plant.state();
    const double vh = chamber_volume_a(c, s.position_m), vr = chamber_volume_b(c, s.position_m);
    const double e = 0.5 * p.mechanics.mass_kg * s.velocity_mps * s.velocity_mps +
                     chamber_energy_J(p0, c.bulk_modulus_Pa, c.volume_a_m3, vh) +
                     chamber_energy_J(p0, c.bulk_modulus_Pa, c.volume_b_m3, vr);
    worst_e = std::max(worst_e, std::abs(e - e0));
    const double ph = p0 - c.bulk_modulus_Pa * std::log(vh / c.volume_a_m3);
    worst_p = std::max(worst_p, std::abs(s.pressure_head_Pa - ph));
  }
  EXPECT_LT(worst_e, 1e-6 * e0);
  EXPECT_LT(worst_p, 1.0);
  EXPECT_GT(std::abs(plant.state().pressure_head_Pa - p0), 1.0e4);  // it did oscillate
}

// A 1 s run with a varying speed command and a load step, sampled every ms.
struct Trace {
  std::vector<double> x, ph;
};
Trace closed_run(const EhaParams& p, double h) {
  EhaPlant plant(p, {-0.05});
  Trace tr;
  for (int k = 1; k <= 1000; ++k) {
    const double t = 1.0e-3 * k;
    plant.set_speed_command_radps(150.0 * std::sin(2.0 * M_PI * 2.0 * t));
    plant.set_external_force_N(t < 0.3 ? 2500.0 : 11000.0);
    EXPECT_TRUE(plant.advance_to(t, h));
    tr.x.push_back(plant.state().position_m);
    tr.ph.push_back(plant.state().pressure_head_Pa);
  }
  return tr;
}

TEST(EhaPlant, HalvingTheStepChangesTheTrajectoryNegligibly) {
  const auto p = load_eha();
  const double h = step_of(p);
  const auto a = closed_run(p, h), b = closed_run(p, 0.5 * h);
  double dx = 0.0, dp = 0.0, span = 0.0;
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    dx = std::max(dx, std::abs(a.x[i] - b.x[i]));
    dp = std::max(dp, std::abs(a.ph[i] - b.ph[i]));
    span = std::max(span, std::abs(a.x[i] - a.x[0]));
  }
  EXPECT_GT(span, 5.0e-3);  // it moved
  EXPECT_LT(dx, 1.0e-6 * span);
  EXPECT_LT(dp, 1.0e3);  // of a 5.6 MPa load pressure
}

struct Step : Trajectory {
  Derivatives at(double t) const noexcept override { return {t < 0.5 ? 2500.0 : 11000.0}; }
};

TEST(EhaPlant, LoadTrajectoryIsTheForceOnTheRod) {
  const auto p = leak_free(load_eha());
  EhaPlant plant(p);
  plant.set_load(std::make_unique<Step>());
  plant.reset({});  // balanced against the trajectory's 2.5 kN
  EXPECT_NEAR(plant.hydraulic_force_N(), 2500.0, 1e-6);
  ASSERT_TRUE(plant.advance_to(3.0, step_of(p)));
  EXPECT_DOUBLE_EQ(plant.load_force_N(), 11000.0);
  EXPECT_NEAR(plant.hydraulic_force_N(), 11000.0, 1.0);
}

struct Spring : ExternalForce {
  double k = 0.0;
  double force_N(double, double x, double) const noexcept override { return k * x; }
};

TEST(EhaPlant, CouplingForceFollowsTheRodAndIsHeldAtRest) {
  const auto p = leak_free(load_eha());
  Spring spring;
  spring.k = 2.0e5;  // another channel through a compliant load train
  EhaPlant plant(p);
  plant.set_coupling(&spring);
  plant.set_speed_command_radps(50.0);
  ASSERT_TRUE(plant.advance_to(0.4, step_of(p)));
  plant.set_speed_command_radps(0.0);
  ASSERT_TRUE(plant.advance_to(3.0, step_of(p)));
  const double x = plant.state().position_m;
  EXPECT_GT(x, 0.01);
  EXPECT_NEAR(plant.load_force_N(), spring.k * x, 1e-9);
  EXPECT_NEAR(plant.hydraulic_force_N(), spring.k * x, 1.0);
}

}  // namespace
}  // namespace rig::sim
