// EHA channels (`kind: eha`) through SimBackend, and a valve channel whose far end is an EHA
// (`far_end: {channel}`, sim/eha_coupling.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "eha_test_util.hpp"
#include "sim_test_util.hpp"

namespace rig::sim {
namespace {

using testing::load_eha;
using testing::load_sim;

constexpr const char* kEhaOnly = R"(
channels:
  - kind: eha
    plant: config/rigs/paper002.yaml
)";

// Paper 000's valve rig as the load channel (5e5 N/m specimen, 15 kN stall force).
constexpr const char* kCoupled = R"(
channels:
  - kind: eha
    plant: config/rigs/paper002.yaml
  - plant: config/rigs/paper000.yaml
    far_end: {channel: 0}
)";

// Reads and writes at 1 kHz from t_start for `cycles` cycles with `cmd` held.
void run(SimBackend& sim, CommandSet& cmd, double& t, int cycles, Sample& s) {
  for (int k = 0; k < cycles; ++k) {
    t += 1.0e-3;
    s.t_s = t;
    ASSERT_EQ(sim.read(s), StepStatus::ok);
    ASSERT_EQ(sim.write(cmd), StepStatus::ok);
  }
}

TEST(EhaBackend, DriveSpeedCommandExtendsThePistonAtDisplacementTimesSpeedOverHeadArea) {
  auto l = load_sim(kEhaOnly);
  ASSERT_TRUE(l.doc.context->errors.empty()) << l.errors();
  auto& sim = l.sim();
  ASSERT_EQ(sim.kind(0), ChannelKind::eha);
  const auto p = load_eha();
  const double omega = 100.0;  // rad/s, a third of the motor's maximum
  CommandSet cmd;
  cmd.ch[0].drive_speed_radps = omega;
  ASSERT_EQ(sim.write(cmd), StepStatus::ok);
  EXPECT_DOUBLE_EQ(sim.drive_speed_command_radps(0), omega);
  Sample s;
  double t = 0.0;
  run(sim, cmd, t, 500, s);  // the speed loop settles in tens of ms
  const double x0 = s.ch[0].position_m;
  run(sim, cmd, t, 500, s);
  const double v = (s.ch[0].position_m - x0) / 0.5;
  // Extending with no load: flow continuity into H, Q = D omega = A_H v; the pump's cross-port
  // leakage at the friction's ~0.1 MPa is 2e-7 of it.
  const double expected = p.pump.displacement_m3_per_rad * omega / p.cylinder.area_a_m2;
  EXPECT_NEAR(v, expected, 0.01 * expected);
  // The signals: head = pressure_a, rod = pressure_b (truth within the A/D's resolution),
  // no supply line, the return line at the reservoir.
  const auto& e = sim.eha(0).state();
  EXPECT_NEAR(s.ch[0].pressure_a_Pa, e.pressure_head_Pa, 1.0e3);
  EXPECT_NEAR(s.ch[0].pressure_b_Pa, e.pressure_rod_Pa, 1.0e3);
  EXPECT_EQ(s.ch[0].fault[static_cast<std::size_t>(Signal::supply)], Fault::missing);
  EXPECT_TRUE(s.ch[0].valid(Signal::return_line));
  EXPECT_NEAR(s.ch[0].return_Pa, p.reservoir_Pa, 1.0e3);
}

TEST(EhaBackend, SafeStopsTheDrive) {
  auto l = load_sim(kEhaOnly);
  auto& sim = l.sim();
  CommandSet cmd;
  cmd.ch[0].drive_speed_radps = 150.0;
  ASSERT_EQ(sim.write(cmd), StepStatus::ok);
  Sample s;
  double t = 0.0;
  run(sim, cmd, t, 300, s);
  ASSERT_GT(sim.eha(0).drive().speed_radps(), 100.0);
  sim.safe();
  EXPECT_EQ(sim.drive_speed_command_radps(0), 0.0);
  for (int k = 0; k < 300; ++k) {  // no write after safe(): the register alone stops it
    t += 1.0e-3;
    s.t_s = t;
    ASSERT_EQ(sim.read(s), StepStatus::ok);
  }
  EXPECT_NEAR(sim.eha(0).drive().speed_radps(), 0.0, 1.0);
  const double x = sim.eha(0).state().position_m;
  for (int k = 0; k < 200; ++k) {
    t += 1.0e-3;
    s.t_s = t;
    ASSERT_EQ(sim.read(s), StepStatus::ok);
  }
  EXPECT_NEAR(sim.eha(0).state().position_m, x, 1.0e-4);
}

