#pragma once
// One supervisor event: a limit trip or re-arm, a signal becoming invalid or valid again, a
// latched fault, a state change, an accepted or refused operator command. Fixed size and
// trivially copyable: the RT cycle pushes events into an SPSC ring (safety/event_log.hpp) and a
// non-RT thread writes them to events.jsonl beside the telemetry.

#include <cstdint>
#include <limits>
#include <type_traits>

#include "safety/action.hpp"
#include "safety/interlock.hpp"
#include "safety/quantity.hpp"
#include "safety/station.hpp"

namespace rig::safety {

enum class EventKind : std::uint8_t {
  limit_tripped,     // quantity, value, limit, action
  limit_rearmed,     // quantity, value (back inside by the hysteresis)
  signal_invalid,    // quantity (a measured signal), fault, value
  signal_valid,      // quantity
  fault_latched,     // code, quantity/value/limit where they apply
  state_changed,     // from, to
  command_accepted,  // command, from, to
  command_refused,   // command, from, reason
};

struct Event {
  double t_s = 0.0;
  std::uint64_t cycle = 0;
  EventKind kind = EventKind::state_changed;
  std::uint8_t channel = 0;
  Quantity quantity = Quantity::force;
  Fault fault = Fault::none;
  Action action = Action::none;
  FaultCode code = FaultCode::none;
  Command command = Command::reset;
  StationState from = StationState::safe;
  StationState to = StationState::safe;
  double value = std::numeric_limits<double>::quiet_NaN();
  double limit = std::numeric_limits<double>::quiet_NaN();
  const char* reason = nullptr;  // a string literal (command_refused), never owned
};
static_assert(std::is_trivially_copyable_v<Event>);

[[nodiscard]] std::string_view name(EventKind k) noexcept;  // "limit_tripped", ...

// Where the RT side sends its events (an SPSC ring in the daemon, a vector in tests). push() is
// RT-safe: it never blocks or allocates; an event that does not fit is counted by the sink.
class EventSink {
 public:
  virtual ~EventSink() = default;
  // False when the event did not fit (the sink counts it).
  virtual bool push(const Event& e) noexcept = 0;
};

}  // namespace rig::safety
