#include "telemetry/mat_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "support/read_section.hpp"
#include "telemetry/header.hpp"
#include "telemetry/telemetry_config.hpp"
#include "telemetry/writer.hpp"

#ifdef RIG_HAVE_MATIO
#include <matio.h>
#endif

namespace rig::telemetry {
namespace {

namespace fs = std::filesystem;

auto parse(const std::string& yaml) {
  return testing::read_section(yaml, "telemetry",
                               [](config::Reader& r) { return read_telemetry_config(r); });
}

TEST(MatNames, MakeColumnNamesMatlabIdentifiers) {
  const auto n = mat_names({"t_s", "force.reference_N", "2nd.x-y", "a.b", "a_b"});
  EXPECT_EQ(n[0], "t_s");
  EXPECT_EQ(n[1], "force_reference_N");
  EXPECT_EQ(n[2], "x2nd_x_y");  // must start with a letter
  EXPECT_EQ(n[3], "a_b");
  EXPECT_EQ(n[4], "a_b_2");  // a clash after sanitising gets a suffix
}

TEST(MatNames, StayWithinMatlabsNameLengthAndUnique) {
  const std::string long_name(80, 'q');
  const auto n = mat_names({long_name, long_name + "z"});
  EXPECT_EQ(n[0].size(), 63u);
  EXPECT_EQ(n[1].size(), 63u);
  EXPECT_NE(n[0], n[1]);
}

TEST(TelemetryFormat, DefaultsToCsvOnly) {
  const auto p = parse("telemetry: {}\n");
  EXPECT_EQ(p.errors, "");
  EXPECT_FALSE(p.cfg.mat);
}

TEST(TelemetryFormat, MatIsAcceptedExactlyWhenTheBuildHasLibmatio) {
  const auto p = parse("telemetry: {format: [csv, mat]}\n");
  if (mat_supported()) {
    EXPECT_EQ(p.errors, "");
    EXPECT_TRUE(p.cfg.mat);
  } else {
    EXPECT_NE(p.errors.find("lacks libmatio"), std::string::npos) << p.errors;
  }
}

TEST(TelemetryFormat, RejectsUnknownFormatsAndMatWithoutCsv) {
  EXPECT_NE(parse("telemetry: {format: [csv, xls]}\n").errors.find("unknown format 'xls'"),
            std::string::npos);
  EXPECT_NE(parse("telemetry: {format: [mat]}\n").errors.find("must include csv"),
            std::string::npos);
}

#ifdef RIG_HAVE_MATIO

class MatFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rig_mat_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Values that a lossy number format would change, and the non-finite ones.
double value(std::uint64_t i) {
  if (i == 3) return std::numeric_limits<double>::quiet_NaN();
  if (i == 4) return -std::numeric_limits<double>::infinity();
  return std::sqrt(2.0) * static_cast<double>(i) + 1e-17 * static_cast<double>(i * i);
}

struct MatReader {
  explicit MatReader(const fs::path& p) : mat(Mat_Open(p.c_str(), MAT_ACC_RDONLY)) {}
  ~MatReader() {
    if (mat != nullptr) Mat_Close(mat);
  }
  mat_t* mat;
};

struct Var {
  explicit Var(matvar_t* v) : var(v) {}
  ~Var() {
    if (var != nullptr) Mat_VarFree(var);
  }
  [[nodiscard]] std::size_t rows() const { return var->dims[0]; }
  [[nodiscard]] double at(std::size_t i) const { return static_cast<const double*>(var->data)[i]; }
  matvar_t* var;
};

TEST_F(MatFile, HoldsEveryCsvColumnAsADoubleVectorWithTheRecordsValues) {
  const Columns columns({{"force", ControlledVariable::force, {"theta1"}}});
  HeaderInfo h;
  h.config = "x.yaml";
  h.rig = "bench";
  Writer w(columns, 64);
  const auto lines = header_lines(h, columns);
  ASSERT_TRUE(w.start(dir_ / "telemetry.csv", lines));
  constexpr std::uint64_t kRows = 40;
  for (std::uint64_t i = 0; i < kRows; ++i) {
    Record r;
    r.cycle = i;
    r.t_s = static_cast<double>(i) * 1e-3;
    r.ch[0].reference = value(i);
    r.ch[0].u.valve_V = -value(i);
    r.ch[0].internals[0] = 1.0 / static_cast<double>(i + 1);
    ASSERT_TRUE(w.push(r));
  }
  w.stop();
  ASSERT_TRUE(write_mat_from_csv(dir_ / "telemetry.csv", dir_ / "telemetry.mat"));

  MatReader m(dir_ / "telemetry.mat");
  ASSERT_NE(m.mat, nullptr);
  EXPECT_EQ(Mat_GetVersion(m.mat), MAT_FT_MAT5);
  const auto names = mat_names(columns.names());
  for (const auto& name : names) {
    Var v(Mat_VarRead(m.mat, name.c_str()));
    ASSERT_NE(v.var, nullptr) << name;
    EXPECT_EQ(v.var->class_type, MAT_C_DOUBLE) << name;
    EXPECT_EQ(v.var->rank, 2);
    EXPECT_EQ(v.rows(), kRows) << name;
    EXPECT_EQ(v.var->dims[1], 1u) << name;
  }
  Var cycle(Mat_VarRead(m.mat, "cycle"));
  Var ref(Mat_VarRead(m.mat, "force_reference_N"));
  Var valve(Mat_VarRead(m.mat, "force_valve_V"));
  Var theta(Mat_VarRead(m.mat, "force_theta1"));
  ASSERT_NE(ref.var, nullptr);
  ASSERT_NE(valve.var, nullptr);
  ASSERT_NE(theta.var, nullptr);
  for (std::uint64_t i = 0; i < kRows; ++i) {
    EXPECT_EQ(cycle.at(i), static_cast<double>(i));
    if (std::isnan(value(i))) {
      EXPECT_TRUE(std::isnan(ref.at(i)));
    } else {
      EXPECT_EQ(ref.at(i), value(i)) << i;  // bit-exact: the CSV's numbers round-trip
      EXPECT_EQ(valve.at(i), -value(i)) << i;
    }
    EXPECT_EQ(theta.at(i), 1.0 / static_cast<double>(i + 1));
  }

  Var header(Mat_VarRead(m.mat, "header"));
  ASSERT_NE(header.var, nullptr);
  EXPECT_EQ(header.var->class_type, MAT_C_CHAR);
  const std::string text(static_cast<const char*>(header.var->data),
                         header.var->dims[0] * header.var->dims[1]);
  EXPECT_EQ(text, join_lines(lines));
}

// Cell (r, c) of the wide table below: exact integers, shortest-form doubles that a lossy
// format would change, and the non-finite cells; each cell's value is distinct, so a value
// landing in the wrong row or column is seen.
double wide_cell(std::size_t r, std::size_t c) {
  if (r % 97 == 5 && c == 3) return std::numeric_limits<double>::quiet_NaN();
  if (r % 89 == 7 && c == 4) return -std::numeric_limits<double>::infinity();
  if (c % 2 == 0) return static_cast<double>(r * 100000 + c);
  return std::sqrt(2.0) * static_cast<double>(r + 1) + 1e-3 * static_cast<double>(c);
}

std::string shortest(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  char buf[32];
  return {buf, std::to_chars(buf, buf + sizeof(buf), v).ptr};
}

void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

TEST_F(MatFile, WideTableConvertsBitForBitInColumnOrderAcrossRowChunks) {
  // 1100 columns x 1000 rows: the conversion gathers rows in 4 MiB chunks (476 rows of 1100
  // columns), so this table spans two full chunks and a partial one.
  constexpr std::size_t kCols = 1100;
  constexpr std::size_t kRows = 1000;
  std::vector<std::string> columns;
  for (std::size_t c = 0; c < kCols; ++c) columns.push_back("ch.q" + std::to_string(c) + "_N");
  std::string csv = "# rig: wide\n#\n# note: x\n";
  for (std::size_t c = 0; c < kCols; ++c) csv += (c == 0 ? "" : ",") + columns[c];
  csv += '\n';
  for (std::size_t r = 0; r < kRows; ++r) {
    for (std::size_t c = 0; c < kCols; ++c) csv += (c == 0 ? "" : ",") + shortest(wide_cell(r, c));
    csv += '\n';
  }
  write_text(dir_ / "wide.csv", csv);
  ASSERT_TRUE(write_mat_from_csv(dir_ / "wide.csv", dir_ / "wide.mat"));
  EXPECT_FALSE(fs::exists(dir_ / "wide.mat.columns.tmp"));  // the scratch file is gone

  MatReader m(dir_ / "wide.mat");
  ASSERT_NE(m.mat, nullptr);
  const auto names = mat_names(columns);
  std::size_t mismatches = 0;
  for (std::size_t c = 0; c < kCols; ++c) {
    Var v(Mat_VarReadNext(m.mat));  // in CSV column order
    ASSERT_NE(v.var, nullptr) << c;
    ASSERT_EQ(std::string(v.var->name), names[c]);
    ASSERT_EQ(v.var->class_type, MAT_C_DOUBLE);
    ASSERT_EQ(v.rows(), kRows);
    ASSERT_EQ(v.var->dims[1], 1u);
    for (std::size_t r = 0; r < kRows; ++r) {
      const double want = wide_cell(r, c);
      const bool same = std::isnan(want) ? std::isnan(v.at(r))
                                         : std::bit_cast<std::uint64_t>(v.at(r)) ==
                                               std::bit_cast<std::uint64_t>(want);
      if (!same && ++mismatches < 10) ADD_FAILURE() << "row " << r << " column " << c;
    }
  }
  EXPECT_EQ(mismatches, 0u);
  Var header(Mat_VarReadNext(m.mat));
  ASSERT_NE(header.var, nullptr);
  EXPECT_EQ(std::string(header.var->name), "header");
  EXPECT_EQ(std::string(static_cast<const char*>(header.var->data), header.var->dims[1]),
            "rig: wide\n\nnote: x\n");
  Var none(Mat_VarReadNext(m.mat));
  EXPECT_EQ(none.var, nullptr);  // nothing after the header
}

TEST_F(MatFile, CsvWithoutRowsGivesEmptyColumns) {
  write_text(dir_ / "empty.csv", "# rig: x\ncycle,t_s\n");
  ASSERT_TRUE(write_mat_from_csv(dir_ / "empty.csv", dir_ / "empty.mat"));
  MatReader m(dir_ / "empty.mat");
  ASSERT_NE(m.mat, nullptr);
  for (const char* name : {"cycle", "t_s"}) {
    Var v(Mat_VarRead(m.mat, name));
    ASSERT_NE(v.var, nullptr) << name;
    EXPECT_EQ(v.rows(), 0u);
  }
}

TEST_F(MatFile, ShortRowIsAnErrorNamingItAndWritesNoMatFile) {
  write_text(dir_ / "short.csv", "a,b,c\n1,2,3\n4,5\n");
  const auto r = write_mat_from_csv(dir_ / "short.csv", dir_ / "short.mat");
  EXPECT_FALSE(r);
  EXPECT_NE(r.reason.find("data row 2 is short"), std::string::npos) << r.reason;
  EXPECT_FALSE(fs::exists(dir_ / "short.mat"));
  EXPECT_FALSE(fs::exists(dir_ / "short.mat.columns.tmp"));
}

TEST_F(MatFile, MissingCsvIsAnErrorNamingTheFile) {
  const auto r = write_mat_from_csv(dir_ / "none.csv", dir_ / "none.mat");
  EXPECT_FALSE(r);
  EXPECT_NE(r.reason.find("none.csv"), std::string::npos);
}

#endif

}  // namespace
}  // namespace rig::telemetry
