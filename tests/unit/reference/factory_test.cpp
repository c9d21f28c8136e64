// YAML errors of reference::make: every one names file:line:column and the key path.

#include <gtest/gtest.h>

#include "reference_test_support.hpp"

namespace rig::reference {
namespace {

using test::from_yaml;

TEST(ReferenceFactory, UnknownTypeIsReportedAtItsValueAndGivesAZeroPlaceholder) {
  auto b = from_yaml("ref:\n  type: sinus\n  amplitude: 3\n");
  ASSERT_EQ(b.context->errors.size(), 1u) << b.errors();
  const auto& e = b.context->errors[0];
  EXPECT_EQ(e.where, "test.yaml:2:9");
  EXPECT_EQ(e.key, "ref.type");
  EXPECT_NE(e.message.find("constant, sine, tanh_step, chirp, multisine, ramps, csv"),
            std::string::npos);
  ASSERT_NE(b.trajectory, nullptr);
  EXPECT_EQ(b.trajectory->at(1.0).value, 0.0);
}

TEST(ReferenceFactory, MissingTypeIsAnError) {
  auto b = from_yaml("ref:\n  value: 3\n");
  ASSERT_EQ(b.context->errors.size(), 1u) << b.errors();
  EXPECT_EQ(b.context->errors[0].key, "ref.type");
  EXPECT_EQ(b.context->errors[0].message, "required key is missing");
}

TEST(ReferenceFactory, MissingKeyOutOfRangeValueAndUnknownKeyAreAllReported) {
  auto b = from_yaml("ref:\n  type: sine\n  frequency_Hz: -2\n  ofset: 1\n  soft_start: maybe\n");
  ASSERT_EQ(b.context->errors.size(), 4u) << b.errors();
  EXPECT_EQ(b.context->errors[0].key, "ref.amplitude");
  EXPECT_EQ(b.context->errors[0].message, "required key is missing");
  EXPECT_EQ(b.context->errors[1].where, "test.yaml:3:17");
  EXPECT_EQ(b.context->errors[1].key, "ref.frequency_Hz");
  EXPECT_EQ(b.context->errors[2].where, "test.yaml:5:15");
  EXPECT_EQ(b.context->errors[2].key, "ref.soft_start");
  EXPECT_EQ(b.context->errors[3].where, "test.yaml:4:3");
  EXPECT_EQ(b.context->errors[3].key, "ref.ofset");
  EXPECT_TRUE(std::isfinite(b.trajectory->at(0.3).value));
}

TEST(ReferenceFactory, ComponentErrorsNameTheListIndex) {
  auto b = from_yaml(
      "ref:\n  type: multisine\n  components:\n    - {amplitude: 1, frequency_Hz: 1}\n"
      "    - {amplitude: 1, frequency_Hz: 0, phase: 1}\n");
  ASSERT_EQ(b.context->errors.size(), 2u) << b.errors();
  EXPECT_EQ(b.context->errors[0].key, "ref.components[1].frequency_Hz");
  EXPECT_EQ(b.context->errors[0].where, "test.yaml:5:36");
  EXPECT_EQ(b.context->errors[1].key, "ref.components[1].phase");
}

TEST(ReferenceFactory, ChirpRejectsAnUnknownSweepAndTanhStepAnEndBeforeItsStart) {
  auto chirp = from_yaml(
      "ref: {type: chirp, amplitude: 1, f0_Hz: 1, f1_Hz: 2, duration_s: 3, sweep: cubic}\n");
  ASSERT_EQ(chirp.context->errors.size(), 1u) << chirp.errors();
  EXPECT_EQ(chirp.context->errors[0].key, "ref.sweep");
  auto step = from_yaml("ref: {type: tanh_step, amplitude: 1, tau_s: 0.1, start_s: 2, end_s: 1}\n");
  ASSERT_EQ(step.context->errors.size(), 1u) << step.errors();
  EXPECT_EQ(step.context->errors[0].key, "ref.end_s");
}

TEST(ReferenceFactory, SetOverridesReachTheGenerator) {
  auto doc = config::load_text("ref: {type: sine, amplitude: 1, frequency_Hz: 1}\n", "t.yaml",
                               {"ref.amplitude=4"});
  auto r = doc.root->child("ref");
  auto f = make(r);
  ASSERT_TRUE(doc.context->errors.empty()) << config::report(*doc.context);
  EXPECT_NEAR(f->at(0.25).value, 4.0, 1e-12);
}

}  // namespace
}  // namespace rig::reference
