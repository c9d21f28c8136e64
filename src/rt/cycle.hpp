#pragma once
// One control cycle's data flow (ARCHITECTURE.md): read -> supervisor.validate -> estimate ->
// operator commands -> program (reference) -> supervisor limits -> controller -> shape ->
// supervisor command limits -> gated write -> telemetry, flight recorder, heartbeat. Timing lives
// in Loop; this class does the work of one tick so benchmarks and tests drive it directly.
//
// Outputs per station state: with the loop closed (HYDRAULICS_*, RUNNING, STOPPING) the
// controller's command and the state's hydraulics; in SAFE and after an interlock, valve null and
// hydraulics off written every cycle with the watchdog output still toggling (the loop is
// healthy); after a power_off trip (e-stop grade) and whenever the gate is revoked, hal.safe()
// every cycle, so the watchdog output stops and the external safety relay drops. The cycle that
// detects a fault drives hal.safe() before it ends.

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "rig/estimate.hpp"
#include "rig/hal/backend.hpp"
#include "rt/channel.hpp"
#include "rt/cycle_hook.hpp"
#include "rt/program.hpp"
#include "rt/run_sequence.hpp"
#include "rt/test_profile.hpp"
#include "safety/event.hpp"
#include "safety/heartbeat.hpp"
#include "safety/output_gate.hpp"
#include "safety/supervisor.hpp"
#include "telemetry/metrics.hpp"
#include "telemetry/record.hpp"
#include "telemetry/writer.hpp"

namespace rig::telemetry {
class FlightRecorder;
}
namespace rig::control {
class ControllerHandoff;
}

namespace rig::rt {

// The shape of one test run.
struct RunPlan {
  double duration_s = 10.0;   // follow the reference this long (program time)
  double fade_s = 0.5;        // blend length of start, hold, resume and the end-of-test stop
  double post_fault_s = 0.1;  // after a fault, keep recording (outputs safe) this long
  double period_s = 1e-3;
  double low_s = 0.1;           // the run sequence's dwell at low pressure
  double high_s = 0.3;          // ... and at high pressure before the start
  double hold_timeout_s = 5.0;  // a one-shot run stops a test held this long
  // The rig file's named tests (`tests:`), which a start may select by index; shared so that a
  // cycle keeps the ones it may run alive whatever happens to the setup it came from.
  std::shared_ptr<const std::vector<TestProfile>> tests;
};

// The one-shot run's operator sequence of a plan.
[[nodiscard]] inline SequencePlan sequence_plan(const RunPlan& p) noexcept {
  return {p.low_s, p.high_s, p.duration_s, p.post_fault_s, p.hold_timeout_s};
}

// What the cycle reports to besides the HAL; every member may be null.
struct CycleIo {
  telemetry::Writer* telemetry = nullptr;
  safety::EventSink* events = nullptr;
  safety::OutputGate* gate = nullptr;
  safety::Heartbeat* heartbeat = nullptr;
  telemetry::FlightRecorder* recorder = nullptr;
  RunSequence* sequence = nullptr;  // the one-shot run's operator; null = commands only
  // One per channel (or null): a live retune's new controller, swapped in at the top of the
  // channel's next control step with the last (saturated) command, so it starts bumplessly.
  control::ControllerHandoff* handoffs = nullptr;
};

class Cycle {
 public:
  // Non-RT. `channels` and everything in `io` must outlive the cycle.
  Cycle(hal::Backend& hal, std::vector<Channel>& channels, const CycleIo& io, const RunPlan& plan,
        const std::vector<telemetry::Window>& metric_windows);

  // RT. Reads a first sample at loop time t_s and resets the estimators from it. Faults if the
  // read fails.
  void arm(double t_s) noexcept;
  // RT. One cycle at loop time t_s. wake_mono_ns is the real CLOCK_MONOTONIC time the cycle
  // began (compute time is measured from it even on virtual time). Returns true once the run
  // sequence is done (never without one).
  bool step(double t_s, std::uint64_t cycle, std::int64_t wake_mono_ns, double latency_us) noexcept;
  // A start that selects no test profile: the channels' own references.
  static constexpr std::size_t kChannelReferences = std::numeric_limits<std::size_t>::max();
  // RT (the RT thread, between steps). An operator command applied at the next step. `test`
  // (start only) indexes plan.tests; an index beyond them leaves the command unjudged (no start).
  void command(safety::Command c, std::size_t test = kChannelReferences) noexcept {
    pending_ = c;
    pending_test_ = test;
  }
  // Non-RT, before the loop starts. `hook` (may be null) must outlive the cycle's steps.
  void set_hook(CycleHook* hook) noexcept { hook_ = hook; }
  // RT. Latches a fault raised outside the cycle (the loop's overrun watchdogs, an abort).
  void trip(safety::Trip t) noexcept {
    t.t_s = stamp_.t_s;
    supervisor_.trip(t, stamp_);
  }

  [[nodiscard]] const safety::Supervisor& supervisor() const noexcept { return supervisor_; }
  [[nodiscard]] safety::StationState state() const noexcept { return supervisor_.state(); }
  [[nodiscard]] const safety::Interlock& interlock() const noexcept {
    return supervisor_.interlock();
  }
  [[nodiscard]] const telemetry::MetricsAccumulator& metrics(std::size_t ch) const noexcept {
    return metrics_[ch];
  }
  [[nodiscard]] const CommandSet& last_command() const noexcept { return command_; }
  [[nodiscard]] const ReferenceSet& last_reference() const noexcept { return reference_; }
  [[nodiscard]] double last_compute_us() const noexcept { return record_.compute_us; }
  // Test time of the last step: loop time since the test's start (negative before it).
  [[nodiscard]] double test_time_s() const noexcept { return stamp_.t_s; }
  // The plan.tests index of the test the last accepted start selected (kChannelReferences for
  // the channels' own references, and before any start).
  [[nodiscard]] std::size_t test() const noexcept { return test_; }

 private:
  void apply(safety::Command c, std::size_t test = kChannelReferences) noexcept;
  void apply_action(safety::Action a) noexcept;
  void compute_commands() noexcept;
  void write_outputs() noexcept;
  void null_commands() noexcept;
  void fill_record(std::uint64_t cycle, double latency_us) noexcept;

  hal::Backend& hal_;
  std::vector<Channel>& channels_;
  CycleIo io_;
  CycleHook* hook_ = nullptr;
  RunPlan plan_;
  safety::Supervisor supervisor_;
  Program program_;
  std::array<estimate::ChannelEstimator, kMaxChannels> estimators_{};
  std::array<telemetry::MetricsAccumulator, kMaxChannels> metrics_{};
  Sample sample_;
  ReferenceSet reference_;
  std::array<double, kMaxChannels> error_{};  // this cycle's reference - controlled value
  CommandSet command_;
  telemetry::Record record_;
  safety::Stamp stamp_;
  std::optional<safety::Command> pending_;
  std::size_t pending_test_ = kChannelReferences;
  std::size_t test_ = kChannelReferences;
  // Program time at which the running test stops itself (its profile's duration_s).
  double test_duration_s_ = std::numeric_limits<double>::infinity();
  double start_t_s_ = 0.0;  // loop time of the test's start (planned until it happens)
  std::array<double, kMaxChannels> far_end_hold_{};  // last finite far-end command
  bool toggle_ = false;
  bool fault_handled_ = false;  // the latched fault's safe() and recorder trigger are done
};

}  // namespace rig::rt
