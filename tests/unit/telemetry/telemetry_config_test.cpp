#include "telemetry/telemetry_config.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rig::telemetry {
namespace {

struct Parsed {
  TelemetryConfig cfg;
  std::string errors;
};
Parsed parse(const std::string& yaml) {
  auto doc = config::load_text(yaml, "test.yaml", {});
  EXPECT_TRUE(doc.root.has_value());
  auto t = doc.root->child("telemetry");
  Parsed p{read_telemetry_config(t), ""};
  doc.root->done();
  p.errors = config::report(*doc.context);
  return p;
}

TEST(TelemetryConfig, DefaultsToA65536RecordRingWithoutDecimation) {
  const auto p = parse("telemetry: {}\n");
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(p.cfg.ring_records, 65536u);
  EXPECT_EQ(p.cfg.decimation, 1u);
}

TEST(TelemetryConfig, ReadsRingSizeAndDecimation) {
  const auto p = parse("telemetry: {ring_records: 4096, decimation: 4}\n");
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(p.cfg.ring_records, 4096u);
  EXPECT_EQ(p.cfg.decimation, 4u);
}

TEST(TelemetryConfig, RejectsZeroDecimationTinyRingsAndUnknownKeys) {
  EXPECT_NE(parse("telemetry: {decimation: 0}\n").errors.find("telemetry.decimation"),
            std::string::npos);
  EXPECT_NE(parse("telemetry: {ring_records: 1}\n").errors.find("telemetry.ring_records"),
            std::string::npos);
  EXPECT_NE(parse("telemetry: {ring_size: 10}\n").errors.find("ring_size"), std::string::npos);
}

}  // namespace
}  // namespace rig::telemetry
