#pragma once
// A thin wrapper over libsystemd's sd_notify protocol (a datagram to $NOTIFY_SOCKET). Outside
// systemd (no NOTIFY_SOCKET) every call is a no-op that returns false. Non-RT: the calls format
// strings and issue a sendmsg; the heartbeat monitor thread is the one that pets the watchdog.

#include <chrono>
#include <string_view>

namespace rig::safety::systemd {

// The unit's WatchdogSec as systemd passed it (WATCHDOG_USEC for this very process), zero when
// the watchdog is disabled. Ping at least every half of it (sd_watchdog_enabled(3)).
[[nodiscard]] std::chrono::microseconds watchdog_interval();

// Each returns true when the datagram was sent.
bool notify_watchdog();  // WATCHDOG=1
bool notify_ready();     // READY=1
bool notify_stopping();  // STOPPING=1
// RELOADING=1 with MONOTONIC_USEC (systemd 253 wants the time of the reload's start), before a
// reload restarts the loop; READY=1 ends it.
bool notify_reloading();
bool notify_status(std::string_view status);  // STATUS=<status>, newlines replaced by spaces

}  // namespace rig::safety::systemd
