// `rigctl reload` planning on the shipped config/sim.yaml: the edited text is loaded as the same
// file (so rigs/paper000.yaml resolves) and compared with the running setup.

#include "app/reload_plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "app/reload_apply.hpp"

namespace rig::app {
namespace {

const std::string kName = RIG_SOURCE_DIR "/config/sim.yaml";

std::string sim_text() {
  std::ifstream f(kName);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// The text with the first `from` replaced by `to` (the edit must apply).
std::string edited(const std::string& from, const std::string& to) {
  std::string text = sim_text();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

struct Running {
  RigSetup setup = load_rig_text(sim_text(), kName);
  RigNodes nodes = load_rig_nodes_text(sim_text(), kName);
};

ReloadPlan plan_for(const Running& running, const std::string& text) {
  const RigSetup candidate = load_rig_text(text, kName);
  return plan_reload(running.setup, running.nodes, candidate, load_rig_nodes_text(text, kName));
}

bool mentions(const ReloadPlan& plan, const std::string& what) {
  return plan.report().find(what) != std::string::npos;
}

TEST(ReloadPlan, UneditedFileIsNoChange) {
  const Running running;
  ASSERT_TRUE(running.setup.ok());
  const ReloadPlan plan = plan_for(running, sim_text());
  EXPECT_FALSE(plan.rejected);
  EXPECT_EQ(plan.kind(), ChangeKind::none);
  ASSERT_EQ(plan.channels.size(), 1u);
  EXPECT_EQ(plan.channels[0].kind, ChangeKind::none);
}

TEST(ReloadPlan, BrokenFileIsRejectedWithEveryErrorsLineAndTheRunningSetupKept) {
  const Running running;
  const auto* controller_before = running.setup.channels[0].controller.get();
  const std::string hash_before = running.setup.config_hash;
  // Two errors: a negative gain and an unknown key, on known lines of the edited text.
  std::string text = edited("      kd: 0.0\n", "      kd: 0.0\n      kq: 1\n");
  text.replace(text.find("kp: 0.0012 "), 11, "kp: -1 ");
  const ReloadPlan plan = plan_for(running, text);
  ASSERT_TRUE(plan.rejected);
  EXPECT_EQ(plan.kind(), ChangeKind::none);
  // Line numbers counted in the edited text, independently of the loader.
  auto line_of = [&](const std::string& needle) {
    const auto at = text.find(needle);
    return 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  };
  const std::string kp_where = kName + ":" + std::to_string(line_of("kp: -1")) + ":";
  const std::string kq_where = kName + ":" + std::to_string(line_of("kq: 1")) + ":";
  bool kp_found = false, kq_found = false;
  for (const auto& e : plan.errors) {
    kp_found = kp_found || (e.rfind(kp_where, 0) == 0 && e.find("kp") != std::string::npos);
    kq_found = kq_found || (e.rfind(kq_where, 0) == 0 && e.find("kq") != std::string::npos);
  }
  EXPECT_TRUE(kp_found) << plan.report();
  EXPECT_TRUE(kq_found) << plan.report();
  EXPECT_TRUE(mentions(plan, "running configuration is kept"));
  EXPECT_EQ(running.setup.channels[0].controller.get(), controller_before);
  EXPECT_EQ(running.setup.config_hash, hash_before);
  EXPECT_TRUE(running.setup.ok());
}

TEST(ReloadPlan, GainOnlyEditOfAPidIsALiveGainChange) {
  const Running running;
  const ReloadPlan plan = plan_for(running, edited("kp: 0.0012 ", "kp: 0.0024 "));
  ASSERT_FALSE(plan.rejected) << plan.report();
  EXPECT_EQ(plan.kind(), ChangeKind::gains) << plan.report();
  ASSERT_EQ(plan.channels.size(), 1u);
  EXPECT_EQ(plan.channels[0].kind, ChangeKind::gains);
  EXPECT_TRUE(plan.channels[0].reasons.empty());
}

TEST(ReloadPlan, SameValueWrittenDifferentlyIsNoChange) {
  const Running running;
  const ReloadPlan plan = plan_for(running, edited("kp: 0.0012 ", "kp: 1.2e-3 "));
  EXPECT_EQ(plan.kind(), ChangeKind::none) << plan.report();
}

TEST(ReloadPlan, ControllerTypeChangeNeedsSafeStateAndSaysFromWhatToWhat) {
  const Running running;
  const std::string text = edited(
      "      type: pid\n      kp: 0.0012               # V/N\n      ki: 0.03                 # "
      "V/(N s)\n      kd: 0.0\n      kff: 6.0e-5              # V/(N/s) of reference rate\n",
      "      type: fuzzy_pid\n      kp: 0.0012\n      ki: 0.03\n      kd: 0.0\n"
      "      e_scale: 0.001\n      de_scale: 0.0001\n      dkp_scale: 0.0001\n"
      "      dki_scale: 0.001\n      dkd_scale: 0\n");
  const ReloadPlan plan = plan_for(running, text);
  ASSERT_FALSE(plan.rejected) << plan.report();
  EXPECT_EQ(plan.kind(), ChangeKind::needs_safe);
  ASSERT_EQ(plan.channels.size(), 1u);
  ASSERT_EQ(plan.channels[0].reasons.size(), 1u) << plan.report();
  EXPECT_NE(plan.channels[0].reasons[0].find("controller type changed from pid to fuzzy_pid"),
            std::string::npos);
  EXPECT_TRUE(mentions(plan, "needs SAFE state"));
}

TEST(ReloadPlan, LoopPeriodChangeNeedsSafeState) {
  const Running running;
  const ReloadPlan plan = plan_for(running, edited("period_s: 0.001 ", "period_s: 0.002 "));
  ASSERT_FALSE(plan.rejected) << plan.report();
  EXPECT_EQ(plan.kind(), ChangeKind::needs_safe);
  ASSERT_EQ(plan.reasons.size(), 1u) << plan.report();
  EXPECT_NE(plan.reasons[0].find("loop.period_s changed from 0.001 s to 0.002 s"),
            std::string::npos)
      << plan.reasons[0];
  EXPECT_NE(plan.reasons[0].find("needs SAFE state"), std::string::npos);
}

TEST(ReloadPlan, HalChangeNeedsSafeState) {
  const Running running;
  const ReloadPlan plan = plan_for(running, edited("    seed: 1\n", "    seed: 2\n"));
  EXPECT_EQ(plan.kind(), ChangeKind::needs_safe);
  EXPECT_TRUE(mentions(plan, "hal changed")) << plan.report();
}

TEST(ReloadPlan, LimitChangeWithGainChangeNeedsSafeStateForTheLimit) {
  const Running running;
  std::string text = edited("kp: 0.0012 ", "kp: 0.0024 ");
  text.replace(text.find("upper: 12000"), 12, "upper: 11000");
  const ReloadPlan plan = plan_for(running, text);
  EXPECT_EQ(plan.kind(), ChangeKind::needs_safe);
  ASSERT_EQ(plan.channels.size(), 1u);
  ASSERT_EQ(plan.channels[0].reasons.size(), 1u) << plan.report();
  EXPECT_NE(plan.channels[0].reasons[0].find("limits changed"), std::string::npos);
}

TEST(ReloadPlan, RenamedChannelNeedsSafeState) {
  const Running running;
  const ReloadPlan plan = plan_for(running, edited("- name: force", "- name: load"));
  EXPECT_EQ(plan.kind(), ChangeKind::needs_safe);
  EXPECT_TRUE(mentions(plan, "channel list changed from [force] to [load]")) << plan.report();
}

TEST(ReloadPlan, GainChangeOfAControllerWithoutBumplessTakeoverNeedsSafeState) {
  const Running running;
  const std::string open_a = edited(
      "      type: pid\n      kp: 0.0012               # V/N\n      ki: 0.03                 # "
      "V/(N s)\n      kd: 0.0\n      kff: 6.0e-5              # V/(N/s) of reference rate\n",
      "      type: open_loop\n      output_limit_V: 2\n      waveform: {type: constant, value: "
      "0}\n");
  std::string open_b = open_a;
  open_b.replace(open_b.find("output_limit_V: 2"), 17, "output_limit_V: 3");
  Running running_open;
  running_open.setup = load_rig_text(open_a, kName);
  running_open.nodes = load_rig_nodes_text(open_a, kName);
  ASSERT_TRUE(running_open.setup.ok()) << running_open.setup.errors.front().str();
  const ReloadPlan plan = plan_for(running_open, open_b);
  EXPECT_EQ(plan.kind(), ChangeKind::needs_safe);
  EXPECT_TRUE(mentions(plan, "controller 'open_loop' has no bumpless gain change"))
      << plan.report();
}

TEST(ReloadApply, GainEditHandsTheNewControllerToTheLoopWhichSwapsItIn) {
  Running running;
  const std::string text = edited("kp: 0.0012 ", "kp: 0.0024 ");
  RigSetup candidate = load_rig_text(text, kName);
  const ReloadPlan plan =
      plan_reload(running.setup, running.nodes, candidate, load_rig_nodes_text(text, kName));
  const auto* fresh = candidate.channels[0].controller.get();
  std::vector<control::ControllerHandoff> handoffs(1);
  const ApplyResult applied = offer_retunes(plan, candidate, handoffs);
  ASSERT_TRUE(applied.ok) << applied.message;
  EXPECT_EQ(applied.offered, 1u);
  EXPECT_EQ(candidate.channels[0].controller, nullptr);
  // What the loop does at the top of its next cycle.
  const auto* old = running.setup.channels[0].controller.get();
  ASSERT_TRUE(handoffs[0].take(running.setup.channels[0].controller, 0.5, ChannelSample{},
                               ChannelReference{}));
  EXPECT_EQ(running.setup.channels[0].controller.get(), fresh);
  EXPECT_EQ(handoffs[0].collect().get(), old);
}

TEST(ReloadApply, NeedsSafePlanOffersNothing) {
  const Running running;
  const std::string text = edited("period_s: 0.001 ", "period_s: 0.002 ");
  RigSetup candidate = load_rig_text(text, kName);
  const ReloadPlan plan =
      plan_reload(running.setup, running.nodes, candidate, load_rig_nodes_text(text, kName));
  std::vector<control::ControllerHandoff> handoffs(1);
  const ApplyResult applied = offer_retunes(plan, candidate, handoffs);
  EXPECT_FALSE(applied.ok);
  EXPECT_EQ(applied.offered, 0u);
  EXPECT_FALSE(handoffs[0].pending());
  EXPECT_NE(applied.message.find("needs SAFE state"), std::string::npos) << applied.message;
}

}  // namespace
}  // namespace rig::app
