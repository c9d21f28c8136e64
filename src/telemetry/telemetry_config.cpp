#include "telemetry/telemetry_config.hpp"

namespace rig::telemetry {

TelemetryConfig read_telemetry_config(config::Reader& r) {
  const TelemetryConfig defaults;
  TelemetryConfig c;
  // At least 2 slots so that one record can be in flight while the writer copies another.
  c.ring_records = static_cast<std::size_t>(r.integer(
      "ring_records", 2, std::int64_t{1} << 24, static_cast<std::int64_t>(defaults.ring_records)));
  c.decimation = static_cast<std::size_t>(
      r.integer("decimation", 1, 1'000'000, static_cast<std::int64_t>(defaults.decimation)));
  r.done();
  return c;
}

}  // namespace rig::telemetry
