#include "reference/csv_profile.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "reference/constant.hpp"

namespace rig::reference {

namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) cells.push_back(trim(cell));
  return cells;
}

bool parse_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(out);
}

}  // namespace

CsvColumns read_csv_columns(const std::string& path, const std::string& time_column,
                            const std::string& value_column, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot open " + path;
    return {};
  }
  CsvColumns out;
  std::string line;
  int line_no = 0;
  std::size_t time_index = 0, value_index = 0, width = 0;
  bool have_header = false;
  auto fail = [&](const std::string& what) {
    error = path + ":" + std::to_string(line_no) + ": " + what;
    return CsvColumns{};
  };
  while (std::getline(in, line)) {
    ++line_no;
    const std::string text = trim(line);
    if (text.empty() || text.front() == '#') continue;
    const auto cells = split(text);
    if (!have_header) {
      bool found_t = false, found_v = false;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i] == time_column) time_index = i, found_t = true;
        if (cells[i] == value_column) value_index = i, found_v = true;
      }
      if (!found_t) return fail("no column named '" + time_column + "' in the header");
      if (!found_v) return fail("no column named '" + value_column + "' in the header");
      width = cells.size();
      have_header = true;
      continue;
    }
    if (cells.size() != width) {
      return fail("expected " + std::to_string(width) + " columns, got " +
                  std::to_string(cells.size()));
    }
    double t = 0.0, v = 0.0;
    if (!parse_number(cells[time_index], t)) return fail("bad time '" + cells[time_index] + "'");
    if (!parse_number(cells[value_index], v)) return fail("bad value '" + cells[value_index] + "'");
    if (!out.t_s.empty() && !(t > out.t_s.back())) return fail("time must increase");
    out.t_s.push_back(t);
    out.values.push_back(v);
  }
  if (out.t_s.size() < 2) {
    error = path + ": needs a header and at least 2 rows";
    return {};
  }
  return out;
}

CsvProfile::CsvProfile(CsvColumns data, bool loop, double start_s)
    : spline_(std::move(data.t_s), data.values),
      loop_(loop),
      start_s_(start_s),
      period_(spline_.back_t() - spline_.front_t()) {}

Derivatives CsvProfile::at(double t_s) const noexcept {
  double t = t_s - start_s_;
  if (loop_ && t > spline_.back_t()) {
    t = spline_.front_t() + std::fmod(t - spline_.front_t(), period_);
  }
  return spline_.at(t);
}

std::unique_ptr<Trajectory> make_csv(config::Reader& r) {
  const std::string file = r.text("file");
  const std::string value_column = r.text("value_column");
  const std::string time_column = r.text("time_column", "t_s");
  const bool loop = r.boolean("loop", false);
  const double start = r.number("start_s", config::Range::non_negative(), 0.0);
  if (file.empty()) return std::make_unique<Constant>(0.0);
  const auto path = (std::filesystem::path(r.file()).parent_path() / file).string();
  std::string error;
  CsvColumns data = read_csv_columns(path, time_column, value_column, error);
  if (!error.empty()) {
    r.error("file", error);
    return std::make_unique<Constant>(0.0);
  }
  const double first = data.values.front(), last = data.values.back();
  if (loop && std::abs(last - first) > 1e-9 * std::max(1.0, std::abs(first))) {
    r.error("loop", "a looped profile must end on its first value (" + std::to_string(first) +
                        "), it ends on " + std::to_string(last));
  }
  return std::make_unique<CsvProfile>(std::move(data), loop, start);
}

}  // namespace rig::reference
