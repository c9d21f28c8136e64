#pragma once
// Operating-system set-up of the RT thread: SCHED_FIFO, CPU affinity, locked memory and a
// prefaulted stack. Each helper returns {ok, reason} rather than throwing (realtime_tools style),
// and apply_realtime() decides by policy whether a failure stops the start (libfranka's
// RealtimeConfig::kEnforce) or only warns (kIgnore: CI and unprivileged users).

#include <cstddef>
#include <string>
#include <vector>

#include "rig/status.hpp"

namespace rig::rt {

enum class RealtimePolicy : unsigned char { enforce, ignore };

struct RealtimeRequest {
  RealtimePolicy policy = RealtimePolicy::ignore;
  int priority = 80;  // SCHED_FIFO priority, 1..99
  int cpu = -1;       // pin to this CPU; -1 = leave the affinity alone
  std::size_t stack_prefault_bytes = 256 * 1024;
};

// What apply_realtime() achieved; warnings are for the non-RT side to log once.
struct RealtimeOutcome {
  bool sched_fifo = false;
  bool memory_locked = false;
  bool pinned = false;
  std::vector<std::string> warnings;
};

SetupResult configure_sched_fifo(int priority);
SetupResult pin_to_cpu(int cpu);
SetupResult lock_memory();
// Touches `bytes` of stack so the RT thread never page-faults on first use of its stack.
void prefault_stack(std::size_t bytes) noexcept;

// Applies the request to the calling thread. With policy enforce, any failure to get SCHED_FIFO,
// locked memory or the requested CPU fails the whole call with the reasons; with ignore, the
// failures become warnings and the call succeeds.
SetupResult apply_realtime(const RealtimeRequest& request, RealtimeOutcome& outcome);

}  // namespace rig::rt
