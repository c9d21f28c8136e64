#include "safety/heartbeat_monitor.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "support/read_section.hpp"

namespace rig::safety {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

// Counts safe() calls (from the monitor thread) and remembers when the first one came.
class SafeCountingBackend final : public hal::Backend {
 public:
  std::atomic<int> safe_calls{0};
  std::atomic<std::int64_t> first_safe_ns{0};

  SetupResult open() override { return SetupResult::success(); }
  void close() noexcept override {}
  StepStatus read(Sample&) noexcept override { return StepStatus::ok; }
  StepStatus write(const CommandSet&) noexcept override { return StepStatus::ok; }
  void safe() noexcept override {
    if (safe_calls.fetch_add(1) == 0) first_safe_ns.store(now_ns());
  }
  std::string_view name() const noexcept override { return "safe-counting"; }
};

// Polls `done` every millisecond for at most `bound`; true when it held.
template <class Pred>
bool eventually(Pred done, std::chrono::milliseconds bound) {
  const auto end = Clock::now() + bound;
  while (!done()) {
    if (Clock::now() > end) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

// Beats every millisecond, like a 1 kHz loop, until stopped.
class BeatingThread {
 public:
  explicit BeatingThread(Heartbeat& hb)
      : thread_([this, &hb] {
          while (!stop_.load()) {
            hb.beat(now_ns());
            std::this_thread::sleep_for(1ms);
          }
        }) {}
  ~BeatingThread() { stop(); }
  void stop() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

constexpr MonitorConfig kFast{0.05, 0.0125};

TEST(HeartbeatMonitor, StalledHeartbeatRevokesTheGateAndDrivesSafe) {
  Heartbeat hb;
  OutputGate gate;
  SafeCountingBackend hal;
  HeartbeatMonitor monitor;
  ASSERT_TRUE(monitor.start(hb, gate, hal, kFast).ok);
  std::int64_t last_beat_ns = 0;
  for (int i = 0; i < 5; ++i) {
    last_beat_ns = now_ns();
    hb.beat(last_beat_ns);
    std::this_thread::sleep_for(1ms);
  }
  // timeout + 2 polls is 75 ms; allow 5x that on a busy machine.
  const auto bound = std::chrono::milliseconds(5 * 75);
  ASSERT_TRUE(eventually([&] { return monitor.stalled(); }, bound + 2s));
  EXPECT_TRUE(gate.revoked());
  EXPECT_GE(hal.safe_calls.load(), 1);
  const std::int64_t reaction_ns = hal.first_safe_ns.load() - last_beat_ns;
  // Never early: the monitor only trips after a full timeout of silence.
  EXPECT_GE(reaction_ns, static_cast<std::int64_t>(kFast.timeout_s * 1e9));
  EXPECT_LE(reaction_ns, std::chrono::nanoseconds(bound).count());
  const auto stall = monitor.stall();
  ASSERT_TRUE(stall.has_value());
  EXPECT_EQ(stall->last_count, 5u);
  EXPECT_EQ(stall->last_beat_ns, last_beat_ns);
  EXPECT_GE(stall->silent_s, kFast.timeout_s);
  monitor.stop();
}

TEST(HeartbeatMonitor, AdvancingHeartbeatNeverTrips) {
  Heartbeat hb;
  OutputGate gate;
  SafeCountingBackend hal;
  HeartbeatMonitor monitor;
  ASSERT_TRUE(monitor.start(hb, gate, hal, MonitorConfig{}).ok);
  {
    BeatingThread rt(hb);
    std::this_thread::sleep_for(300ms);
  }
  monitor.stop();
  EXPECT_FALSE(monitor.stalled());
  EXPECT_FALSE(gate.revoked());
  EXPECT_EQ(hal.safe_calls.load(), 0);
  EXPECT_GT(hb.read().count, 10u);
}

TEST(HeartbeatMonitor, DoesNotTripBeforeTheFirstBeatButDoesAfterIt) {
  Heartbeat hb;
  OutputGate gate;
  SafeCountingBackend hal;
  HeartbeatMonitor monitor;
  ASSERT_TRUE(monitor.start(hb, gate, hal, kFast).ok);
  std::this_thread::sleep_for(300ms);  // 6 timeouts without a single beat
  EXPECT_FALSE(monitor.stalled());
  EXPECT_EQ(hal.safe_calls.load(), 0);
  hb.beat(now_ns());
  EXPECT_TRUE(eventually([&] { return monitor.stalled(); }, 2s));
  EXPECT_EQ(monitor.stall()->last_count, 1u);
}

TEST(HeartbeatMonitor, StallStaysLatchedAndIsReportedOnceWhenBeatsResume) {
  Heartbeat hb;
  OutputGate gate;
  SafeCountingBackend hal;
  HeartbeatMonitor monitor;
  std::atomic<int> reports{0};
  std::atomic<std::uint64_t> reported_count{0};
  ASSERT_TRUE(monitor
                  .start(hb, gate, hal, kFast,
                         [&](const StallInfo& s) {
                           reported_count.store(s.last_count);
                           reports.fetch_add(1);
                         })
                  .ok);
  hb.beat(now_ns());
  hb.beat(now_ns());
  ASSERT_TRUE(eventually([&] { return reports.load() == 1; }, 2s));
  EXPECT_EQ(reported_count.load(), 2u);
  {
    BeatingThread rt(hb);  // the loop comes back
    std::this_thread::sleep_for(200ms);
  }
  monitor.stop();
  EXPECT_EQ(reports.load(), 1);
  EXPECT_TRUE(monitor.stalled());
  EXPECT_TRUE(gate.revoked());
}

TEST(HeartbeatMonitor, RefusesASecondStartAndStopsPromptly) {
  Heartbeat hb;
  OutputGate gate;
  SafeCountingBackend hal;
  HeartbeatMonitor monitor;
  ASSERT_TRUE(monitor.start(hb, gate, hal, MonitorConfig{10.0, 5.0}).ok);
  EXPECT_FALSE(monitor.start(hb, gate, hal, MonitorConfig{}).ok);
  const auto t0 = Clock::now();
  monitor.stop();
  // A 5 s poll must not delay stop(): it wakes the thread.
  EXPECT_LT(Clock::now() - t0, 2s);
  EXPECT_FALSE(monitor.running());
}

auto parse(const std::string& yaml) {
  return testing::read_section(yaml, "watchdog",
                               [](config::Reader& r) { return read_monitor_config(r); });
}

TEST(MonitorConfig, DefaultsToA100msTimeoutPolledFourTimesPerTimeout) {
  const auto p = parse("watchdog: {}\n");
  EXPECT_EQ(p.errors, "");
  EXPECT_DOUBLE_EQ(p.cfg.timeout_s, 0.1);
  EXPECT_DOUBLE_EQ(p.cfg.poll_period_s(), 0.025);
}

TEST(MonitorConfig, DerivesThePollFromTheConfiguredTimeout) {
  const auto p = parse("watchdog: {heartbeat_timeout_s: 0.2}\n");
  EXPECT_EQ(p.errors, "");
  EXPECT_DOUBLE_EQ(p.cfg.timeout_s, 0.2);
  EXPECT_DOUBLE_EQ(p.cfg.poll_period_s(), 0.05);
}

TEST(MonitorConfig, RejectsAPollLongerThanHalfTheTimeoutAndUnknownKeys) {
  EXPECT_NE(
      parse("watchdog: {heartbeat_timeout_s: 0.1, poll_s: 0.06}\n").errors.find("watchdog.poll_s"),
      std::string::npos);
  EXPECT_NE(parse("watchdog: {heartbeat_timeout_s: 0}\n").errors.find("heartbeat_timeout_s"),
            std::string::npos);
  EXPECT_NE(parse("watchdog: {timeout_s: 0.1}\n").errors.find("timeout_s"), std::string::npos);
}

}  // namespace
}  // namespace rig::safety
