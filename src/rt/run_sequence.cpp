#include "rt/run_sequence.hpp"

namespace rig::rt {

using safety::Command;
using safety::StationState;

namespace {
// Loop and program times are sums or products of the period and carry rounding: a dwell of
// exactly N periods must end after N cycles, not N + 1.
constexpr double kSlack_s = 1e-9;
}  // namespace

std::optional<Command> RunSequence::next(double t_s, double program_s, StationState state,
                                         bool held) noexcept {
  if (stage_ == Stage::done) return std::nullopt;
  if (state == StationState::fault) {
    if (fault_t_s_ < 0.0) fault_t_s_ = t_s;
    if (t_s - fault_t_s_ >= plan_.post_fault_s - kSlack_s) stage_ = Stage::done;
    return std::nullopt;
  }
  const bool finishing = finish_.load(std::memory_order_relaxed);
  if (finishing && stage_ < Stage::running) stage_ = Stage::abandon;
  const auto advance = [&](Stage next) {
    stage_ = next;
    stage_t_s_ = t_s;
  };
  switch (stage_) {
    case Stage::low:
      advance(Stage::high);
      return Command::hydraulics_low;
    case Stage::high:
      if (t_s < plan_.low_s - kSlack_s) return std::nullopt;
      advance(Stage::start);
      return Command::hydraulics_high;
    case Stage::start:
      if (t_s < start_s() - kSlack_s) return std::nullopt;
      advance(Stage::running);
      return Command::start;
    case Stage::running:
      if (state == StationState::running) {
        held_since_s_ = held ? (held_since_s_ < 0.0 ? t_s : held_since_s_) : -1.0;
        const bool held_too_long = held && t_s - held_since_s_ >= plan_.hold_timeout_s - kSlack_s;
        if (program_s < plan_.duration_s - kSlack_s && !finishing && !held_too_long)
          return std::nullopt;
        return Command::stop;
      }
      if (state == StationState::stopping) return std::nullopt;
      if (state != StationState::hydraulics_high) {
        // Depressurised under the sequence's feet (an operator's hydraulics_off): end the run.
        stage_ = Stage::abandon;
        return std::nullopt;
      }
      advance(Stage::down);
      return Command::hydraulics_low;
    case Stage::down:
      if (t_s - stage_t_s_ < plan_.low_s - kSlack_s) return std::nullopt;
      advance(Stage::off);
      return Command::hydraulics_off;
    case Stage::off:
    case Stage::abandon:
      if (state == StationState::safe) {
        stage_ = Stage::done;
        return std::nullopt;
      }
      stage_ = Stage::off;
      return Command::hydraulics_off;
    case Stage::done:
      break;
  }
  return std::nullopt;
}

}  // namespace rig::rt
