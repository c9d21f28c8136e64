#pragma once
// The vocabulary of one control cycle: what the HAL measured (Sample), what the trajectory asks
// for (Reference) and what the controllers command (CommandSet). SI units inside; the name of a
// field carries its unit where it could be misread.
//
// A rig has up to kMaxChannels actuator channels, all stepped in the same cycle. Fixed-size
// arrays keep every cycle allocation-free; the configured channel count says how many are live.

#include <array>
#include <cstddef>
#include <cstdint>

namespace rig {

inline constexpr std::size_t kMaxChannels = 4;

// Measured signals of one actuator channel. The HAL marks each one valid or not.
enum class Signal : std::uint8_t {
  force,             // force on the specimen (load cell), N; positive = actuator pushes
  position,          // piston position, m; positive = extending (chamber A grows)
  pressure_a,        // chamber A (cap side for a single-rod cylinder), Pa absolute
  pressure_b,        // chamber B (rod side), Pa absolute
  supply,            // supply pressure at the valve, Pa absolute
  return_line,       // return (tank) pressure, Pa absolute
  far_end_position,  // measured position of the far end (second actuator), m
  count
};
inline constexpr std::size_t kSignalCount = static_cast<std::size_t>(Signal::count);

// The YAML key of each Signal, in Signal order (a backend's channel map: `inputs: {force: ...}`).
inline constexpr std::array<const char*, kSignalCount> kSignalKeys{
    "force", "position", "pressure_a", "pressure_b", "supply", "return_line", "far_end_position"};

// Why a signal is not usable this cycle (none = valid).
enum class Fault : std::uint8_t {
  none = 0,
  below_range,  // e.g. NE 43: loop current < 3.6 mA (broken wire)
  above_range,  // e.g. NE 43: loop current > 21 mA (short)
  saturated,    // the A/D is at a range end: the true value is unknown
  stale,        // no fresh value for the configured number of cycles
  non_finite,   // NaN or infinity
  missing,      // not wired on this rig
  stuck,        // the same value for the configured number of cycles (frozen converter/transmitter)
  implausible_rate,  // changed faster than the signal physically can (spike, loose contact)
  disagrees,         // contradicts a redundant measurement (load cell vs chamber pressures)
};

// Hydraulic power the station commands (HPU / hydraulic service manifold solenoids): off, low
// pressure (for set-up and specimen installation) or high (full supply).
enum class Hydraulics : std::uint8_t { off, low, high };

// Digital inputs the station reads every cycle.
struct StationInputs {
  bool estop_closed = true;  // the external e-stop chain is closed (healthy); open = stop now
};

// Digital outputs the station writes every cycle.
struct StationOutputs {
  Hydraulics hydraulics = Hydraulics::off;
  // Flips every cycle while the loop is healthy; an external safety relay drops the hydraulics
  // when it stops toggling (a stalled or faulted loop cannot hold the rig pressurised).
  bool watchdog_toggle = false;
};

struct ChannelSample {
  double force_N = 0.0;
  double position_m = 0.0;
  double velocity_mps = 0.0;  // estimate from position (src/estimate), not measured
  double pressure_a_Pa = 0.0;
  double pressure_b_Pa = 0.0;
  double supply_Pa = 0.0;
  double return_Pa = 0.0;
  double far_end_position_m = 0.0;
  double far_end_velocity_mps = 0.0;        // estimate
  std::array<Fault, kSignalCount> fault{};  // all Fault::none = every signal valid

  [[nodiscard]] bool valid(Signal s) const noexcept {
    return fault[static_cast<std::size_t>(s)] == Fault::none;
  }
  void mark(Signal s, Fault f) noexcept { fault[static_cast<std::size_t>(s)] = f; }
  // The measured value of signal s.
  [[nodiscard]] double value(Signal s) const noexcept {
    switch (s) {
      case Signal::force:
        return force_N;
      case Signal::position:
        return position_m;
      case Signal::pressure_a:
        return pressure_a_Pa;
      case Signal::pressure_b:
        return pressure_b_Pa;
      case Signal::supply:
        return supply_Pa;
      case Signal::return_line:
        return return_Pa;
      case Signal::far_end_position:
      case Signal::count:
        break;
    }
    return far_end_position_m;
  }
  // Load pressure of a symmetric cylinder, Pa (paper 000's P_L, paper 001's P_L).
  [[nodiscard]] double load_pressure_Pa() const noexcept { return pressure_a_Pa - pressure_b_Pa; }
};

struct Sample {
  double t_s = 0.0;         // time since the loop started (virtual or CLOCK_MONOTONIC)
  std::uint64_t cycle = 0;  // cycle counter, 0 on the first cycle
  std::array<ChannelSample, kMaxChannels> ch{};
  StationInputs inputs;
};

// A value and its time derivatives, as the analytic trajectory generators produce them.
struct Derivatives {
  double value = 0.0;
  double d1 = 0.0;
  double d2 = 0.0;
  double d3 = 0.0;
};

// What a channel is asked to do this cycle: the controlled variable's trajectory (force in N or
// position in m, see ControlledVariable) and the prescribed far-end motion (m) that a load
// simulator's second actuator applies; controllers that compensate the extraneous force use it.
struct ChannelReference {
  Derivatives target;
  Derivatives far_end;
};

struct ReferenceSet {
  std::array<ChannelReference, kMaxChannels> ch{};
};

// Command of one channel. valve_V is the servovalve input at the D/A, in volts: +/-10 V is full
// rated spool stroke (the papers' u). drive_speed_radps is the servo-pump motor speed for
// pump-controlled channels. far_end is the motion the same PC commands to the far-end actuator.
struct ChannelCommand {
  double valve_V = 0.0;
  double drive_speed_radps = 0.0;
  Derivatives far_end;
};

struct CommandSet {
  std::array<ChannelCommand, kMaxChannels> ch{};
  StationOutputs station;
};

enum class ControlledVariable : std::uint8_t { force, position };

// What a channel's command drives: a servovalve (ChannelCommand::valve_V, volts at the D/A) or a
// servo-pump drive (ChannelCommand::drive_speed_radps, the motor speed of a pump-controlled
// EHA, paper 002). Set per channel in YAML (`actuator: valve | drive`).
enum class Actuator : std::uint8_t { valve, drive };

// The command field an actuator reads.
[[nodiscard]] inline double& command_of(ChannelCommand& u, Actuator a) noexcept {
  return a == Actuator::valve ? u.valve_V : u.drive_speed_radps;
}
[[nodiscard]] inline double command_of(const ChannelCommand& u, Actuator a) noexcept {
  return a == Actuator::valve ? u.valve_V : u.drive_speed_radps;
}

// The measured value of a channel's controlled variable, and the signal that carries it.
[[nodiscard]] inline Signal controlled_signal(ControlledVariable v) noexcept {
  return v == ControlledVariable::force ? Signal::force : Signal::position;
}
[[nodiscard]] inline double controlled_value(const ChannelSample& y,
                                             ControlledVariable v) noexcept {
  return y.value(controlled_signal(v));
}

}  // namespace rig
