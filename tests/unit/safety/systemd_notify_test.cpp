#include "safety/systemd_notify.hpp"

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "safety/heartbeat_monitor.hpp"

namespace rig::safety {
namespace {

using namespace std::chrono_literals;

// A stand-in for systemd's notify socket: an AF_UNIX datagram socket in a temp dir, named by
// NOTIFY_SOCKET (with WATCHDOG_USEC/WATCHDOG_PID for this process) while the fixture lives. A
// thread keeps receiving, because the kernel queues only a few datagrams (max_dgram_qlen) and a
// full queue would block the sender.
class NotifySocket : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/rig_notify_XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    const std::string path = (dir_ / "notify").string();
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    ASSERT_GE(fd_, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    ASSERT_LT(path.size(), sizeof(addr.sun_path));
    std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
    ASSERT_EQ(bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)), 0);
    setenv("NOTIFY_SOCKET", path.c_str(), 1);
    setenv("WATCHDOG_USEC", "10000000", 1);
    setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);
    receiver_ = std::thread([this] { receive(); });
  }
  void TearDown() override {
    unsetenv("NOTIFY_SOCKET");
    unsetenv("WATCHDOG_USEC");
    unsetenv("WATCHDOG_PID");
    stop_.store(true);
    if (receiver_.joinable()) receiver_.join();
    if (fd_ >= 0) close(fd_);
    std::filesystem::remove_all(dir_);
  }

  // Every datagram received so far, and forgets them.
  std::vector<std::string> take() {
    std::this_thread::sleep_for(20ms);  // let the receiver pick up what was just sent
    const std::lock_guard lock(mutex_);
    return std::exchange(received_, {});
  }

 private:
  void receive() {
    char buf[512];
    while (!stop_.load()) {
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 5) <= 0) continue;
      const ssize_t n = recv(fd_, buf, sizeof(buf), 0);
      if (n <= 0) continue;
      const std::lock_guard lock(mutex_);
      received_.emplace_back(buf, static_cast<std::size_t>(n));
    }
  }

  std::filesystem::path dir_;
  int fd_ = -1;
  std::thread receiver_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::vector<std::string> received_;
};

int count_of(const std::vector<std::string>& v, const std::string& s) {
  int n = 0;
  for (const auto& x : v) n += x == s ? 1 : 0;
  return n;
}

TEST_F(NotifySocket, ReadyStoppingAndStatusArriveAsTheirAssignments) {
  EXPECT_TRUE(systemd::notify_ready());
  EXPECT_TRUE(systemd::notify_status("running\npaper001"));
  EXPECT_TRUE(systemd::notify_stopping());
  EXPECT_EQ(take(), (std::vector<std::string>{"READY=1", "STATUS=running paper001", "STOPPING=1"}));
}

TEST_F(NotifySocket, WatchdogIntervalIsWatchdogUsecForThisProcessOnly) {
  EXPECT_EQ(systemd::watchdog_interval(), std::chrono::microseconds(10'000'000));
  setenv("WATCHDOG_PID", std::to_string(getpid() + 1).c_str(), 1);  // meant for another process
  EXPECT_EQ(systemd::watchdog_interval().count(), 0);
}

class NullBackend final : public hal::Backend {
 public:
  SetupResult open() override { return SetupResult::success(); }
  void close() noexcept override {}
  StepStatus read(Sample&) noexcept override { return StepStatus::ok; }
  StepStatus write(const CommandSet&) noexcept override { return StepStatus::ok; }
  void safe() noexcept override {}
  std::string_view name() const noexcept override { return "null"; }
};

TEST_F(NotifySocket, MonitorPetsTheWatchdogOnlyWhileTheHeartbeatAdvances) {
  Heartbeat hb;
  OutputGate gate;
  NullBackend hal;
  HeartbeatMonitor monitor;
  ASSERT_TRUE(monitor.start(hb, gate, hal, MonitorConfig{0.05, 0.0125}).ok);
  EXPECT_TRUE(monitor.petting_systemd());

  std::this_thread::sleep_for(100ms);  // no beat yet: the loop has not proven it is alive
  EXPECT_EQ(count_of(take(), "WATCHDOG=1"), 0);

  std::atomic<bool> beating{true};
  std::thread rt([&] {
    for (std::int64_t t = 1; beating.load(); ++t) {
      hb.beat(t);
      std::this_thread::sleep_for(1ms);
    }
  });
  std::this_thread::sleep_for(200ms);
  beating.store(false);
  rt.join();
  const auto while_alive = take();
  EXPECT_GT(count_of(while_alive, "WATCHDOG=1"), 0);
  EXPECT_EQ(count_of(while_alive, "WATCHDOG=1"), static_cast<int>(while_alive.size()));

  const auto end = std::chrono::steady_clock::now() + 2s;
  while (!monitor.stalled() && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(1ms);
  }
  ASSERT_TRUE(monitor.stalled());
  const std::uint64_t pings_at_stall = monitor.watchdog_pings();
  take();  // pings sent between the last take() and the stall
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(take(), std::vector<std::string>{});
  EXPECT_EQ(monitor.watchdog_pings(), pings_at_stall);
  monitor.stop();
}

TEST(SystemdNotify, IsANoOpOutsideSystemd) {
  unsetenv("NOTIFY_SOCKET");
  unsetenv("WATCHDOG_USEC");
  EXPECT_FALSE(systemd::notify_ready());
  EXPECT_FALSE(systemd::notify_watchdog());
  EXPECT_EQ(systemd::watchdog_interval().count(), 0);
}

}  // namespace
}  // namespace rig::safety
