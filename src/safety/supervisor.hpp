#pragma once
// The safety supervisor of the RT cycle: signal validity, the e-stop chain, the limit detectors
// with their graded actions, the fault latch and the station state machine, with every trip,
// re-arm, validity change, state change and operator command reported as an Event.
//
// Per cycle the RT cycle calls, in this order:
//   validate()        after hal.read: marks invalid signals in the sample (a controller never
//                     sees an invalid signal silently), trips the e-stop and, while the loop is
//                     closed, an invalid feedback of the active controller (same cycle)
//   check_measured()  per channel, before the controller: measured and tracking-error limits
//   check_command()   per channel, after the controller: valve-command and drive-speed limits
// The returned Action is the most severe one of the detectors that tripped this cycle;
// interlock and power_off are already latched (state FAULT) when it returns, hold and stop are
// the cycle's to apply through request(). The supervisor itself never touches the HAL.

#include <array>
#include <cstdint>
#include <vector>

#include "rig/signals.hpp"
#include "safety/channel_safety.hpp"
#include "safety/event.hpp"
#include "safety/interlock.hpp"
#include "safety/station.hpp"

namespace rig::safety {

struct Stamp {
  double t_s = 0.0;
  std::uint64_t cycle = 0;
};

class Supervisor {
 public:
  // Non-RT. `sink` may be null (no events).
  Supervisor(std::vector<ChannelSafety> channels, EventSink* sink);

  void validate(Sample& sample, double dt_s, Stamp at) noexcept;
  Action check_measured(std::size_t ch, const ChannelSample& y, double tracking_error,
                        Stamp at) noexcept;
  Action check_command(std::size_t ch, const ChannelCommand& u, Stamp at) noexcept;

  // RT. Latches a fault (first trip kept), enters FAULT and reports it.
  void trip(const Trip& t, Stamp at) noexcept;
  // RT. An operator (or sequence) command; accepted ones change the state, every one is an event.
  // `outputs_revoked`: the heartbeat watchdog still holds the outputs (blocks a reset).
  Decision request(Command c, Stamp at, bool outputs_revoked = false) noexcept;
  // RT. The stop ramp reached its target: STOPPING -> HYDRAULICS_HIGH.
  void stop_finished(Stamp at) noexcept;

  [[nodiscard]] StationState state() const noexcept { return state_; }
  [[nodiscard]] bool held() const noexcept { return held_; }
  [[nodiscard]] const Interlock& interlock() const noexcept { return interlock_; }
  // Every signal an active controller uses was valid in the last validate().
  [[nodiscard]] bool feedbacks_valid() const noexcept;
  // The conditions a command is judged against, as of the last cycle.
  [[nodiscard]] Conditions conditions(bool outputs_revoked) const noexcept;

 private:
  struct ChannelState {
    ChannelSafety config;
    std::vector<LimitDetector> detectors;
    std::array<SignalValidator, kSignalCount> validators{};
    std::array<Fault, kSignalCount> fault{};  // last cycle's verdict per signal
    std::uint32_t disagreeing = 0;            // consecutive cycles beyond the cross-check
  };
  // The load cell against the chamber pressures (ChannelSafety::force_cross_check).
  [[nodiscard]] Fault cross_check(ChannelState& c, const ChannelSample& y) noexcept;
  Action evaluate(std::size_t ch, Quantity q, double value, Stamp at) noexcept;
  [[nodiscard]] bool active(ActiveWhen when) const noexcept;
  void set_state(StationState next, Stamp at) noexcept;
  void emit(const Event& e) noexcept {
    if (sink_ != nullptr) (void)sink_->push(e);
  }

  std::vector<ChannelState> channels_;
  EventSink* sink_;
  Interlock interlock_;
  StationState state_ = StationState::safe;
  bool held_ = false;
  bool estop_closed_ = true;
};

}  // namespace rig::safety
