#pragma once
// The fixture of the `rigd serve` integration tests (serve_test.cpp, serve_tests_profile_test.cpp):
// a control-socket client and a real `rigd serve` child process on a copy of config/sim.yaml
// (the real clock) with its socket and telemetry in a temporary folder.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

namespace rig::serve_testing {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// A client of the control socket: one JSON line each way.
class Client {
 public:
  explicit Client(const std::string& path) {
    fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::snprintf(addr.sun_path, sizeof addr.sun_path, "%s", path.c_str());
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  }
  ~Client() { close(); }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  [[nodiscard]] bool connected() const { return connected_; }
  [[nodiscard]] int fd() const { return fd_; }
  // True once a read found the connection closed by the server.
  [[nodiscard]] bool at_eof() const { return eof_; }
  void send(const std::string& line) {
    const std::string data = line + "\n";
    ASSERT_EQ(::send(fd_, data.data(), data.size(), MSG_NOSIGNAL),
              static_cast<ssize_t>(data.size()));
  }
  std::optional<std::string> line(std::chrono::milliseconds timeout = 3000ms) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      if (const auto nl = buf_.find('\n'); nl != std::string::npos) {
        std::string l = buf_.substr(0, nl);
        buf_.erase(0, nl + 1);
        return l;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          end - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) return std::nullopt;
      char b[4096];
      const ssize_t n = ::recv(fd_, b, sizeof b, 0);
      if (n <= 0) {
        eof_ = true;  // the server closed the connection (or reset it)
        return std::nullopt;
      }
      buf_.append(b, static_cast<std::size_t>(n));
    }
  }
  // Sends a request and returns the parsed reply.
  YAML::Node ask(const std::string& request) {
    send(request);
    const auto l = line();
    EXPECT_TRUE(l.has_value()) << "no reply to " << request;
    return l ? YAML::Load(*l) : YAML::Node();
  }

 private:
  int fd_ = -1;
  bool connected_ = false;
  bool eof_ = false;
  std::string buf_;
};

inline std::string cmd(const std::string& name, const std::string& args = {}) {
  return "{\"v\":1,\"id\":7,\"cmd\":\"" + name + "\"" + args + "}";
}
inline std::string str(const YAML::Node& n) {
  return n && n.IsScalar() ? n.Scalar() : "<absent>";
}
inline bool ok(const YAML::Node& r) {
  return str(r["ok"]) == "true";
}
inline std::string code(const YAML::Node& r) {
  return str(r["error"]["code"]);
}

// A `rigd serve` child process on a copy of config/sim.yaml in a fresh temporary folder.
class ServeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rigd_serve_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    socket_ = (dir_ / "rigd.sock").string();
    std::ifstream in(RIG_SOURCE_DIR "/config/sim.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string yaml = ss.str();
    const auto replace = [&yaml](const std::string& from, const std::string& to) {
      const auto at = yaml.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      yaml.replace(at, from.size(), to);
    };
    replace("plant: rigs/", "plant: " RIG_SOURCE_DIR "/config/rigs/");
    replace("out_dir: runs/latest", "out_dir: " + (dir_ / "runs").string());
    // These tests are about the socket: a test machine without SCHED_FIFO, busy with the rest
    // of the suite, must not trip the overrun interlocks under them.
    replace("overrun: {policy: skip, max_consecutive: 10}",
            "overrun: {policy: skip, max_consecutive: 100000, max_per_second: 0}");
    // Anyone may connect (the unprivileged-peer test), only root and rigd's uid may operate.
    yaml += "\nserve:\n  socket: {path: " + socket_ + ", mode: \"0666\"}\n  log_level: debug\n";
    std::ofstream(dir_ / "rig.yaml") << yaml;
    start();
  }
  void TearDown() override {
    stop();
    fs::remove_all(dir_);
  }

  void start() {
    const std::string rigd = RIG_BINARY_DIR "/src/app/rigd";
    const std::string config = (dir_ / "rig.yaml").string();
    const std::string log = (dir_ / "rigd.log").string();
    pid_ = ::fork();
    if (pid_ == 0) {
      std::freopen(log.c_str(), "w", stderr);
      ::execl(rigd.c_str(), rigd.c_str(), "serve", "--config", config.c_str(), nullptr);
      ::_exit(127);
    }
    for (int i = 0; i < 500; ++i) {
      if (Client(socket_).connected()) return;
      std::this_thread::sleep_for(10ms);
    }
    FAIL() << "rigd serve did not open " << socket_ << "; log:\n" << log_text();
  }
  // SIGTERM; the exit status.
  int stop() {
    if (pid_ <= 0) return -1;
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  std::string log_text() const {
    std::ifstream in(dir_ / "rigd.log");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  // Polls status until `state` (or the timeout).
  bool wait_for_state(Client& c, const std::string& state, std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      if (str(c.ask(cmd("status"))["state"]) == state) return true;
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }
  struct Ran {
    int code;
    std::string out;
    std::string err;
  };
  Ran rigctl(const std::string& args) {
    const std::string out = (dir_ / "rigctl.out").string();
    const std::string err = (dir_ / "rigctl.err").string();
    const std::string command = RIG_BINARY_DIR "/src/app/rigctl --socket " + socket_ + " " + args +
                                " >" + out + " 2>" + err;
    const int status = std::system(command.c_str());
    const auto read = [](const std::string& p) {
      std::ifstream in(p);
      std::stringstream ss;
      ss << in.rdbuf();
      return ss.str();
    };
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(out), read(err)};
  }

  fs::path dir_;
  std::string socket_;
  pid_t pid_ = -1;
};

}  // namespace rig::serve_testing
