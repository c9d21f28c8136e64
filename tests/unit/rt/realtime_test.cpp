// The realtime: enforce | ignore policy. A CPU that does not exist makes pinning fail on any
// machine, privileged or not, so the policy's handling of a failure is testable here.
#include "rt/realtime.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace rig::rt {
namespace {

RealtimeRequest impossible_request(RealtimePolicy policy) {
  RealtimeRequest r;
  r.policy = policy;
  r.cpu = 1023;  // no such CPU here
  r.priority = 1;
  return r;
}

// Runs on a fresh thread so that SCHED_FIFO or pinning never sticks to the test runner.
std::pair<SetupResult, RealtimeOutcome> apply_on_thread(const RealtimeRequest& request) {
  std::pair<SetupResult, RealtimeOutcome> result;
  std::thread([&] { result.first = apply_realtime(request, result.second); }).join();
  return result;
}

TEST(Realtime, EnforceRefusesToStartAndSaysWhy) {
  const auto [r, outcome] = apply_on_thread(impossible_request(RealtimePolicy::enforce));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("realtime: enforce"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("CPU 1023"), std::string::npos) << r.reason;
  EXPECT_FALSE(outcome.pinned);
}

TEST(Realtime, IgnoreWarnsOnceAndRuns) {
  const auto [r, outcome] = apply_on_thread(impossible_request(RealtimePolicy::ignore));
  EXPECT_TRUE(r.ok);
  ASSERT_EQ(outcome.warnings.size(), 1u);
  EXPECT_NE(outcome.warnings[0].find("CPU 1023"), std::string::npos);
}

}  // namespace
}  // namespace rig::rt
