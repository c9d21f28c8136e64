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
#include "sim/eha_params.hpp"
#include "sim/eha_plant.hpp"
#include "sim/hpu.hpp"
#include "sim/injection.hpp"
#include "sim/plant.hpp"
#include "sim/signal_chain.hpp"

namespace rig::sim {

// What a sim channel simulates: a valve-controlled cylinder (sim/plant.hpp, commanded by
// ChannelCommand::valve_V) or a pump-controlled EHA (sim/eha_plant.hpp, commanded by
// ChannelCommand::drive_speed_radps). YAML `kind: valve | eha`, default valve.
enum class ChannelKind : std::uint8_t { valve, eha };

// No channel: the far end follows the commanded motion (ChannelCommand::far_end).
inline constexpr int kNoFarEndChannel = -1;

struct ChannelConfig {
  ChannelKind kind = ChannelKind::valve;
  PlantParams plant;  // kind valve
  InitialState initial;
  std::unique_ptr<Trajectory> d1_N;     // null = none
  std::unique_ptr<Trajectory> d2_Paps;  // null = none
  std::array<SignalConfig, kSignalCount> signals{};
  hal::Converter valve_dac{-10.0, 10.0, 65535};  // PCI-1723: +/-10 V, 16 bit
  // kind valve: the channel whose EHA piston is this specimen's far end (`far_end: {channel}`),
  // or kNoFarEndChannel. See README.md "Coupled channels".
  int far_end_channel = kNoFarEndChannel;
  // kind eha.
  EhaParams eha;
  EhaInitial eha_initial;
  std::unique_ptr<Trajectory> eha_load_N;  // `load:` external force trajectory; null = none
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
// Defaults of an EHA's sensors: load cell spanning 1.25 x the relief force P_set A_H, position
// 1.2 x the stroke, both chambers and the return (the reservoir) 1.25 x P_set; no supply line
// and no far end on a pump circuit: those two are not wired (Fault::missing).
std::array<SignalConfig, kSignalCount> default_signals(const EhaParams& p);

// Reads hal.sim; errors go to sim's context (and `channels` entries are required). Calls done().
SimConfig read_sim_config(config::Reader& sim, std::size_t channels);

}  // namespace rig::sim
