#include "safety/systemd_notify.hpp"

#include <systemd/sd-daemon.h>
#include <time.h>

#include <algorithm>
#include <cstdint>
#include <string>

namespace rig::safety::systemd {
namespace {

bool send(const char* state) {
  return sd_notify(0, state) > 0;
}

}  // namespace

std::chrono::microseconds watchdog_interval() {
  std::uint64_t usec = 0;
  // 0: keep the variables, so that a later call (or a child) still sees them.
  if (sd_watchdog_enabled(0, &usec) <= 0) return std::chrono::microseconds{0};
  return std::chrono::microseconds{static_cast<std::chrono::microseconds::rep>(usec)};
}

bool notify_watchdog() {
  return send("WATCHDOG=1");
}
bool notify_ready() {
  return send("READY=1");
}
bool notify_stopping() {
  return send("STOPPING=1");
}
bool notify_reloading() {
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  const auto usec = static_cast<unsigned long long>(now.tv_sec) * 1000000ULL +
                    static_cast<unsigned long long>(now.tv_nsec) / 1000ULL;
  const std::string s = "RELOADING=1\nMONOTONIC_USEC=" + std::to_string(usec);
  return send(s.c_str());
}

bool notify_status(std::string_view status) {
  // sd_notify's state is newline-separated assignments: a newline would start a new one.
  std::string s = "STATUS=";
  s += status;
  std::replace(s.begin(), s.end(), '\n', ' ');
  return send(s.c_str());
}

}  // namespace rig::safety::systemd
