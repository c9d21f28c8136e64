// hal.composite read through app::make_backend: the parts are read by the code that reads
// `hal`, and a misconfigured part is reported at its key with file:line:column.
#include <gtest/gtest.h>

#include "app/backends.hpp"
#include "composite/composite_backend.hpp"

namespace rig::app {
namespace {

struct Loaded {
  std::unique_ptr<hal::Backend> backend;
  std::vector<config::Error> errors;
};

Loaded load(const std::string& yaml, std::size_t channels = 2) {
  auto doc = config::load_text(yaml, "test.yaml", {});
  Loaded l;
  auto hal = doc.root->child("hal");
  l.backend = make_backend(hal, channels, 1.0e-3);
  doc.root->done();
  l.errors = doc.context->errors;
  return l;
}

std::string joined(const std::vector<config::Error>& errors) {
  std::string s;
  for (const auto& e : errors) s += e.str() + "\n";
  return s;
}

// The load reported exactly one error: at `key`, on `line` of test.yaml, its message holding
// `text` ("" = any message).
void expect_one_error(const Loaded& l, const std::string& key, int line,
                      const std::string& text = {}) {
  ASSERT_EQ(l.errors.size(), 1U) << joined(l.errors);
  EXPECT_EQ(l.errors[0].key, key);
  const std::string where = "test.yaml:" + std::to_string(line) + ":";
  EXPECT_EQ(l.errors[0].where.rfind(where, 0), 0U) << l.errors[0].where;
  EXPECT_NE(l.errors[0].message.find(text), std::string::npos) << l.errors[0].message;
}

// Lines: the part under test always starts on line 9.
constexpr const char* kHead = R"(hal:
  backend: composite
  composite:
    parts:
      - backend: socketcan
        socketcan:
          interface: vcan9
          drives: [{node: 1, channel: 0}]
)";

TEST(CompositeConfig, PartsAreBuiltByTheirOwnBackendsAndNamedByTheirKey) {
  const auto l = load(std::string(kHead) + R"(      - backend: daq
        daq:
          devices: [{name: dac, driver: comedi, file: /dev/comedi9}]
          channels:
            - {}
            - valve: {device: dac, channel: 0, range_V: [-10, 10]}
)");
  ASSERT_TRUE(l.errors.empty()) << joined(l.errors);
  ASSERT_NE(l.backend, nullptr);
  EXPECT_EQ(l.backend->name(), "composite");
  const auto& c = dynamic_cast<const composite::CompositeBackend&>(*l.backend);
  ASSERT_EQ(c.parts(), 2U);
  EXPECT_EQ(c.part(0).name, "hal.composite.parts[0] (socketcan)");
  EXPECT_EQ(c.part(0).backend->name(), "socketcan");
  EXPECT_EQ(c.part(1).name, "hal.composite.parts[1] (daq)");
  EXPECT_EQ(c.part(1).backend->name(), "daq");
}

TEST(CompositeConfig, ACompositePartIsRefusedAtItsBackendKey) {
  const auto l = load(std::string(kHead) + R"(      - backend: composite
        composite: {parts: [{backend: socketcan}]}
)");
  EXPECT_EQ(l.backend, nullptr);
  expect_one_error(l, "hal.composite.parts[1].backend", 9, "cannot itself be composite");
}

TEST(CompositeConfig, AnUnknownPartBackendIsReportedAtItsKey) {
  const auto l = load(std::string(kHead) + R"(      - backend: simulated
)");
  EXPECT_EQ(l.backend, nullptr);
  expect_one_error(l, "hal.composite.parts[1].backend", 9, "'simulated'");
}

TEST(CompositeConfig, AnErrorInsideAPartPointsIntoThatPart) {
  const auto l = load(std::string(kHead) + R"(      - backend: daq
        daq:
          devices: [{name: dac, driver: comedi, file: /dev/comedi9}]
          channels:
            - {}
            - valve: {device: dac, channel: 0, range_V: [-10, 10]}
          bogus_key: 1
)");
  expect_one_error(l, "hal.composite.parts[1].daq.bogus_key", 15);
}

TEST(CompositeConfig, AnEmptyPartListIsAnError) {
  const auto l = load("hal:\n  backend: composite\n  composite: {parts: []}\n");
  EXPECT_EQ(l.backend, nullptr);
  ASSERT_EQ(l.errors.size(), 1U) << joined(l.errors);
  EXPECT_EQ(l.errors[0].key, "hal.composite.parts");
}

}  // namespace
}  // namespace rig::app
