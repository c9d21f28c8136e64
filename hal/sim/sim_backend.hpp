#pragma once
// The simulated rig as a rig::hal::Backend: per channel a nonlinear valve-controlled plant
// (sim/plant.hpp) or a pump-controlled EHA (sim/eha_plant.hpp, `kind: eha`; its command is
// ChannelCommand::drive_speed_radps), its sensors through transmitters and A/D counts
// (sim/signal_chain.hpp) and the valve command through the D/A's counts; for the station an HPU
// (sim/hpu.hpp), an optional watchdog relay (sim/watchdog_relay.hpp), the e-stop chain and typed
// fault injections (sim/injection.hpp).
//
// Timing: read(sample) integrates every plant from the previous read to sample.t_s with the
// last written command held (zero-order hold), so the loop decides the pace: real time or
// lock-stepped virtual time.
//
// Threads: read()/write() belong to the RT thread. safe() may run on any thread, or in a
// signal handler, at any time: the outputs it drives are registers -- each channel's D/A
// counts, the hydraulics command, a far-end hold request -- held in lock-free atomics that
// write() and safe() store and read() loads at the start of its integration. Nothing else is
// shared, so there is no lock and no data race. An EHA's drive speed command is such a register
// too (safe() stores 0: the drive's quick stop to standstill).
//
// Coupled channels (`far_end: {channel: k}` on a valve channel, k an EHA): the load channel's
// specimen far end is the EHA's rod and its specimen force the EHA's load, both plants
// advanced on common substeps (sim/eha_coupling.hpp); the load channel's commanded far end
// and the far-end hold of safe() do not apply to it.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "rig/config.hpp"
#include "rig/hal/backend.hpp"
#include "sim/eha_coupling.hpp"
#include "sim/eha_plant.hpp"
#include "sim/fault_injector.hpp"
#include "sim/hpu.hpp"
#include "sim/injection.hpp"
#include "sim/plant.hpp"
#include "sim/signal_chain.hpp"
#include "sim/sim_config.hpp"
#include "sim/watchdog_relay.hpp"

namespace rig::sim {

class SimBackend final : public hal::Backend {
 public:
  // Non-RT. `period_s` is the loop period; steps are never longer than it. Arms the configured
  // faults. Starts safe: valves at null, hydraulics off (supply at return pressure).
  SimBackend(SimConfig config, double period_s);

  [[nodiscard]] SetupResult open() override;
  void close() noexcept override;
  // RT. Error if sample.t_s is not finite or lies before the previous read, a plant state
  // became non-finite, or a hal_read_error injection is active; every channel is still filled
  // as well as possible, and Sample::inputs.estop_closed is set.
  [[nodiscard]] StepStatus read(Sample& sample) noexcept override;
  // RT. Error on a non-finite valve or far-end command (that channel's valve goes to 0 V) or an
  // unknown hydraulics value (taken as off). While a hal_write_error injection is active it
  // applies nothing and returns error.
  [[nodiscard]] StepStatus write(const CommandSet& command) noexcept override;
  // Any thread, async-signal-safe. Valve null code on every D/A, drive speed commands 0,
  // hydraulics off, far ends hold where they are from the next read; the watchdog output is
  // left as last written (held).
  void safe() noexcept override;
  [[nodiscard]] std::string_view name() const noexcept override { return "sim"; }

  // Non-RT: before a run or between runs, never concurrently with read()/write(). Arms a fault
  // (sim/injection.hpp); throws std::invalid_argument with the reason when resolve() rejects
  // it. read() and write() never allocate, whatever is armed.
  void inject(const Injection& injection);
  void clear_injections() noexcept { injector_.clear(); }
  [[nodiscard]] std::size_t injections() const noexcept { return injector_.size(); }

