#pragma once
// The operator's sequence of a one-shot `rigd run`, played on the RT thread in loop time so a
// virtual-time run is deterministic: hydraulics low at 0, high after low_s, start after high_s
// more, stop when the program has run its duration, then back down: hydraulics low, off after
// low_s, done once SAFE. A refused command ends the run (depressurised); a fault ends it
// post_fault_s after the trip (recording on with the outputs safe); finish() -- the first SIGINT
// or SIGTERM -- stops a running test the orderly way or depressurises one not yet started.

#include <atomic>
#include <optional>

#include "safety/station.hpp"

namespace rig::rt {

struct SequencePlan {
  double low_s = 0.1;   // dwell at low pressure, on the way up and on the way down
  double high_s = 0.3;  // at high pressure before the start (the supply settles)
  double duration_s = 10.0;
  double post_fault_s = 0.1;
  // A hold (a limit's action) waits for the operator; a one-shot run has none at hand, so after
  // this long on hold it stops the test.
  double hold_timeout_s = 5.0;
};

class RunSequence {
 public:
  explicit RunSequence(const SequencePlan& plan) noexcept : plan_(plan) {}

  // RT. The command to issue this cycle, if any. `t_s` is loop time, `program_s` the program
  // time, `state` the station's state before the command, `held` whether the test is on hold.
  std::optional<safety::Command> next(double t_s, double program_s, safety::StationState state,
                                      bool held) noexcept;
  // RT. The command returned by the last next() was refused.
  void refused() noexcept { stage_ = Stage::abandon; }

  // Any thread (signal handler included): end the run the orderly way.
  void finish() noexcept { finish_.store(true, std::memory_order_relaxed); }
  [[nodiscard]] bool done() const noexcept { return stage_ == Stage::done; }
  // The loop time at which the test starts (planned until it has started).
  [[nodiscard]] double start_s() const noexcept { return plan_.low_s + plan_.high_s; }

 private:
  enum class Stage : unsigned char { low, high, start, running, down, off, abandon, done };
  SequencePlan plan_;
  Stage stage_ = Stage::low;
  double stage_t_s_ = 0.0;
  double fault_t_s_ = -1.0;
  double held_since_s_ = -1.0;
  std::atomic<bool> finish_{false};
};

}  // namespace rig::rt
