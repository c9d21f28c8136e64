// The RT_GROUP_SCHED diagnosis (src/rt/rt_group_sched.hpp) against hand-made /boot, /proc and
// /sys contents: it names the trap only when the kernel has the option and the cgroup lacks a
// budget, and stays silent otherwise.
#include "rt/rt_group_sched.hpp"

#include <gtest/gtest.h>

#include <map>

namespace rig::rt {
namespace {

constexpr const char* kRelease = "6.1.0-test";
constexpr const char* kConfig = "/boot/config-6.1.0-test";

FileReader files(std::map<std::string, std::string> contents) {
  return [contents](const std::string& path) -> std::optional<std::string> {
    const auto it = contents.find(path);
    if (it == contents.end()) return std::nullopt;
    return it->second;
  };
}

TEST(RtGroupSched, SilentWhenTheKernelLacksTheOption) {
  const auto read = files({{kConfig, "CONFIG_PREEMPT_RT=y\n# CONFIG_RT_GROUP_SCHED is not set\n"},
                           {"/proc/self/cgroup", "0::/system.slice/rigd.service\n"}});
  EXPECT_EQ(explain_rt_group_sched(read, kRelease), "");
}

TEST(RtGroupSched, SilentWhenTheKernelConfigCannotBeRead) {
  EXPECT_EQ(explain_rt_group_sched(files({}), kRelease), "");
}

TEST(RtGroupSched, NamesTheV1CgroupAndItsZeroBudget) {
  const std::string budget =
      "/sys/fs/cgroup/cpu,cpuacct/system.slice/rigd.service/cpu.rt_runtime_us";
  const auto read = files({{kConfig, "CONFIG_CGROUP_SCHED=y\nCONFIG_RT_GROUP_SCHED=y\n"},
                           {"/proc/self/cgroup",
                            "12:memory:/system.slice/rigd.service\n"
                            "4:cpu,cpuacct:/system.slice/rigd.service\n"
                            "1:name=systemd:/system.slice/rigd.service\n"},
                           {budget, "0\n"}});
  const std::string why = explain_rt_group_sched(read, kRelease);
  EXPECT_NE(why.find("CONFIG_RT_GROUP_SCHED"), std::string::npos) << why;
  EXPECT_NE(why.find("/system.slice/rigd.service has no real-time budget"), std::string::npos)
      << why;
  EXPECT_NE(why.find(budget + " = 0"), std::string::npos) << why;
}

TEST(RtGroupSched, SilentWhenTheV1CgroupHasABudget) {
  const auto read = files({{kConfig, "CONFIG_RT_GROUP_SCHED=y\n"},
                           {"/proc/self/cgroup", "4:cpu,cpuacct:/system.slice/rigd.service\n"},
                           {"/sys/fs/cgroup/cpu,cpuacct/system.slice/rigd.service/"
                            "cpu.rt_runtime_us",
                            "950000\n"}});
  EXPECT_EQ(explain_rt_group_sched(read, kRelease), "");
}

TEST(RtGroupSched, OnCgroupV2EveryServiceIsRefused) {
  const auto read = files({{kConfig, "CONFIG_RT_GROUP_SCHED=y\n"},
                           {"/proc/self/cgroup", "0::/system.slice/rigd.service\n"}});
  const std::string why = explain_rt_group_sched(read, kRelease);
  EXPECT_NE(why.find("cgroup v2 group /system.slice/rigd.service"), std::string::npos) << why;
  EXPECT_NE(why.find("root group only"), std::string::npos) << why;
}

}  // namespace
}  // namespace rig::rt
