#pragma once
// One configuration's running loop under `rigd serve`: the setup it was loaded from (and the YAML
// sections a reload compares against), its telemetry file, the Cycle and Loop, the heartbeat
// watchdog and the RT thread. rigd serve keeps one at a time:
//  - a reload that only retunes hands new controllers to the running one (retune());
//  - a reload that needs SAFE state stops it and starts a ServedRig of the new setup; if that
//    cannot open its HAL, the previous one is opened and run again (a ServedRig can be opened,
//    run and stopped more than once).
// Everything here is non-RT; the RT thread runs only Loop::run().

#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/reload_apply.hpp"
#include "app/reload_plan.hpp"
#include "app/rig_setup.hpp"
#include "app/serve_bridge.hpp"
#include "control/controller_handoff.hpp"
#include "rt/realtime.hpp"
#include "safety/heartbeat.hpp"
#include "safety/heartbeat_monitor.hpp"
#include "safety/output_gate.hpp"
#include "telemetry/writer.hpp"

namespace rig::app {

// What a served configuration was loaded from: a reload re-reads `text` from `file` (and drops
// the sets), a `set` adds to `sets` and keeps the text it was loaded from.
struct ConfigSource {
  std::string file;
  std::string text;
  std::vector<std::string> sets;  // "key.path=value", in the order given
};

class ServedRig {
 public:
  // `setup` must be valid and its HAL not open; the bridge outlives the ServedRig.
  ServedRig(ConfigSource source, RigSetup setup, RigNodes nodes, ServeBridge& bridge);
  ~ServedRig();
  ServedRig(const ServedRig&) = delete;
  ServedRig& operator=(const ServedRig&) = delete;

  // Opens the HAL with its outputs safe, starts the telemetry file `csv` and builds the loop.
  // On failure everything opened is closed again.
  SetupResult open(const std::filesystem::path& csv);
  // Starts the RT thread (real-time set-up per loop.realtime) and returns once the loop holds
  // the outputs in SAFE and has published its first status, or the set-up was refused.
  // `warnings` receives the real-time set-up's warnings.
  SetupResult run(std::vector<std::string>& warnings);
  // True once the RT thread has left the loop (a finish, a restart, or a refused set-up).
  [[nodiscard]] bool finished() const noexcept { return finished_.load(std::memory_order_acquire); }
  // Ends nothing by itself: joins a finished RT thread (ask the bridge to finish or restart
  // first), stops the watchdog and the telemetry file, drives the HAL safe and closes it.
  // Idempotent.
  void stop();

  // A gains-only reload: hands `candidate`'s controllers to the loop, waits (up to `timeout_s`)
  // until the RT thread took every one, frees the old ones, and from then on reports the
  // candidate's source, sections and hash. The telemetry continues in `csv`, whose header names
  // the new hash. Refused, with nothing changed, unless plan.kind() == gains.
  ApplyResult retune(const ReloadPlan& plan, ConfigSource source, RigSetup& candidate,
                     RigNodes nodes, const std::filesystem::path& csv, double timeout_s = 2.0);

  [[nodiscard]] const ConfigSource& source() const noexcept { return source_; }
  [[nodiscard]] const RigSetup& setup() const noexcept { return setup_; }
  [[nodiscard]] const RigNodes& nodes() const noexcept { return nodes_; }
  [[nodiscard]] const rt::Cycle* cycle() const noexcept { return cycle_.get(); }
  [[nodiscard]] std::filesystem::path telemetry_file() const { return csv_; }
  [[nodiscard]] std::uint64_t records_written() const noexcept;
  [[nodiscard]] std::uint64_t records_dropped() const noexcept;

 private:
  std::unique_ptr<telemetry::Writer> start_writer(const std::filesystem::path& csv,
                                                  SetupResult& result) const;
  // Waits until the RT thread has finished two more cycles (it no longer uses what was swapped
  // out before the wait), or the loop ended. False on timeout.
  bool wait_cycles(std::uint64_t n, double timeout_s) const;

  ConfigSource source_;
  RigSetup setup_;
  RigNodes nodes_;
  ServeBridge& bridge_;
  std::filesystem::path csv_;
  std::unique_ptr<telemetry::Writer> writer_;
  std::unique_ptr<control::ControllerHandoff[]> handoffs_;
  // Fresh for every open(): a revoked gate, the last loop's beats or a latched stall belong to
  // the loop that had them.
  std::unique_ptr<safety::OutputGate> gate_;
  std::unique_ptr<safety::Heartbeat> heartbeat_;
  std::unique_ptr<safety::HeartbeatMonitor> monitor_;
  std::unique_ptr<rt::Cycle> cycle_;
  std::unique_ptr<rt::Loop> loop_;
  std::unique_ptr<rt::Clock> clock_;
  std::thread rt_thread_;
  std::atomic<bool> finished_{false};
  bool open_ = false;
};

}  // namespace rig::app
