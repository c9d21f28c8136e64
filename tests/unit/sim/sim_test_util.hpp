#pragma once
// Shared helpers of the sim tests: load a shipped rig file, build a plant from YAML text.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "rig/config.hpp"
#include "sim/plant_params.hpp"
#include "sim/sim_backend.hpp"

namespace rig::sim::testing {

inline PlantParams load_rig(const std::string& name) {
  auto doc = config::load(std::string(RIG_SOURCE_DIR) + "/config/rigs/" + name + ".yaml", {});
  EXPECT_TRUE(doc.root.has_value()) << config::report(*doc.context);
  PlantParams p;
  if (doc.root) p = read_plant(*doc.root);
  EXPECT_TRUE(doc.context->errors.empty()) << config::report(*doc.context);
  return p;
}

// Paper 000's rig with every dissipative and coupling term removed that a test does not want.
inline PlantParams frictionless(PlantParams p) {
  p.mechanics.friction = FrictionParams{};
  p.mechanics.friction.viscous_Ns_per_m = 0.0;
  p.mechanics.specimen.damping_Ns_per_m = 0.0;
  p.cylinder.leakage_m3_per_s_Pa = 0.0;
  return p;
}

// A sim backend built from hal.sim YAML text, with the document that owns its error list.
struct LoadedSim {
  config::Document doc;
  std::unique_ptr<hal::Backend> backend;
  SimBackend& sim() { return static_cast<SimBackend&>(*backend); }
  [[nodiscard]] std::string errors() const { return config::report(*doc.context); }
};

inline LoadedSim load_sim(const std::string& yaml, std::size_t channels = 1) {
  LoadedSim l{config::load_text(yaml, "test.yaml", {}), nullptr};
  EXPECT_TRUE(l.doc.root.has_value());
  l.backend = make_backend(*l.doc.root, channels, 1.0e-3);
  return l;
}

// One cycle of a loop at 1 kHz as recorded by run_open_loop: what was read and the truth.
struct Cycle {
  Sample sample;
  StepStatus read = StepStatus::ok;
  StepStatus write = StepStatus::ok;
  double true_force_N = 0.0;
  double true_position_m = 0.0;
  double true_supply_Pa = 0.0;
  double spool = 0.0;
};

// `cycles` cycles at 1 kHz on channel 0: read at t = k ms, then write an open-loop valve sine
// (`valve_V` amplitude at 2 Hz) with hydraulics high and the watchdog output toggling. The
// plant moves, so a frozen reading is distinguishable from the truth.
inline std::vector<Cycle> run_open_loop(SimBackend& sim, int cycles, double valve_V = 0.3) {
  std::vector<Cycle> out;
  out.reserve(static_cast<std::size_t>(cycles));
  CommandSet cmd;
  cmd.station.hydraulics = Hydraulics::high;
  for (int k = 0; k < cycles; ++k) {
    Cycle c;
    c.sample.t_s = 1.0e-3 * k;
    c.read = sim.read(c.sample);
    c.true_force_N = sim.plant(0).force_N();
    c.true_position_m = sim.plant(0).state().position_m;
    c.true_supply_Pa = sim.supply_Pa(0);
    c.spool = sim.plant(0).state().spool;
    cmd.ch[0].valve_V = valve_V * std::sin(4.0 * M_PI * c.sample.t_s);
    cmd.station.watchdog_toggle = !cmd.station.watchdog_toggle;
    c.write = sim.write(cmd);
    out.push_back(c);
  }
  return out;
}

// One A/D count of a 4-20 mA signal over [lo, hi] on 500 ohm into 0..10 V, 16 bit, in SI.
inline double loop_lsb(double lo, double hi) {
  return (hi - lo) / 16.0e-3 * (10.0 / 65536.0 / 500.0);
}

inline std::size_t idx(Signal s) {
  return static_cast<std::size_t>(s);
}

}  // namespace rig::sim::testing
