#include "telemetry/telemetry_config.hpp"

#include <gtest/gtest.h>

#include <string>

#include "support/read_section.hpp"

namespace rig::telemetry {
namespace {

auto parse(const std::string& yaml) {
  return testing::read_section(yaml, "telemetry",
                               [](config::Reader& r) { return read_telemetry_config(r); });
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
