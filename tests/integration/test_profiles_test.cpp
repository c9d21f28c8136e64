// `tests:` of a rig file (app/test_profiles): profiles are built at load time with their
// trajectories, and every mistake in one is an error naming file:line:column and the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "app/rig_setup.hpp"

namespace rig::app {
namespace {

const std::string kName = RIG_SOURCE_DIR "/config/sim.yaml";  // its plant path resolves

// config/sim.yaml (which has no `tests:`) with `tests` (YAML text, "" for none) added.
std::string sim_with_tests(const std::string& tests) {
  std::ifstream in(kName);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string yaml = ss.str();
  const auto hal = yaml.find("\nhal:\n");
  EXPECT_NE(hal, std::string::npos);
  yaml.insert(hal + 1, tests);
  return yaml;
}

// "file:line:column" of the first `token` after `after` in `text` (1-based, as errors print).
std::string where(const std::string& text, const std::string& after, const std::string& token) {
  const auto at = text.find(token, text.find(after));
  const auto line_start = text.rfind('\n', at) + 1;
  const auto line = std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  return kName + ":" + std::to_string(line + 1) + ":" + std::to_string(at - line_start + 1);
}

std::string all_errors(const RigSetup& s) {
  std::string all;
  for (const auto& e : s.errors) all += e.str() + "\n";
  return all;
}

// The error at `key`, or a failure listing them all.
const config::Error* error_at(const RigSetup& s, const std::string& key) {
  for (const auto& e : s.errors) {
    if (e.key == key) return &e;
  }
  ADD_FAILURE() << "no error at " << key << "; errors:\n" << all_errors(s);
  return nullptr;
}

TEST(TestProfiles, TheServicesShippedRigFileHasValidProfiles) {
  const RigSetup s = load_rig(RIG_SOURCE_DIR "/config/rigd.yaml", {});
  ASSERT_TRUE(s.ok()) << all_errors(s);
  ASSERT_TRUE(s.plan.tests);
  EXPECT_GE(s.plan.tests->size(), 1u);
}

TEST(TestProfiles, ProfilesAreBuiltWithTheirTrajectoriesAndDurations) {
  const std::string text = sim_with_tests(R"(tests:
  - name: sine_700N
    duration_s: 12.5
    channels:
      - name: force
        reference: {type: sine, amplitude: 700, frequency_Hz: 3}
        far_end: {type: constant, value: 0.002}
  - name: open_ended
    channels:
      - name: force
        far_end: {type: constant, value: -0.001}
)");
  const RigSetup s = load_rig_text(text, kName);
  ASSERT_TRUE(s.ok()) << all_errors(s);
  ASSERT_TRUE(s.plan.tests);
  ASSERT_EQ(s.plan.tests->size(), 2u);
  const rt::TestProfile& sine = (*s.plan.tests)[0];
  EXPECT_EQ(sine.name, "sine_700N");
  EXPECT_DOUBLE_EQ(sine.duration_s, 12.5);
  ASSERT_NE(sine.reference[0], nullptr);
  for (const double t : {0.0, 0.01, 0.13, 1.7}) {
    EXPECT_NEAR(sine.reference[0]->at(t).value, 700.0 * std::sin(2.0 * std::numbers::pi * 3.0 * t),
                1e-9)
        << t;
  }
  ASSERT_NE(sine.far_end[0], nullptr);
  EXPECT_DOUBLE_EQ(sine.far_end[0]->at(3.0).value, 0.002);
  const rt::TestProfile& open = (*s.plan.tests)[1];
  EXPECT_TRUE(std::isinf(open.duration_s)) << "no duration_s: runs until stopped";
  EXPECT_EQ(open.reference[0], nullptr) << "no reference: the channel's own";
  ASSERT_NE(open.far_end[0], nullptr);
}

TEST(TestProfiles, NoTestsSectionMeansNoProfiles) {
  const RigSetup s = load_rig_text(sim_with_tests(""), kName);
  ASSERT_TRUE(s.ok()) << all_errors(s);
  EXPECT_TRUE(!s.plan.tests || s.plan.tests->empty());
}

TEST(TestProfiles, UnknownChannelIsAnErrorAtItsNameListingTheChannels) {
  const std::string text = sim_with_tests(R"(tests:
  - name: t1
    channels:
      - name: forse
        reference: {type: constant, value: 1}
)");
  const RigSetup s = load_rig_text(text, kName);
  const auto* e = error_at(s, "tests[0].channels[0].name");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->where, where(text, "tests:", "forse"));
  EXPECT_NE(e->message.find("forse"), std::string::npos) << e->message;
  EXPECT_NE(e->message.find("channels: force"), std::string::npos) << e->message;
}

TEST(TestProfiles, BadReferenceIsAnErrorInsideTheProfileWithItsLocation) {
  const std::string text = sim_with_tests(R"(tests:
  - name: t1
    channels:
      - name: force
        reference: {type: sine, amplitude: 1, frequency_Hz: -2, phse_rad: 0}
)");
  const RigSetup s = load_rig_text(text, kName);
  const auto* range = error_at(s, "tests[0].channels[0].reference.frequency_Hz");
  ASSERT_NE(range, nullptr);
  EXPECT_EQ(range->where, where(text, "tests:", "-2"));
  const auto* typo = error_at(s, "tests[0].channels[0].reference.phse_rad");
  ASSERT_NE(typo, nullptr) << "the reference's own done() reports unknown keys";
}

TEST(TestProfiles, UnknownKeysOfAProfileOrItsChannelAreErrors) {
  const std::string text = sim_with_tests(R"(tests:
  - name: t1
    duraton_s: 3
    channels:
      - name: force
        referense: {type: constant, value: 1}
        reference: {type: constant, value: 1}
)");
  const RigSetup s = load_rig_text(text, kName);
  EXPECT_NE(error_at(s, "tests[0].duraton_s"), nullptr);
  EXPECT_NE(error_at(s, "tests[0].channels[0].referense"), nullptr);
}

TEST(TestProfiles, RepeatedReservedOrEmptyDefinitionsAreErrors) {
  const std::string text = sim_with_tests(R"(tests:
  - name: twice
    channels:
      - {name: force, reference: {type: constant, value: 1}}
      - {name: force, reference: {type: constant, value: 2}}
  - name: twice
    duration_s: 0
    channels:
      - {name: force}
  - name: default
    channels: []
)");
  const RigSetup s = load_rig_text(text, kName);
  const auto* dup_channel = error_at(s, "tests[0].channels[1].name");
  ASSERT_NE(dup_channel, nullptr);
  EXPECT_NE(dup_channel->message.find("named twice"), std::string::npos) << dup_channel->message;
  const auto* dup_test = error_at(s, "tests[1].name");
  ASSERT_NE(dup_test, nullptr);
  EXPECT_NE(dup_test->message.find("duplicate"), std::string::npos) << dup_test->message;
  EXPECT_NE(error_at(s, "tests[1].duration_s"), nullptr) << "a duration must be positive";
  EXPECT_NE(error_at(s, "tests[1].channels[0].reference"), nullptr)
      << "neither reference nor far_end";
  const auto* reserved = error_at(s, "tests[2].name");
  ASSERT_NE(reserved, nullptr);
  EXPECT_NE(reserved->message.find("reserved"), std::string::npos) << reserved->message;
  EXPECT_NE(error_at(s, "tests[2].channels"), nullptr) << "a profile names at least one channel";
}

}  // namespace
}  // namespace rig::app
