#pragma once
// telemetry.mat: a run's telemetry as a MATLAB MAT file (version 5, MAT_FT_MAT5: MATLAB's
// `load`, Octave and scipy.io.loadmat read it), through libmatio.
//
// Made after the run from telemetry.csv, not from the ring: the CSV holds every written record
// exactly (shortest round-trip numbers), so the MAT file is the same data by construction and
// the writer thread keeps one job. MAT v5 cannot append to a variable (matio writes a v5
// variable whole), so the conversion streams: one pass over the CSV writes the rows
// column-major into a scratch file next to the MAT file (unlinked while open; it needs the
// disk space of the table, rows * columns * 8 bytes), then each column is read back and written
// as its variable in turn. Peak memory is one column, rows * 8 bytes (1 h at 1 kHz: 29 MB),
// plus a 4 MiB row chunk, whatever the column count (measured peak RSS for 3.6 M rows x 60
// columns: 1.70 GB holding the table, 42 MB streaming; the files equal byte for byte).
//
// Contents: one rows x 1 double column vector per CSV column, named by mat_names() (the column
// name made a MATLAB identifier: every character outside [A-Za-z0-9_] becomes '_', "force.
// reference_N" -> force_reference_N; a name not starting with a letter gets an 'x' in front; at
// most 63 characters; a repeated name gets _2, _3, ...), and `header`, a 1 x n char array with
// the header YAML (telemetry/header.hpp) without its "# " prefixes. Non-RT.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "rig/status.hpp"

namespace rig::telemetry {

// False when this rigd was built without libmatio.
[[nodiscard]] bool mat_supported() noexcept;

// The MATLAB variable names of CSV columns, in order (see above).
[[nodiscard]] std::vector<std::string> mat_names(const std::vector<std::string>& columns);

// Converts a telemetry CSV (header comment block, header row, rows) into a MAT file.
SetupResult write_mat_from_csv(const std::filesystem::path& csv, const std::filesystem::path& mat);

}  // namespace rig::telemetry
