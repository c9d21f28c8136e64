#pragma once
// Typed fault injections of the simulated rig: what goes wrong, where, when and how badly. A
// fault-injection suite (and a fault-matrix tool) drives every kind on the sim in virtual time;
// SimBackend::inject() arms them, sim/fault_injector.hpp turns them into effects each read().
//
// Times are the sim's time: Sample::t_s as the loop passes it to read(). An injection is active
// for at_s <= t < at_s + duration_s (duration_s = infinity: permanent).

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "rig/config.hpp"
#include "rig/signals.hpp"

namespace rig::sim {

enum class InjectionKind : std::uint8_t {
  // One measured signal of one channel (Injection::channel, Injection::signal):
  open_circuit,  // transmitter loop current forced to magnitude mA (default 2: NE 43 failure low)
  stuck,         // the A/D repeats the counts of its conversion at onset
  spike,         // one sample (the first read at or after onset) off by magnitude SI units
  noise_burst,   // extra Gaussian noise, standard deviation magnitude SI units (seeded)
  offset_drift,  // offset growing at magnitude SI units per second from onset
  nan,           // the delivered SI value is NaN while its fault says none
  // One channel's plant (Injection::channel):
  valve_null_shift,  // spool null offset += magnitude (fraction of rated stroke)
  stuck_spool,       // spool frozen where it is at onset
  specimen_failure,  // specimen stiffness and damping multiplied by magnitude (e.g. 0.02)
  // The station (no channel):
  supply_loss,      // HPU output collapses to return pressure (HPU time constant), any command
  hal_read_error,   // read() returns StepStatus::error
  hal_write_error,  // write() returns StepStatus::error and applies nothing
  estop_open,       // Sample::inputs.estop_closed is false
  slow_read,        // read() busy-waits magnitude seconds of real time per call (overrun)
  count
};
inline constexpr std::size_t kInjectionKindCount = static_cast<std::size_t>(InjectionKind::count);

// Every kind, in declaration order (a fault-matrix command iterates over them).
inline constexpr std::array<InjectionKind, kInjectionKindCount> kInjectionKinds = [] {
  std::array<InjectionKind, kInjectionKindCount> all{};
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<InjectionKind>(i);
  return all;
}();

// What an injection acts on, which decides the fields it reads.
enum class InjectionTarget : std::uint8_t { signal, channel, station };

struct Injection {
  InjectionKind kind = InjectionKind::open_circuit;
  std::size_t channel = 0;        // signal and channel kinds
  Signal signal = Signal::force;  // signal kinds
  double at_s = 0.0;
  double duration_s = std::numeric_limits<double>::infinity();
  // Unit per kind (see InjectionKind). NaN = the kind's default (default_magnitude()).
  double magnitude = std::numeric_limits<double>::quiet_NaN();
};

// The YAML name of a kind ("open_circuit", ...), and back.
[[nodiscard]] std::string_view name(InjectionKind kind) noexcept;
[[nodiscard]] std::optional<InjectionKind> injection_kind(std::string_view name) noexcept;

[[nodiscard]] InjectionTarget target(InjectionKind kind) noexcept;
// Whether the kind reads Injection::magnitude at all.
[[nodiscard]] bool uses_magnitude(InjectionKind kind) noexcept;
// The magnitude a NaN stands for: open_circuit 2 mA; NaN where the kind has no default (then
// the magnitude is required).
[[nodiscard]] double default_magnitude(InjectionKind kind) noexcept;

// Non-RT. `injection` with its default magnitude filled in, or the reason it is unusable on a
// rig with `channels` channels (channel out of range, bad time, magnitude missing or outside
// the kind's range).
struct Resolved {
  Injection injection;
  std::string error;  // empty = usable
};
[[nodiscard]] Resolved resolve(Injection injection, std::size_t channels);

// Non-RT. One element of hal.sim.faults:
//   {kind: open_circuit, channel: 0, signal: force, at_s: 2.0, duration_s: .inf, magnitude: 2.0}
// channel (default 0) only for signal and channel kinds, signal (required) only for signal
// kinds, at_s default 0, duration_s default .inf, magnitude as the kind needs it. Errors go to
// r's context; returns nothing when there was one. Calls r.done().
[[nodiscard]] std::optional<Injection> read_injection(config::Reader& r, std::size_t channels);

}  // namespace rig::sim
