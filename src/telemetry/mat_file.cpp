#include "telemetry/mat_file.hpp"

#include <sys/types.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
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

// What precedes the data rows.
struct CsvHead {
  std::string header_yaml;
  std::vector<std::string> names;
};

// A CSV cell: the writer's numbers, nan/inf/-inf included; anything else is NaN.
double parse_cell(const char* begin, const char* end) {
  double v = 0.0;
  const auto [p, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc() || p != end) return std::numeric_limits<double>::quiet_NaN();
  return v;
}

[[maybe_unused]] std::optional<std::string> read_head(std::istream& f,
                                                      const std::filesystem::path& csv,
                                                      CsvHead& h) {
  std::string line;
  while (std::getline(f, line)) {
    if (line.starts_with("#")) {
      // "# x" -> "x"; a bare "#" is an empty YAML line.
      h.header_yaml += line.size() >= 2 ? line.substr(2) : std::string();
      h.header_yaml += '\n';
      continue;
    }
    std::size_t start = 0;
    while (start <= line.size()) {
      const std::size_t comma = std::min(line.find(',', start), line.size());
      h.names.push_back(line.substr(start, comma - start));
      start = comma + 1;
    }
    return std::nullopt;
  }
  return csv.string() + ": no header row";
}

// The data rows turned column-major on disk, so that a MAT variable (one whole column: MAT v5
// has no append, matio's Mat_VarWriteAppend/WriteInfo/WriteData refuse MAT_FT_MAT5) can be
// built from one column in memory instead of the whole table. Rows are gathered kChunkBytes at
// a time in `chunk_` (column-major within the chunk), and each chunk is written as its columns
// one after another: column c of chunk k, holding n_k rows, starts at byte
//   k * chunk_rows * columns * 8 + c * n_k * 8
// (every chunk but the last is full). The file is unlinked once open, so nothing is left
// behind even by a crash.
class ColumnSpill {
 public:
  static constexpr std::size_t kChunkBytes = std::size_t{4} << 20;

  ColumnSpill(std::FILE* file, std::size_t columns)
      : file_(file),
        columns_(columns),
        chunk_rows_(std::max<std::size_t>(
            1, kChunkBytes / (std::max<std::size_t>(1, columns) * sizeof(double)))),
        chunk_(chunk_rows_ * columns) {}
  ~ColumnSpill() { std::fclose(file_); }
  ColumnSpill(const ColumnSpill&) = delete;
  ColumnSpill& operator=(const ColumnSpill&) = delete;

  // The cell of column c in the row being added.
  double& cell(std::size_t c) { return chunk_[c * chunk_rows_ + fill_]; }
  // Ends the row being added.
  void end_row() {
    ++rows_;
    if (++fill_ == chunk_rows_) flush();
  }
  // After the last row: false when the file could not be written.
  bool finish() {
    flush();
    return ok_ && std::fflush(file_) == 0;
  }
  [[nodiscard]] std::size_t rows() const noexcept { return rows_; }

  // Column c, all rows, into `out` (resized to rows()).
  bool read_column(std::size_t c, std::vector<double>& out) {
    out.resize(rows_);
    for (std::size_t first = 0; first < rows_; first += chunk_rows_) {
      const std::size_t n = std::min(chunk_rows_, rows_ - first);
      const std::size_t at = (first * columns_ + c * n) * sizeof(double);
      if (::fseeko(file_, static_cast<off_t>(at), SEEK_SET) != 0) return false;
      if (std::fread(out.data() + first, sizeof(double), n, file_) != n) return false;
    }
    return true;
  }

 private:
  void flush() {
    for (std::size_t c = 0; c < columns_ && fill_ > 0; ++c) {
      if (std::fwrite(&chunk_[c * chunk_rows_], sizeof(double), fill_, file_) != fill_) {
        ok_ = false;
      }
    }
    fill_ = 0;
  }

  std::FILE* file_;
  std::size_t columns_;
  std::size_t chunk_rows_;
  std::vector<double> chunk_;
  std::size_t fill_ = 0;  // rows in chunk_
  std::size_t rows_ = 0;
  bool ok_ = true;
};

// Reads the data rows of `f` into `spill`.
[[maybe_unused]] std::optional<std::string> spill_rows(std::istream& f,
                                                       const std::filesystem::path& csv,
                                                       std::size_t columns, ColumnSpill& spill) {
  std::string line;
  std::size_t row = 0;
  while (std::getline(f, line)) {
    ++row;
    const char* p = line.data();
    const char* end = p + line.size();
    for (std::size_t c = 0; c < columns; ++c) {
      if (p > end) return csv.string() + ": data row " + std::to_string(row) + " is short";
      const char* comma = std::find(p, end, ',');
      spill.cell(c) = parse_cell(p, comma);
      p = comma + 1;
    }
    spill.end_row();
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
  std::ifstream f(csv, std::ios::binary);
  if (!f) return SetupResult::failure("cannot read " + csv.string());
  CsvHead head;
  if (const auto err = read_head(f, csv, head)) return SetupResult::failure(*err);
  // Next to the MAT file, not in /tmp: that is often a tmpfs, where the spill (the whole table,
  // 1.7 GB for an hour at 1 kHz with 60 columns) would take the RAM this saves.
  const std::filesystem::path scratch = mat.string() + ".columns.tmp";
  std::FILE* scratch_file = std::fopen(scratch.c_str(), "w+b");
  if (scratch_file == nullptr) {
    return SetupResult::failure("cannot create " + scratch.string() + ": " + std::strerror(errno));
  }
  std::error_code ec;
  std::filesystem::remove(scratch, ec);
  ColumnSpill spill(scratch_file, head.names.size());
  if (const auto err = spill_rows(f, csv, head.names.size(), spill)) {
    return SetupResult::failure(*err);
  }
  if (!spill.finish()) return SetupResult::failure("writing " + scratch.string() + " failed");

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
  const auto names = mat_names(head.names);
  std::vector<double> column;  // the one column in memory, reused
  for (std::size_t c = 0; c < names.size() && ok; ++c) {
    ok = spill.read_column(c, column);
    if (ok) write(names[c], MAT_C_DOUBLE, MAT_T_DOUBLE, column.size(), 1, column.data());
  }
  write("header", MAT_C_CHAR, MAT_T_UINT8, 1, head.header_yaml.size(), head.header_yaml.data());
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
