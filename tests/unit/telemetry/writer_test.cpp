#include "telemetry/writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace rig::telemetry {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test, removed at the end.
class WriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("rig_telemetry_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static Columns layout() { return Columns({{"force", ControlledVariable::force, {"p_term_V"}}}); }
  static Record record(std::uint64_t cycle) {
    Record r;
    r.cycle = cycle;
    r.t_s = static_cast<double>(cycle) * 1e-3;
    r.ch[0].error = 0.5 * static_cast<double>(cycle) - 7.0;
    r.ch[0].internals[0] = 1.0 / static_cast<double>(cycle + 3);
    return r;
  }

  struct Csv {
    std::vector<std::string> comments;
    std::string header;
    std::vector<std::vector<std::string>> rows;
  };
  static Csv read(const fs::path& p) {
    Csv csv;
    std::ifstream in(p);
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("# ", 0) == 0 && csv.header.empty()) {
        csv.comments.push_back(line.substr(2));
      } else if (csv.header.empty()) {
        csv.header = line;
      } else {
        std::vector<std::string> f(1);
        for (char c : line) {
          if (c == ',') {
            f.emplace_back();
          } else {
            f.back() += c;
          }
        }
        csv.rows.push_back(std::move(f));
      }
    }
    return csv;
  }
  static double num(const std::string& s) {
    double v = 0.0;
    std::from_chars(s.data(), s.data() + s.size(), v);
    return v;
  }

  fs::path dir_;
};

TEST_F(WriterTest, WritesEveryPushedRecordInOrder) {
  constexpr std::uint64_t kRecords = 5000;
  Writer w(layout(), 8192);
  ASSERT_TRUE(w.start(dir_ / "run.csv"));
  for (std::uint64_t i = 0; i < kRecords; ++i) ASSERT_TRUE(w.push(record(i)));
  w.stop();
  EXPECT_EQ(w.dropped(), 0u);
  EXPECT_EQ(w.written(), kRecords);
  EXPECT_FALSE(w.write_failed());

  const Csv csv = read(dir_ / "run.csv");
  ASSERT_EQ(csv.rows.size(), kRecords);
  const Columns cols = layout();
  const auto& names = cols.names();
  for (std::uint64_t i = 0; i < kRecords; ++i) {
    const auto& row = csv.rows[i];
    ASSERT_EQ(row.size(), names.size());
    const Record expect = record(i);
    EXPECT_EQ(row[1], std::to_string(i));
    EXPECT_EQ(num(row[0]), expect.t_s);
    EXPECT_EQ(num(row[7]), expect.ch[0].error);
    EXPECT_EQ(num(row.back()), expect.ch[0].internals[0]);
  }
}

TEST_F(WriterTest, FileStartsWithCommentBlockThenHeaderWithUnits) {
  Writer w(layout(), 16);
  ASSERT_TRUE(w.start(dir_ / "run.csv", {"config_sha256=abc123", "rig=bench\nsecond line"}));
  w.stop();
  const Csv csv = read(dir_ / "run.csv");
  ASSERT_EQ(csv.comments.size(), 2u);
  EXPECT_EQ(csv.comments[0], "config_sha256=abc123");
  EXPECT_EQ(csv.comments[1], "rig=bench second line");  // a newline would end the comment
  EXPECT_EQ(csv.header, layout().header());
  EXPECT_NE(csv.header.find("force.error_N"), std::string::npos);
  EXPECT_NE(csv.header.find("force.pressure_a_Pa"), std::string::npos);
  EXPECT_TRUE(csv.rows.empty());
}