TEST(EhaBackend, NonFiniteDriveSpeedIsRefusedAndStopsTheDrive) {
  auto l = load_sim(kEhaOnly);
  auto& sim = l.sim();
  CommandSet cmd;
  cmd.ch[0].drive_speed_radps = std::nan("");
  EXPECT_EQ(sim.write(cmd), StepStatus::error);
  EXPECT_EQ(sim.drive_speed_command_radps(0), 0.0);
}

TEST(EhaBackend, LoadChannelForceActsOnTheHeldEha) {
  auto l = load_sim(kCoupled, 2);
  ASSERT_TRUE(l.doc.context->errors.empty()) << l.errors();
  auto& sim = l.sim();
  const auto p = load_eha();
  CommandSet cmd;
  cmd.station.hydraulics = Hydraulics::high;
  Sample s;
  double t = 0.0;
  // The EHA is held (speed command 0); the load channel closes a P force loop (paper 000's
  // 0.0012 V/N) on a 5 kN step.
  const double target_N = 5000.0;
  for (int k = 0; k < 3000; ++k) {
    t += 1.0e-3;
    s.t_s = t;
    ASSERT_EQ(sim.read(s), StepStatus::ok);
    cmd.ch[1].valve_V = t < 0.5 ? 0.0 : 0.0012 * (target_N - s.ch[1].force_N);
    cmd.station.watchdog_toggle = !cmd.station.watchdog_toggle;
    ASSERT_EQ(sim.write(cmd), StepStatus::ok);
  }
  const double f = sim.plant(1).force_N();
  ASSERT_GT(f, 0.8 * target_N);  // the step happened
  // The same force on both channels' load cells.
  EXPECT_NEAR(s.ch[0].force_N, s.ch[1].force_N, 0.01 * target_N);
  // With the motor at standstill the EHA only creeps back through the pump's cross-port
  // leakage, v = -k_leak (P_H - P_R) / A_H (eq. (4) at omega = 0), so its chambers carry the
  // load: P_H A_H - P_R A_R = F within the seals' friction (at most the 250 N breakaway, plus
  // the viscous term at the creep speed).
  const auto& e = sim.eha(0).state();
  const double creep =
      p.pump.leakage_m3_per_s_Pa * (e.pressure_head_Pa - e.pressure_rod_Pa) / p.cylinder.area_a_m2;
  EXPECT_NEAR(e.velocity_mps, -creep, 0.2 * creep);
  const double hydraulic =
      p.cylinder.area_a_m2 * s.ch[0].pressure_a_Pa - p.cylinder.area_b_m2 * s.ch[0].pressure_b_Pa;
  EXPECT_NEAR(hydraulic, f,
              p.mechanics.friction.static_N +
                  p.mechanics.friction.viscous_Ns_per_m * std::abs(e.velocity_mps) + 0.01 * f);
  // The load channel's far end is where the EHA's rod is (rods facing: x_far = -y).
  EXPECT_NEAR(sim.plant(1).far_end_position_m(), -e.position_m, 1.0e-9);
}

TEST(EhaBackend, EhaMotionCompressesTheLoadChannelsSpecimen) {
  auto l = load_sim(kCoupled, 2);
  auto& sim = l.sim();
  CommandSet cmd;
  cmd.ch[0].drive_speed_radps = 20.0;  // extends at ~16 mm/s, the load valve shut
  Sample s;
  double t = 0.0;
  run(sim, cmd, t, 300, s);
  const auto& load = sim.plant(1);
  const auto& spec = load.params().mechanics.specimen;
  const double y = sim.eha(0).state().position_m;
  ASSERT_GT(y, 1.0e-3);
  // Compression k_s (x_L - x_far) + c_s (v_L - v_far) with x_far = -y, and the EHA carries it.
  const double expected =
      spec.stiffness_N_per_m * (load.state().position_m + y) +
      spec.damping_Ns_per_m * (load.state().velocity_mps + sim.eha(0).state().velocity_mps);
  EXPECT_NEAR(load.force_N(), expected, 1.0e-6 * std::abs(expected) + 1.0e-6);
  EXPECT_NEAR(sim.eha(0).load_force_N(), load.force_N(), 1.0e-3 * std::abs(expected));
  EXPECT_GT(load.force_N(), 0.0);
}

TEST(EhaBackend, FarEndChannelMustBeAnotherEha) {
  auto self = load_sim(R"(
channels:
  - plant: config/rigs/paper000.yaml
    far_end: {channel: 0}
)");
  EXPECT_NE(self.errors().find("itself"), std::string::npos) << self.errors();
  auto valve = load_sim(R"(
channels:
  - plant: config/rigs/paper000.yaml
  - plant: config/rigs/paper000.yaml
    far_end: {channel: 0}
)",
                        2);
  EXPECT_NE(valve.errors().find("must be an EHA"), std::string::npos) << valve.errors();
}

}  // namespace
}  // namespace rig::sim
