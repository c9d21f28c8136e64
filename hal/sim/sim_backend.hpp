#pragma once
// The simulated rig as a rig::hal::Backend: per channel a nonlinear valve-controlled plant
// (sim/plant.hpp), its sensors through transmitters and A/D counts (sim/signal_chain.hpp) and
// the valve command through the D/A's counts.
//
// Timing: read(sample) integrates every plant from the previous read to sample.t_s with the
// last written command held (zero-order hold), so the loop decides the pace: real time or
// lock-stepped virtual time.

#include <cstddef>
#include <memory>
#include <string_view>
#include <vector>

#include "rig/config.hpp"
#include "rig/hal/backend.hpp"
#include "sim/plant.hpp"
#include "sim/signal_chain.hpp"
#include "sim/sim_config.hpp"

namespace rig::sim {

class SimBackend final : public hal::Backend {
 public:
  // Non-RT. `period_s` is the loop period; steps are never longer than it.
  SimBackend(SimConfig config, double period_s);

  [[nodiscard]] SetupResult open() override;
  void close() noexcept override;
  // RT. Error if sample.t_s is not finite or lies before the previous read, or a plant state
  // became non-finite; every channel is still filled as well as possible.
  [[nodiscard]] StepStatus read(Sample& sample) noexcept override;
  // RT. Error on a non-finite valve or far-end command; that channel's valve goes to 0 V.
  [[nodiscard]] StepStatus write(const CommandSet& command) noexcept override;
  // RT-safe. Valve 0 V on every channel; far ends hold where they are.
  void safe() noexcept override;
  [[nodiscard]] std::string_view name() const noexcept override { return "sim"; }

  // Introspection for tests and tools: true (noise-free) plant state, disturbance hooks
  // (Plant::set_disturbance*), the sensors and the D/A.
  [[nodiscard]] std::size_t channels() const noexcept { return channels_.size(); }
  [[nodiscard]] Plant& plant(std::size_t i) noexcept { return channels_[i].plant; }
  [[nodiscard]] const Plant& plant(std::size_t i) const noexcept { return channels_[i].plant; }
  [[nodiscard]] double step_s(std::size_t i) const noexcept { return channels_[i].step_s; }
  [[nodiscard]] const MeasuredSignal& signal(std::size_t i, Signal s) const noexcept {
    return channels_[i].signals[static_cast<std::size_t>(s)];
  }
  // The D/A's last output: counts and the quantised volts they stand for.
  [[nodiscard]] std::uint32_t valve_counts(std::size_t i) const noexcept {
    return channels_[i].dac_counts;
  }
  [[nodiscard]] double valve_V(std::size_t i) const noexcept { return channels_[i].dac_V; }

 private:
  struct Channel {
    Plant plant;
    std::vector<MeasuredSignal> signals;  // kSignalCount entries, in Signal order
    hal::Converter dac;
    double step_s = 0.0;
    std::uint32_t dac_counts = 0;
    double dac_V = 0.0;
  };
  void drive_valve(Channel& ch, double volts) noexcept;

  std::vector<Channel> channels_;
};

// Non-RT. Builds the sim backend from the reader of the YAML map hal.sim, for `channels`
// actuator channels at loop period `period_s`. Errors land in sim's context (the caller must
// not start a loop when it holds any); a usable backend is returned regardless.
std::unique_ptr<hal::Backend> make_backend(config::Reader& sim, std::size_t channels,
                                           double period_s);

}  // namespace rig::sim
