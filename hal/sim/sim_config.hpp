#pragma once
// The typed contents of the YAML map hal.sim (see README.md for the keys).

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "rig/config.hpp"
#include "rig/hal/scaling.hpp"
#include "rig/signals.hpp"
#include "rig/trajectory.hpp"
#include "sim/hpu.hpp"
#include "sim/injection.hpp"
#include "sim/plant.hpp"
#include "sim/signal_chain.hpp"

namespace rig::sim {

struct ChannelConfig {
  PlantParams plant;
  InitialState initial;
  std::unique_ptr<Trajectory> d1_N;     // null = none
  std::unique_ptr<Trajectory> d2_Paps;  // null = none
  std::array<SignalConfig, kSignalCount> signals{};
  hal::Converter valve_dac{-10.0, 10.0, 65535};  // PCI-1723: +/-10 V, 16 bit
};

struct SimConfig {
  std::uint64_t seed = 1;
  double step_s = 0.0;  // 0 = per channel, suggested_step_s() of its plant
  std::vector<ChannelConfig> channels;
  HpuParams hpu;
  double watchdog_timeout_s = 0.0;  // 0 = no watchdog relay fitted
  std::vector<Injection> faults;    // resolved (sim/injection.hpp)
};

// Defaults of a plant's sensors: 4-20 mA transmitters spanning 1.25 x the stall force, 1.2 x the
// stroke, 1.25 x the relief pressure; 16-bit A/D on 0..10 V; no noise.
std::array<SignalConfig, kSignalCount> default_signals(const PlantParams& p);

// Reads hal.sim; errors go to sim's context (and `channels` entries are required). Calls done().
SimConfig read_sim_config(config::Reader& sim, std::size_t channels);

}  // namespace rig::sim
