#pragma once
// The YAML header block at the top of every telemetry file.
//
// Written as comment lines "# <yaml>" before the CSV header row, so CSV readers that skip '#'
// lines read the data unchanged and `sed -n 's/^# //p' telemetry.csv` (or dropping the first two
// characters of each leading '#' line) is one YAML document:
//
//   rigd:
//     version: 0.1.0
//     config: config/sim.yaml
//     config_sha256: 9f86d0...        <- telemetry/config_hash.hpp says what is hashed
//     rig: "paper 000 valve rig"
//     backend: sim
//     start_utc: 2025-01-31T12:00:00.123Z   <- when the file was opened (ISO 8601, UTC)
//     period_s: 0.001                 <- loop period; a row every period_s * decimation
//     decimation: 1
//     formats: [csv, mat]
//     channels:
//       - {name: force, controlled: force, actuator: valve, controller: pid}
//     columns:
//       - {name: t_s, unit: s}
//       - {name: force.reference_N, unit: N}
//       ...
//
// A column's unit comes from its name's suffix (rigd's naming rule: _N, _m, _mps, _Pa, _V,
// _radps, _s, _us, ...); "1" marks counts, codes and bit masks; "" a controller internal whose
// name carries no unit. The MAT file (telemetry/mat_file.hpp) stores the same text as `header`.

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

#include "telemetry/columns.hpp"

namespace rig::telemetry {

struct HeaderChannel {
  std::string name;
  std::string controlled;  // force | position
  std::string actuator;    // valve | drive
  std::string controller;  // the controller's YAML type
};

struct HeaderInfo {
  std::string config;  // the rig file's path, or "<embedded>/sim.yaml"
  std::string config_sha256;
  std::string rig;  // the file's `rig:` description
  std::string backend;
  std::chrono::system_clock::time_point start;
  double period_s = 0.001;
  std::size_t decimation = 1;
  std::vector<std::string> formats;
  std::vector<HeaderChannel> channels;
};

// rigd's version (CMake's project version).
[[nodiscard]] const char* rigd_version() noexcept;
// "2025-01-31T12:00:00.123Z".
[[nodiscard]] std::string utc_iso8601(std::chrono::system_clock::time_point t);
// The unit of a telemetry column, from its name (see above).
[[nodiscard]] std::string column_unit(std::string_view column);
// The header as YAML text, one line per element, without the "# " prefix (Writer::start adds it).
[[nodiscard]] std::vector<std::string> header_lines(const HeaderInfo& info, const Columns& columns);
// The lines joined with '\n' (and a final '\n'): the YAML document itself.
[[nodiscard]] std::string join_lines(const std::vector<std::string>& lines);

}  // namespace rig::telemetry
