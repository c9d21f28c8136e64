#pragma once
// Reading columns back from a run's telemetry.csv (non-RT, after the run): for post-run analyses
// such as step-response figures.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rig::app {

// The named columns, in the order asked, or nullopt when the file or a column is missing.
std::optional<std::vector<std::vector<double>>> read_telemetry_columns(
    const std::filesystem::path& csv, const std::vector<std::string>& names);

}  // namespace rig::app
