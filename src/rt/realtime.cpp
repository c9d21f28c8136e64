#include "rt/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

#include "rt/rt_group_sched.hpp"

namespace rig::rt {

namespace {
std::string errno_text(int err) {
  return std::string(std::strerror(err));
}
}  // namespace

SetupResult configure_sched_fifo(int priority) {
  sched_param param{};
  param.sched_priority = priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (err != 0) {
    // EPERM with the capability granted is the RT_GROUP_SCHED trap: say so when it is.
    const std::string trap =
        err == EPERM ? explain_rt_group_sched(filesystem_reader(), kernel_release()) : "";
    return SetupResult::failure(
        "SCHED_FIFO priority " + std::to_string(priority) + " refused: " + errno_text(err) +
        (trap.empty() ? " (needs CAP_SYS_NICE or LimitRTPRIO)" : ": " + trap));
  }
  return SetupResult::success();
}

SetupResult pin_to_cpu(int cpu) {
  if (cpu < 0) return SetupResult::success();
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(static_cast<std::size_t>(cpu), &set);
  const int err = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
  if (err != 0) {
    return SetupResult::failure("cannot pin the loop to CPU " + std::to_string(cpu) + ": " +
                                errno_text(err));
  }
  return SetupResult::success();
}

SetupResult lock_memory() {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    return SetupResult::failure("mlockall failed: " + errno_text(errno) +
                                " (needs CAP_IPC_LOCK or LimitMEMLOCK=infinity)");
  }
  return SetupResult::success();
}

void prefault_stack(std::size_t bytes) noexcept {
  // Writes a stack array chunk by chunk (recursing for budgets above one chunk); the empty asm
  // with a memory clobber keeps the compiler from dropping the writes.
  constexpr std::size_t kChunk = 64 * 1024;
  unsigned char chunk[kChunk];
  std::memset(chunk, 0, kChunk);
  asm volatile("" : : "r"(chunk) : "memory");
  if (bytes > kChunk) prefault_stack(bytes - kChunk);
}

SetupResult apply_realtime(const RealtimeRequest& request, RealtimeOutcome& outcome) {
  std::vector<std::string> failures;
  const auto note = [&](const SetupResult& r, bool& flag) {
    flag = r.ok;
    if (!r.ok) failures.push_back(r.reason);
  };
  note(lock_memory(), outcome.memory_locked);
  note(pin_to_cpu(request.cpu), outcome.pinned);
  note(configure_sched_fifo(request.priority), outcome.sched_fifo);
  prefault_stack(request.stack_prefault_bytes);

  if (failures.empty()) return SetupResult::success();
  std::string all;
  for (const auto& f : failures) all += (all.empty() ? "" : "; ") + f;
  if (request.policy == RealtimePolicy::enforce) {
    return SetupResult::failure("realtime: enforce, but " + all);
  }
  outcome.warnings.push_back("realtime: ignore, running without real-time guarantees: " + all);
  return SetupResult::success();
}

}  // namespace rig::rt