  // Introspection for tests and tools: true (noise-free) plant state, disturbance hooks
  // (Plant::set_disturbance*), the sensors, the HPU. Not thread-safe against read()/write(),
  // except valve_counts/valve_V/hydraulics_command, which load the output registers.
  [[nodiscard]] std::size_t channels() const noexcept { return channels_.size(); }
  [[nodiscard]] ChannelKind kind(std::size_t i) const noexcept { return channels_[i].kind; }
  // Precondition: kind(i) == ChannelKind::valve.
  [[nodiscard]] Plant& plant(std::size_t i) noexcept { return *channels_[i].plant; }
  [[nodiscard]] const Plant& plant(std::size_t i) const noexcept { return *channels_[i].plant; }
  // Precondition: kind(i) == ChannelKind::eha.
  [[nodiscard]] EhaPlant& eha(std::size_t i) noexcept { return *channels_[i].eha; }
  [[nodiscard]] const EhaPlant& eha(std::size_t i) const noexcept { return *channels_[i].eha; }
  [[nodiscard]] double step_s(std::size_t i) const noexcept { return channels_[i].step_s; }
  [[nodiscard]] const MeasuredSignal& signal(std::size_t i, Signal s) const noexcept {
    return channels_[i].signals[static_cast<std::size_t>(s)];
  }
  // The D/A's output register: counts and the quantised volts they stand for.
  [[nodiscard]] std::uint32_t valve_counts(std::size_t i) const noexcept {
    return dac_counts_[i].load(std::memory_order_acquire);
  }
  [[nodiscard]] double valve_V(std::size_t i) const noexcept;
  // An EHA channel's drive speed command register, rad/s (0 on a valve channel).
  [[nodiscard]] double drive_speed_command_radps(std::size_t i) const noexcept {
    return drive_speed_[i].load(std::memory_order_acquire);
  }
  // The largest |true specimen force| any read() has seen, N (the fault matrix's "peak beyond
  // the limit" is judged on the truth, not on a measurement the fault may corrupt). Read it
  // after the RT thread has stopped.
  [[nodiscard]] double peak_true_force_N(std::size_t i) const noexcept { return peak_force_N_[i]; }
  // The hydraulics output register (what the station commands, before the watchdog relay).
  [[nodiscard]] Hydraulics hydraulics_command() const noexcept {
    return hydraulics_.load(std::memory_order_acquire);
  }
  // The HPU's true output pressure at channel i's valve, Pa absolute.
  [[nodiscard]] double supply_Pa(std::size_t i) const noexcept {
    return channels_[i].hpu.supply_Pa();
  }
  // Whether the watchdog relay held the hydraulics enabled over the last read's interval.
  [[nodiscard]] bool relay_energised() const noexcept { return relay_energised_; }

 private:
  std::array<double, kMaxChannels> peak_force_N_{};
  struct Channel {
    ChannelKind kind = ChannelKind::valve;
    std::unique_ptr<Plant> plant;         // kind valve
    std::unique_ptr<EhaPlant> eha;        // kind eha
    std::vector<MeasuredSignal> signals;  // kSignalCount entries, in Signal order
    hal::Converter dac;
    double step_s = 0.0;
    Hpu hpu;
    SpecimenCoupling* coupling = nullptr;  // set on both channels of a coupled pair
    bool steps_pair = false;               // this channel's read advances the pair
  };
  void apply_registers(std::size_t i, bool hold, double t0, double t, bool time_ok,
                       Hydraulics hydraulics) noexcept;
  [[nodiscard]] bool advance(std::size_t i, double t) noexcept;
  void measure(std::size_t i, ChannelSample& y) noexcept;

  std::vector<Channel> channels_;
  std::vector<std::unique_ptr<SpecimenCoupling>> couplings_;
  std::size_t live_ = 0;  // min(channels, kMaxChannels); fixed after construction
  // Output registers (see the class comment).
  std::array<std::atomic<std::uint32_t>, kMaxChannels> dac_counts_{};
  std::array<std::uint32_t, kMaxChannels> null_counts_{};
  std::array<std::atomic<double>, kMaxChannels> drive_speed_{};
  std::atomic<Hydraulics> hydraulics_{Hydraulics::off};
  std::atomic<bool> watchdog_toggle_{false};
  std::atomic<bool> hold_far_ends_{false};
  // RT-thread state.
  WatchdogRelay relay_;
  FaultInjector injector_;
  Effects effects_;
  double t_last_s_ = 0.0;  // time of the previous read: the plants' time
  double epoch_s_ = 0.0;   // plant time at the loop's t = 0 (non-zero after a re-open)
  bool relay_energised_ = false;
};

// Non-RT. Builds the sim backend from the reader of the YAML map hal.sim, for `channels`
// actuator channels at loop period `period_s`. Errors land in sim's context (the caller must
// not start a loop when it holds any); a usable backend is returned regardless.
std::unique_ptr<hal::Backend> make_backend(config::Reader& sim, std::size_t channels,
                                           double period_s);

}  // namespace rig::sim
