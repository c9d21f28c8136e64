#include "telemetry/mat_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <set>

#ifdef RIG_HAVE_MATIO
#include <matio.h>
#endif

namespace rig::telemetry {
namespace {

// MATLAB's namelengthmax.
constexpr std::size_t kMaxName = 63;

std::string identifier(std::string_view column) {
  std::string out;
  for (const char c : column) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    out += ok ? c : '_';
  }
  if (out.empty() || !((out[0] >= 'a' && out[0] <= 'z') || (out[0] >= 'A' && out[0] <= 'Z'))) {
    out.insert(out.begin(), 'x');
  }
  if (out.size() > kMaxName) out.resize(kMaxName);
  return out;
}

struct Table {
  std::string header_yaml;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
};

// A CSV cell: the writer's numbers, nan/inf/-inf included; anything else is NaN.
double parse_cell(const char* begin, const char* end) {
  double v = 0.0;
  const auto [p, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc() || p != end) return std::numeric_limits<double>::quiet_NaN();
  return v;
}

[[maybe_unused]] std::optional<std::string> read_table(const std::filesystem::path& csv, Table& t) {
  std::ifstream f(csv, std::ios::binary);
  if (!f) return "cannot read " + csv.string();
  std::string line;
  bool have_header = false;
  while (std::getline(f, line)) {
    if (line.starts_with("#")) {
      // "# x" -> "x"; a bare "#" is an empty YAML line.
      t.header_yaml += line.size() >= 2 ? line.substr(2) : std::string();
      t.header_yaml += '\n';
      continue;
    }
    std::size_t start = 0;
    while (start <= line.size()) {
      const std::size_t comma = std::min(line.find(',', start), line.size());
      t.names.push_back(line.substr(start, comma - start));
      start = comma + 1;
    }
    have_header = true;
    break;
  }
  if (!have_header) return csv.string() + ": no header row";
  t.columns.resize(t.names.size());
  std::size_t row = 0;
  while (std::getline(f, line)) {
    ++row;
    const char* p = line.data();
    const char* end = p + line.size();
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      if (p > end) return csv.string() + ": data row " + std::to_string(row) + " is short";
      const char* comma = std::find(p, end, ',');
      t.columns[c].push_back(parse_cell(p, comma));
      p = comma + 1;
    }
  }
  return std::nullopt;
}

}  // namespace

std::vector<std::string> mat_names(const std::vector<std::string>& columns) {
  std::vector<std::string> out;
  std::set<std::string> taken;
  for (const auto& c : columns) {
    const std::string base = identifier(c);
    std::string name = base;
    for (int k = 2; taken.contains(name); ++k) {
      const std::string suffix = "_" + std::to_string(k);
      name = base.substr(0, kMaxName - suffix.size()) + suffix;
    }
    taken.insert(name);
    out.push_back(name);
  }
  return out;
}

#ifdef RIG_HAVE_MATIO

bool mat_supported() noexcept {
  return true;
}

SetupResult write_mat_from_csv(const std::filesystem::path& csv, const std::filesystem::path& mat) {
  Table t;
  if (const auto err = read_table(csv, t)) return SetupResult::failure(*err);
  mat_t* file = Mat_CreateVer(mat.c_str(), nullptr, MAT_FT_MAT5);
  if (file == nullptr) return SetupResult::failure("cannot create " + mat.string());
  bool ok = true;
  const auto write = [&](const std::string& name, matio_classes cls, matio_types type,
                         std::size_t rows, std::size_t cols, void* data) {
    std::size_t dims[2] = {rows, cols};
    matvar_t* v = Mat_VarCreate(name.c_str(), cls, type, 2, dims, data, MAT_F_DONT_COPY_DATA);
    if (v == nullptr || Mat_VarWrite(file, v, MAT_COMPRESSION_NONE) != 0) ok = false;
    if (v != nullptr) Mat_VarFree(v);
  };
  const auto names = mat_names(t.names);
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    write(names[c], MAT_C_DOUBLE, MAT_T_DOUBLE, t.columns[c].size(), 1, t.columns[c].data());
  }
  write("header", MAT_C_CHAR, MAT_T_UINT8, 1, t.header_yaml.size(), t.header_yaml.data());
  if (Mat_Close(file) != 0) ok = false;
  if (!ok) return SetupResult::failure("writing " + mat.string() + " failed");
  return SetupResult::success();
}

#else

bool mat_supported() noexcept {
  return false;
}

SetupResult write_mat_from_csv(const std::filesystem::path&, const std::filesystem::path& mat) {
  return SetupResult::failure("cannot write " + mat.string() +
                              ": this rigd was built without "
                              "libmatio (install libmatio-dev and rebuild)");
}

#endif

}  // namespace rig::telemetry
