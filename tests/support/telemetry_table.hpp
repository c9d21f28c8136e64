#pragma once
// A telemetry CSV as the tests read it: the header block's config_sha256, the column names and
// every row as numbers.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace rig::testing {

struct TelemetryTable {
  std::string config_sha256;  // from the "# " YAML header ("" when absent)
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;

  [[nodiscard]] std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

inline TelemetryTable read_telemetry(const std::filesystem::path& path) {
  TelemetryTable t;
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto at = line.find("config_sha256: ");
      if (at != std::string::npos) t.config_sha256 = line.substr(at + 15);
      continue;
    }
    std::stringstream s(line);
    std::string cell;
    if (t.header.empty()) {
      while (std::getline(s, cell, ',')) t.header.push_back(cell);
      continue;
    }
    std::vector<double> row;
    while (std::getline(s, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace rig::testing
