#pragma once
// Why SCHED_FIFO can be refused under systemd although the unit grants CAP_SYS_NICE and
// LimitRTPRIO (systemd/README.md, "The RT_GROUP_SCHED trap"): with CONFIG_RT_GROUP_SCHED a
// cgroup's real-time tasks share its cpu.rt_runtime_us budget, systemd leaves every service's
// budget at 0, and sched_setscheduler() fails with EPERM. On cgroup v2 such a kernel gives
// real-time budgets to the root cgroup only, so every service is refused.
//
// explain_rt_group_sched() looks, through `read` (a file's text, or nullopt when unreadable; the
// real one reads the filesystem), at /boot/config-<release> and /proc/self/cgroup (and on
// cgroup v1 the cgroup's cpu.rt_runtime_us). It returns the explanation with the cgroup and the
// fix when that is the cause, and "" when it is not or cannot be told (no kernel config).

#include <functional>
#include <optional>
#include <string>

namespace rig::rt {

using FileReader = std::function<std::optional<std::string>(const std::string& path)>;

[[nodiscard]] std::string explain_rt_group_sched(const FileReader& read,
                                                 const std::string& kernel_release);

// The filesystem's reader and this kernel's release (uname -r).
[[nodiscard]] FileReader filesystem_reader();
[[nodiscard]] std::string kernel_release();

}  // namespace rig::rt
