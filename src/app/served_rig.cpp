#include "app/served_rig.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "app/telemetry_header.hpp"
#include "rt/clock.hpp"
#include "telemetry/columns.hpp"

namespace rig::app {

namespace {

using Clock = std::chrono::steady_clock;

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

ServedRig::ServedRig(ConfigSource source, RigSetup setup, RigNodes nodes, ServeBridge& bridge)
    : source_(std::move(source)),
      setup_(std::move(setup)),
      nodes_(std::move(nodes)),
      bridge_(bridge),
      handoffs_(std::make_unique<control::ControllerHandoff[]>(setup_.channels.size())) {
  // A daemon drives a rig in real time, whatever the file's run.clock says (serve_command warns).
  setup_.clock = ClockKind::real_time;
}

ServedRig::~ServedRig() {
  stop();
}

std::unique_ptr<telemetry::Writer> ServedRig::start_writer(const std::filesystem::path& csv,
                                                           SetupResult& result) const {
  auto writer = std::make_unique<telemetry::Writer>(
      telemetry_columns(setup_), setup_.telemetry.ring_records, setup_.telemetry.decimation);
  result = writer->start(csv, telemetry_header(setup_, writer->columns()));
  return writer;
}

SetupResult ServedRig::open(const std::filesystem::path& csv) {
  stop();
  if (const auto opened = setup_.backend->open(); !opened) {
    setup_.backend->close();
    return SetupResult::failure("cannot open the " + std::string(setup_.backend->name()) +
                                " backend: " + opened.reason);
  }
  setup_.backend->safe();
  SetupResult started = SetupResult::success();
  writer_ = start_writer(csv, started);
  if (!started) {
    writer_.reset();
    setup_.backend->close();
    return SetupResult::failure("cannot write telemetry: " + started.reason);
  }
  csv_ = csv;
  gate_ = std::make_unique<safety::OutputGate>();
  heartbeat_ = std::make_unique<safety::Heartbeat>();
  monitor_ = std::make_unique<safety::HeartbeatMonitor>();

  rt::RunPlan plan = setup_.plan;
  plan.duration_s = 1e300;  // a served test runs until the operator stops it
  rt::CycleIo io;
  io.events = &bridge_;  // the bridge forwards to the event log and feeds the writer
  io.gate = gate_.get();
  io.heartbeat = heartbeat_.get();
  io.handoffs = handoffs_.get();
  cycle_ = std::make_unique<rt::Cycle>(
      *setup_.backend, setup_.channels, io, plan,
      std::vector<telemetry::Window>(setup_.channels.size(), telemetry::Window{0.0, 1e300, false}));
  cycle_->set_hook(&bridge_);
  clock_ = std::make_unique<rt::MonotonicClock>();
  loop_ = std::make_unique<rt::Loop>(setup_.loop, *clock_, *cycle_);
  bridge_.attach(*loop_, setup_.loop.period_s, setup_.channels.size());
  bridge_.set_telemetry(writer_.get());
  open_ = true;
  return SetupResult::success();
}

SetupResult ServedRig::run(std::vector<std::string>& warnings) {
  if (!open_ || rt_thread_.joinable()) return SetupResult::failure("the rig is not open");
  if (const auto s = monitor_->start(
          *heartbeat_, *gate_, *setup_.backend, setup_.watchdog,
          [](const safety::StallInfo& st) {
            spdlog::critical("RT loop stalled for {:.3f} s: outputs revoked (safe)", st.silent_s);
          });
      !s) {
    return SetupResult::failure("cannot start the heartbeat watchdog: " + s.reason);
  }
  finished_.store(false, std::memory_order_release);
  std::atomic<bool> configured{false};
  SetupResult realtime = SetupResult::success();
  rt::RealtimeOutcome outcome;
  const std::uint64_t steps_before = bridge_.steps();
  rt_thread_ = std::thread([&, this] {
    realtime = rt::apply_realtime(setup_.loop.realtime, outcome);
    const bool ok = realtime.ok;
    configured.store(true, std::memory_order_release);
    if (ok) loop_->run();
    finished_.store(true, std::memory_order_release);
  });
  while (!configured.load(std::memory_order_acquire)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  warnings = outcome.warnings;
  if (!realtime) return SetupResult::failure("real-time set-up refused: " + realtime.reason);
  // Up once the loop has run a first status period (it holds the outputs in SAFE).
  while (bridge_.steps() == steps_before && !finished()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return SetupResult::success();
}

void ServedRig::stop() {
  if (rt_thread_.joinable()) rt_thread_.join();
  if (monitor_) monitor_->stop();
  if (writer_) writer_->stop();
  if (open_) {
    setup_.backend->safe();
    setup_.backend->close();
    open_ = false;
  }
}

bool ServedRig::wait_cycles(std::uint64_t n, double timeout_s) const {
  const std::uint64_t from = bridge_.steps();
  const auto deadline = Clock::now() + seconds(timeout_s);
  while (bridge_.steps() < from + n) {
    if (finished()) return true;
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return true;
}

ApplyResult ServedRig::retune(const ReloadPlan& plan, ConfigSource source, RigSetup& candidate,
                              RigNodes nodes, const std::filesystem::path& csv, double timeout_s) {
  std::span<control::ControllerHandoff> slots(handoffs_.get(), setup_.channels.size());
  ApplyResult result = offer_retunes(plan, candidate, slots);
  if (!result.ok) return result;
  const auto deadline = Clock::now() + seconds(timeout_s);
  for (;;) {
    bool pending = false;
    for (auto& h : slots) pending = pending || h.pending();
    if (!pending || finished()) break;
    if (Clock::now() > deadline) {
      // The RT thread stopped cycling: it will take the offers when it runs again. Say so.
      result.ok = false;
      result.message = "reload: the loop did not take the new gains within " +
                       std::to_string(timeout_s) + " s; they apply when it cycles again";
      return result;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  for (auto& h : slots) h.collect();  // the retired controllers, freed here, off the RT thread

  // From here the running setup is the candidate's (its controllers are in our channels).
  source_ = std::move(source);
  nodes_ = std::move(nodes);
  setup_.config_hash = candidate.config_hash;
  setup_.description = candidate.description;
  // A new file whose header names the new hash: each telemetry file has one configuration.
  SetupResult started = SetupResult::success();
  auto next = start_writer(csv, started);
  if (!started) {
    result.message += "\n(telemetry stays in " + csv_.string() + ": " + started.reason + ")";
    return result;
  }
  bridge_.set_telemetry(next.get());
  (void)wait_cycles(2, timeout_s);  // the RT thread has pushed its last record to the old one
  writer_->stop();
  writer_ = std::move(next);
  csv_ = csv;
  return result;
}

std::uint64_t ServedRig::records_written() const noexcept {
  return writer_ ? writer_->written() : 0;
}

std::uint64_t ServedRig::records_dropped() const noexcept {
  return writer_ ? writer_->dropped() : 0;
}

}  // namespace rig::app