TEST_F(WriterTest, DecimationKeepsEveryNthRecordStartingWithTheFirst) {
  Writer w(layout(), 1024, 10);
  ASSERT_TRUE(w.start(dir_ / "run.csv"));
  for (std::uint64_t i = 0; i < 1000; ++i) ASSERT_TRUE(w.push(record(i)));
  w.stop();
  const Csv csv = read(dir_ / "run.csv");
  ASSERT_EQ(csv.rows.size(), 100u);
  for (std::size_t k = 0; k < csv.rows.size(); ++k)
    EXPECT_EQ(csv.rows[k][1], std::to_string(10 * k));
  EXPECT_EQ(w.dropped(), 0u);
}

TEST_F(WriterTest, CountsDropsWhenTheRingIsFullAndWritesWhatFitted) {
  // The consumer is as slow as it gets: not started yet. A ring of 2 takes 2 records.
  Writer w(layout(), 2);
  std::uint64_t accepted = 0;
  for (std::uint64_t i = 0; i < 10; ++i) accepted += w.push(record(i)) ? 1 : 0;
  EXPECT_EQ(accepted, 2u);
  EXPECT_EQ(w.dropped(), 8u);
  ASSERT_TRUE(w.start(dir_ / "run.csv"));
  w.stop();
  const Csv csv = read(dir_ / "run.csv");
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_EQ(csv.rows[0][1], "0");
  EXPECT_EQ(csv.rows[1][1], "1");
}

TEST_F(WriterTest, WrittenPlusDroppedAccountsForEveryPushUnderLoad) {
  constexpr std::uint64_t kRecords = 200'000;
  Writer w(layout(), 4);  // the writer sleeps 2 ms when empty: a tiny ring must overflow
  ASSERT_TRUE(w.start(dir_ / "run.csv"));
  std::uint64_t rejected = 0;
  for (std::uint64_t i = 0; i < kRecords; ++i) rejected += w.push(record(i)) ? 0 : 1;
  w.stop();
  EXPECT_GT(w.dropped(), 0u);
  EXPECT_EQ(w.dropped(), rejected);
  EXPECT_EQ(w.written() + w.dropped(), kRecords);
  const Csv csv = read(dir_ / "run.csv");
  ASSERT_EQ(csv.rows.size(), w.written());
  for (std::size_t k = 1; k < csv.rows.size(); ++k) {
    ASSERT_LT(num(csv.rows[k - 1][1]), num(csv.rows[k][1]));
  }
}

TEST_F(WriterTest, StopDrainsEverythingStillInTheRing) {
  constexpr std::uint64_t kRecords = 16384;
  Writer w(layout(), kRecords);
  ASSERT_TRUE(w.start(dir_ / "run.csv"));
  for (std::uint64_t i = 0; i < kRecords; ++i) ASSERT_TRUE(w.push(record(i)));
  w.stop();  // immediately: most records are still in the ring
  EXPECT_EQ(w.written(), kRecords);
  EXPECT_EQ(read(dir_ / "run.csv").rows.size(), kRecords);
}

TEST_F(WriterTest, PushAfterStopIsCountedAsDropped) {
  Writer w(layout(), 16);
  ASSERT_TRUE(w.start(dir_ / "run.csv"));
  ASSERT_TRUE(w.push(record(0)));
  w.stop();
  EXPECT_FALSE(w.push(record(1)));
  EXPECT_EQ(w.dropped(), 1u);
  EXPECT_EQ(read(dir_ / "run.csv").rows.size(), 1u);
}

TEST_F(WriterTest, StartFailsWithAReasonWhenTheFileCannotBeCreated) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "plain_file") << "x";
  Writer w(layout(), 16);
  const SetupResult r = w.start(dir_ / "plain_file" / "run.csv");
  EXPECT_FALSE(r);
  EXPECT_NE(r.reason.find("plain_file"), std::string::npos);
  EXPECT_FALSE(w.running());
}

TEST_F(WriterTest, SecondStartIsRefused) {
  Writer w(layout(), 16);
  ASSERT_TRUE(w.start(dir_ / "a.csv"));
  EXPECT_FALSE(w.start(dir_ / "b.csv"));
  w.stop();
}

}  // namespace
}  // namespace rig::telemetry
