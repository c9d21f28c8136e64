#include "app/telemetry_csv.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

namespace rig::app {

std::optional<std::vector<std::vector<double>>> read_telemetry_columns(
    const std::filesystem::path& csv, const std::vector<std::string>& names) {
  std::ifstream f(csv);
  if (!f) return std::nullopt;
  std::string line;
  std::vector<std::size_t> index;
  while (std::getline(f, line)) {
    if (line.empty() || line.front() == '#') continue;  // the header comment block
    std::vector<std::string> header;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) header.push_back(cell);
    for (const auto& name : names) {
      std::size_t i = 0;
      while (i < header.size() && header[i] != name) ++i;
      if (i == header.size()) return std::nullopt;
      index.push_back(i);
    }
    break;
  }
  if (index.size() != names.size()) return std::nullopt;
  std::vector<std::vector<double>> columns(names.size());
  std::vector<double> row;
  while (std::getline(f, line)) {
    row.clear();
    const char* p = line.data();
    const char* end = p + line.size();
    while (p <= end) {
      const char* comma = std::find(p, end, ',');
      double v = 0.0;
      std::from_chars(p, comma, v);
      row.push_back(v);
      p = comma + 1;
    }
    for (std::size_t c = 0; c < index.size(); ++c) {
      columns[c].push_back(index[c] < row.size() ? row[index[c]] : 0.0);
    }
  }
  return columns;
}

}  // namespace rig::app
