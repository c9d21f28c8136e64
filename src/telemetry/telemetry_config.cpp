#include "telemetry/telemetry_config.hpp"

#include <algorithm>

#include "telemetry/mat_file.hpp"

namespace rig::telemetry {

TelemetryConfig read_telemetry_config(config::Reader& r) {
  const TelemetryConfig defaults;
  TelemetryConfig c;
  // At least 2 slots so that one record can be in flight while the writer copies another.
  c.ring_records = static_cast<std::size_t>(r.integer(
      "ring_records", 2, std::int64_t{1} << 24, static_cast<std::int64_t>(defaults.ring_records)));
  c.decimation = static_cast<std::size_t>(
      r.integer("decimation", 1, 1'000'000, static_cast<std::int64_t>(defaults.decimation)));
  const auto formats = r.texts("format", 1, 2, std::vector<std::string>{"csv"});
  for (const auto& f : formats) {
    if (f != "csv" && f != "mat") {
      r.error("format", "unknown format '" + f + "' (expected csv or mat)");
    }
  }
  const auto has = [&](const char* f) {
    return std::find(formats.begin(), formats.end(), f) != formats.end();
  };
  c.mat = has("mat");
  if (!has("csv")) {
    r.error("format", "must include csv: the MAT file is made from telemetry.csv after the run");
  }
  if (c.mat && !mat_supported()) {
    r.error("format", "mat: this rigd build lacks libmatio (install libmatio-dev and rebuild)");
  }
  r.done();
  return c;
}

}  // namespace rig::telemetry
