#include "rt/rt_group_sched.hpp"

#include <sys/utsname.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace rig::rt {

namespace {

bool kernel_has_rt_group_sched(const std::string& config) {
  std::istringstream in(config);
  for (std::string line; std::getline(in, line);) {
    if (line == "CONFIG_RT_GROUP_SCHED=y") return true;
  }
  return false;
}

struct Cgroup {
  bool v1 = false;        // a v1 hierarchy with the cpu controller
  std::string path;       // e.g. /system.slice/rigd.service
  std::string hierarchy;  // v1: the controller list of the cpu hierarchy, e.g. cpu,cpuacct
};

// /proc/self/cgroup: "hierarchy-ID:controller-list:path" per line; v2 is "0::path".
std::optional<Cgroup> own_cgroup(const std::string& text) {
  std::istringstream in(text);
  std::optional<Cgroup> v2;
  for (std::string line; std::getline(in, line);) {
    const auto a = line.find(':');
    const auto b = a == std::string::npos ? a : line.find(':', a + 1);
    if (b == std::string::npos) continue;
    const std::string controllers = line.substr(a + 1, b - a - 1);
    const std::string path = line.substr(b + 1);
    std::istringstream list(controllers);
    for (std::string c; std::getline(list, c, ',');) {
      if (c == "cpu") return Cgroup{true, path, controllers};
    }
    if (controllers.empty()) v2 = Cgroup{false, path, ""};
  }
  return v2;
}

}  // namespace

std::string explain_rt_group_sched(const FileReader& read, const std::string& kernel_release) {
  const auto config = read("/boot/config-" + kernel_release);
  if (!config || !kernel_has_rt_group_sched(*config)) return "";
  const std::string head = "the kernel has CONFIG_RT_GROUP_SCHED";
  const std::string fix =
      "; boot a kernel without it (Debian's linux-image-amd64 and linux-image-rt-amd64 have it "
      "off) or give the cgroup a real-time budget (systemd/README.md, the RT_GROUP_SCHED trap)";
  const auto text = read("/proc/self/cgroup");
  const auto cgroup = text ? own_cgroup(*text) : std::nullopt;
  if (!cgroup) return head + fix;
  if (!cgroup->v1) {
    return head + " and this process is in the cgroup v2 group " + cgroup->path +
           ", which has no real-time budget (v2 grants one to the root group only)" + fix;
  }
  const std::string budget_file =
      "/sys/fs/cgroup/" + cgroup->hierarchy + cgroup->path + "/cpu.rt_runtime_us";
  const auto budget = read(budget_file);
  if (budget && std::strtol(budget->c_str(), nullptr, 10) > 0) return "";  // not this trap
  return head + " and this process's cgroup " + cgroup->path + " has no real-time budget (" +
         budget_file + (budget ? " = 0" : " unreadable") + ")" + fix + ", e.g. echo 950000 > " +
         budget_file + " after its parents'";
}

FileReader filesystem_reader() {
  return [](const std::string& path) -> std::optional<std::string> {
    std::ifstream in(path);
    if (!in) return std::nullopt;
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
}

std::string kernel_release() {
  utsname u{};
  if (uname(&u) != 0) return "";
  return u.release;
}

}  // namespace rig::rt
