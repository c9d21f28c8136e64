// The strict YAML reader: every class of bad input is reported with file:line:column and the key
// path, all at once, and overrides are validated like the file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rig/config.hpp"

namespace rig::config {
namespace {

using ::testing::HasSubstr;

struct Gains {
  double kp = 0.0;
  std::int64_t n = 0;
  bool enabled = false;
  std::string mode;
};

enum class Mode { a, b };

// Reads a small schema: {gains: {kp: >0, n: 1..10, enabled: bool}, mode: a|b, list: [numbers]}
Gains read(Reader& root) {
  Gains g;
  auto gains = root.child("gains");
  g.kp = gains.number("kp", Range::positive());
  g.n = gains.integer("n", 1, 10, 3);
  g.enabled = gains.boolean("enabled", false);
  gains.done();
  (void)root.choice<Mode>("mode", {{"a", Mode::a}, {"b", Mode::b}}, Mode::a);
  (void)root.numbers("list", Range::non_negative(), 0, 3, std::vector<double>{});
  root.done();
  return g;
}

std::vector<Error> errors_of(const std::string& text, std::vector<std::string> sets = {}) {
  auto doc = load_text(text, "rig.yaml", sets);
  if (doc.root) read(*doc.root);
  return doc.context->errors;
}

TEST(ConfigReader, AcceptsAValidDocumentWithoutErrors) {
  auto doc = load_text("gains: {kp: 2.5, n: 4, enabled: true}\nmode: b\n", "rig.yaml", {});
  ASSERT_TRUE(doc.root);
  const Gains g = read(*doc.root);
  EXPECT_TRUE(doc.context->errors.empty()) << report(*doc.context);
  EXPECT_DOUBLE_EQ(g.kp, 2.5);
  EXPECT_EQ(g.n, 4);
  EXPECT_TRUE(g.enabled);
}

TEST(ConfigReader, UnknownKeyNamesItsLineColumnAndPath) {
  const auto e = errors_of("gains:\n  kp: 1\n  kpp: 2\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].where, "rig.yaml:3:3");
  EXPECT_EQ(e[0].key, "gains.kpp");
  EXPECT_THAT(e[0].message, HasSubstr("unknown key"));
}

TEST(ConfigReader, WrongTypeNamesTheValuePosition) {
  const auto e = errors_of("gains:\n  kp: fast\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].where, "rig.yaml:2:7");
  EXPECT_EQ(e[0].key, "gains.kp");
  EXPECT_THAT(e[0].message, HasSubstr("expected a number"));
}

TEST(ConfigReader, MissingRequiredKeyPointsAtItsParentMap) {
  const auto e = errors_of("mode: a\ngains:\n  n: 2\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "gains.kp");
  EXPECT_EQ(e[0].where, "rig.yaml:3:3");  // the map under gains starts here
  EXPECT_THAT(e[0].message, HasSubstr("missing"));
}

TEST(ConfigReader, OutOfRangeValueSaysTheRangeAndTheValue) {
  const auto e = errors_of("gains: {kp: -1, n: 11}\n");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].key, "gains.kp");
  EXPECT_THAT(e[0].message, HasSubstr("> 0"));
  EXPECT_THAT(e[0].message, HasSubstr("-1"));
  EXPECT_EQ(e[1].key, "gains.n");
  EXPECT_THAT(e[1].message, HasSubstr("[1, 10]"));
}

TEST(ConfigReader, BadChoiceListsTheAllowedNames) {
  const auto e = errors_of("gains: {kp: 1}\nmode: c\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].where, "rig.yaml:2:7");
  EXPECT_THAT(e[0].message, HasSubstr("{a, b}"));
}

TEST(ConfigReader, ReportsEveryErrorOfTheFileAtOnce) {
  const auto e =
      errors_of("gains: {kp: 0, n: x, enabled: maybe, extra: 1}\nmode: z\nlist: [1, -2]\n");
  EXPECT_EQ(e.size(), 6u);
}

TEST(ConfigReader, ListElementErrorsCarryTheIndex) {
  const auto e = errors_of("gains: {kp: 1}\nlist: [1, -2, 3]\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "list[1]");
  EXPECT_EQ(e[0].where, "rig.yaml:2:11");
}

TEST(ConfigReader, SyntaxErrorNamesLineAndColumn) {
  auto doc = load_text("gains: {kp: 1\nmode: a\n", "rig.yaml", {});
  EXPECT_FALSE(doc.root);
  ASSERT_EQ(doc.context->errors.size(), 1u);
  EXPECT_THAT(doc.context->errors[0].where, HasSubstr("rig.yaml:"));
  EXPECT_THAT(doc.context->errors[0].message, HasSubstr("syntax"));
}

TEST(ConfigReader, OverrideReplacesTheFileValue) {
  auto doc = load_text("gains: {kp: 1}\n", "rig.yaml", {"gains.kp=4.5", "gains.n=7"});
  ASSERT_TRUE(doc.root);
  const Gains g = read(*doc.root);
  EXPECT_TRUE(doc.context->errors.empty()) << report(*doc.context);
  EXPECT_DOUBLE_EQ(g.kp, 4.5);
  EXPECT_EQ(g.n, 7);
}

TEST(ConfigReader, BadOverrideIsValidatedAndNamedAsTheOverride) {
  const auto e = errors_of("gains: {kp: 1}\n", {"gains.kp=-3"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].where, "--set gains.kp=-3");
  EXPECT_EQ(e[0].key, "gains.kp");
}

TEST(ConfigReader, OverrideOfAnUnknownKeyIsAnUnknownKey) {
  const auto e = errors_of("gains: {kp: 1}\n", {"gains.kq=3"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "gains.kq");
  EXPECT_THAT(e[0].message, HasSubstr("unknown key"));
}

TEST(ConfigReader, OverrideAddressesListElementsByIndex) {
  auto doc = load_text("items:\n  - {kp: 1}\n  - {kp: 2}\n", "rig.yaml",
                       {"items[1].kp=9", "items.0.kp=8"});
  ASSERT_TRUE(doc.root);
  auto items = doc.root->list("items", 1, 4);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_DOUBLE_EQ(items[0].number("kp", Range::any()), 8.0);
  EXPECT_DOUBLE_EQ(items[1].number("kp", Range::any()), 9.0);
  EXPECT_EQ(items[1].path(), "items[1]");
}

TEST(ConfigReader, OverrideWithoutEqualsSignIsAnError) {
  const auto e = errors_of("gains: {kp: 1}\n", {"gains.kp"});
  ASSERT_FALSE(e.empty());
  EXPECT_THAT(e[0].message, HasSubstr("key.path=value"));
}

TEST(ConfigReader, IncludedFileErrorsNameTheIncludedFile) {
  register_embedded_file("<embedded>/plant.yaml", "mass_kg: -5\n");
  auto doc = load_text("plant: plant.yaml\n", "<embedded>/rig.yaml", {});
  ASSERT_TRUE(doc.root);
  auto plant = doc.root->child_or_file("plant");
  (void)plant.number("mass_kg", Range::positive());
  plant.done();
  doc.root->done();
  ASSERT_EQ(doc.context->errors.size(), 1u);
  EXPECT_EQ(doc.context->errors[0].where, "<embedded>/plant.yaml:1:10");
  EXPECT_EQ(doc.context->errors[0].key, "plant.mass_kg");
}

TEST(ConfigRange, OpenAndClosedBoundsAndNonFinite) {
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_TRUE(Range::non_negative().contains(0.0));
  EXPECT_TRUE(Range::closed(1, 2).contains(2.0));
  EXPECT_FALSE(Range::open_closed(1, 2).contains(1.0));
  EXPECT_FALSE(Range::any().contains(std::numeric_limits<double>::quiet_NaN()));
}

}  // namespace
}  // namespace rig::config

namespace rig::config {
namespace {

TEST(ConfigReader, MissingMapIsOneErrorNotOnePerKeyInside) {
  auto doc = load_text("other: 1\n", "rig.yaml", {});
  ASSERT_TRUE(doc.root);
  auto gains = doc.root->child("gains");
  (void)gains.number("kp", Range::positive());
  (void)gains.number("ki", Range::positive());
  gains.error("kp", "cross-field check on defaults");
  gains.done();
  (void)doc.root->integer("other", 0, 5);
  doc.root->done();
  ASSERT_EQ(doc.context->errors.size(), 1u) << report(*doc.context);
  EXPECT_EQ(doc.context->errors[0].key, "gains");
}

}  // namespace
}  // namespace rig::config

namespace rig::config {
namespace {

TEST(ConfigReader, NodeOverrideErrorsPointIntoTheFileTheSubtreeCameFrom) {
  const YAML::Node scenario = YAML::Load("variants:\n  - gains:\n      kp: -2\n      kx: 1\n");
  const YAML::Node gains = scenario["variants"][0]["gains"];
  auto doc = load_text("gains: {kp: 1}\nmode: a\n", "rig.yaml", {});
  // load_text has no node overrides; go through a file so that load() applies one.
  const auto file = std::filesystem::temp_directory_path() / "rigd_node_override.yaml";
  std::ofstream(file) << "gains: {kp: 1}\nmode: a\n";
  doc = load(file.string(), {}, {{"gains", gains, "scenario.yaml"}});
  ASSERT_TRUE(doc.root);
  (void)read(*doc.root);
  ASSERT_EQ(doc.context->errors.size(), 2u) << report(*doc.context);
  EXPECT_EQ(doc.context->errors[0].where, "scenario.yaml:3:11");
  EXPECT_EQ(doc.context->errors[0].key, "gains.kp");
  EXPECT_EQ(doc.context->errors[1].where, "scenario.yaml:4:7");
  EXPECT_EQ(doc.context->errors[1].key, "gains.kx");
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace rig::config

namespace rig::config {
namespace {

TEST(ConfigReader, OverrideReachesIntoAnIncludedFile) {
  register_embedded_file("<embedded>/valve.yaml", "bandwidth_Hz: 120\nrated_V: 10\n");
  auto doc = load_text("valve: valve.yaml\n", "<embedded>/rig.yaml", {"valve.bandwidth_Hz=40"});
  ASSERT_TRUE(doc.root);
  auto valve = doc.root->child_or_file("valve");
  EXPECT_DOUBLE_EQ(valve.number("bandwidth_Hz", Range::positive()), 40.0);
  EXPECT_DOUBLE_EQ(valve.number("rated_V", Range::positive()), 10.0);
  valve.done();
  doc.root->done();
  report_unapplied_overrides(*doc.context);
  EXPECT_TRUE(doc.context->errors.empty()) << report(*doc.context);
}

TEST(ConfigReader, OverrideBelowAPlainValueIsAnError) {
  auto doc = load_text("clock: virtual\n", "rig.yaml", {"clock.x=1"});
  ASSERT_TRUE(doc.root);
  (void)doc.root->text("clock");
  doc.root->done();
  report_unapplied_overrides(*doc.context);
  ASSERT_EQ(doc.context->errors.size(), 1u);
  EXPECT_EQ(doc.context->errors[0].where, "--set clock.x=1");
}

}  // namespace
}  // namespace rig::config
