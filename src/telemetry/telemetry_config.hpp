#pragma once
// YAML of the telemetry writer:
//   telemetry:
//     ring_records: 65536   # ring slots between the RT loop and the writer thread (rounded up to
//                           # a power of two; ~1 kB each, so 65536 = 64 MiB = 65 s at 1 kHz)
//     decimation: 1         # write every n-th cycle (1 = every cycle)
//     format: [csv]         # files of the run: csv (always; telemetry.csv), mat (telemetry.mat,
//                           # MAT v5 made from the CSV after the run; needs a build with
//                           # libmatio, telemetry/mat_file.hpp)

#include <cstddef>

#include "rig/config.hpp"

namespace rig::telemetry {

struct TelemetryConfig {
  std::size_t ring_records = 65536;
  std::size_t decimation = 1;
  bool mat = false;  // format lists mat
};

// Non-RT. `r` is the telemetry map; calls r.done().
TelemetryConfig read_telemetry_config(config::Reader& r);

}  // namespace rig::telemetry
