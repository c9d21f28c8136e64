#include "telemetry/flight_recorder.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

// The one file of test_telemetry that replaces operator new (see the header).
#include "support/allocation_counter.hpp"
#include "support/read_section.hpp"

namespace rig::telemetry {
namespace {

Record at_cycle(std::uint64_t c) {
  Record r;
  r.cycle = c;
  r.t_s = static_cast<double>(c) * 1e-3;
  r.ch[0].reference = static_cast<double>(c) * 10.0;
  r.ch[0].y.force_N = static_cast<double>(c) * 10.0 - 1.0;
  return r;
}

std::vector<std::uint64_t> cycles(const std::vector<Record>& w) {
  std::vector<std::uint64_t> c;
  for (const auto& r : w) c.push_back(r.cycle);
  return c;
}

std::vector<std::uint64_t> range(std::uint64_t first, std::uint64_t last) {
  std::vector<std::uint64_t> c;
  for (std::uint64_t i = first; i <= last; ++i) c.push_back(i);
  return c;
}

void record_cycles(FlightRecorder& fr, std::uint64_t first, std::uint64_t last) {
  for (std::uint64_t c = first; c <= last; ++c) fr.record(at_cycle(c));
}

TEST(FlightRecorder, FreezesOnTheLastNRecordsAroundTheTrigger) {
  FlightRecorder fr(8, 3);
  record_cycles(fr, 0, 19);  // wrapped more than twice
  fr.trigger();
  EXPECT_FALSE(fr.frozen());  // still recording the post-trigger records
  record_cycles(fr, 20, 21);
  EXPECT_FALSE(fr.frozen());
  fr.record(at_cycle(22));
  EXPECT_TRUE(fr.frozen());
  record_cycles(fr, 23, 29);  // not kept
  // N - post = 5 up to the trigger (15..19), post = 3 after it (20..22).
  EXPECT_EQ(cycles(fr.window()), range(15, 22));
}

TEST(FlightRecorder, KeepsWhatThereIsWhenTriggeredBeforeTheRingFilled) {
  FlightRecorder fr(8, 2);
  record_cycles(fr, 0, 2);
  fr.trigger();
  record_cycles(fr, 3, 9);
  EXPECT_EQ(cycles(fr.window()), range(0, 4));
}

TEST(FlightRecorder, ZeroPostTriggerFreezesAtOnce) {
  FlightRecorder fr(4, 0);
  record_cycles(fr, 0, 9);
  fr.trigger();
  EXPECT_TRUE(fr.frozen());
  fr.record(at_cycle(10));
  EXPECT_EQ(cycles(fr.window()), range(6, 9));
}

TEST(FlightRecorder, KeepsTheFirstTripsWindowWhenTriggeredAgain) {
  FlightRecorder fr(8, 3);
  record_cycles(fr, 0, 19);
  fr.trigger();
  fr.record(at_cycle(20));
  fr.trigger();  // while post-triggering: ignored, the freeze still comes after 22
  record_cycles(fr, 21, 22);
  ASSERT_TRUE(fr.frozen());
  fr.trigger();  // while frozen: ignored
  record_cycles(fr, 23, 40);
  EXPECT_EQ(cycles(fr.window()), range(15, 22));
}

TEST(FlightRecorder, RearmStartsAFreshWindowWithoutTheGap) {
  FlightRecorder fr(8, 3);
  record_cycles(fr, 0, 19);
  fr.trigger();
  record_cycles(fr, 20, 30);  // 23..30 arrive while frozen and are lost to the recorder
  ASSERT_TRUE(fr.rearm());
  EXPECT_FALSE(fr.frozen());
  EXPECT_FALSE(fr.rearm());  // only a frozen recorder rearms
  record_cycles(fr, 100, 102);
  fr.trigger();
  record_cycles(fr, 103, 110);
  ASSERT_TRUE(fr.frozen());
  // Only records since the rearm: nothing of 15..22 mixed in.
  EXPECT_EQ(cycles(fr.window()), range(100, 105));
}

TEST(FlightRecorder, RecordAndTriggerNeverAllocate) {
  FlightRecorder fr(64, 8);
  const Record r = at_cycle(1);
  testing::CountAllocations count;
  for (int round = 0; round < 3; ++round) {
    for (int i = 0; i < 200; ++i) fr.record(r);
    fr.trigger();
    for (int i = 0; i < 20; ++i) fr.record(r);
    if (round < 2) {
      EXPECT_TRUE(fr.frozen());
      EXPECT_TRUE(fr.rearm());
    }
  }
  EXPECT_EQ(count.count(), 0);
}

class FlightRecorderDump : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/rig_flight_XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

std::vector<std::string> read_lines(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST_F(FlightRecorderDump, WritesTheFrozenWindowOldestFirstAsTelemetryCsv) {
  const Columns columns({ChannelLayout{"main", ControlledVariable::force, {}}});
  FlightRecorder fr(8, 3);
  record_cycles(fr, 0, 19);
  EXPECT_FALSE(fr.dump(dir_ / "early.csv", columns).ok);  // nothing to dump before the freeze
  fr.trigger();
  record_cycles(fr, 20, 25);
  const auto path = dir_ / "trip" / "flight_recorder.csv";
  ASSERT_TRUE(fr.dump(path, columns).ok);

  const auto lines = read_lines(path);
  ASSERT_EQ(lines.size(), 2u + 8u);
  EXPECT_EQ(lines[0], "# flight_recorder trigger_after_cycle=19 post_trigger_records=3 records=8");
  EXPECT_EQ(lines[1], columns.header());
  std::vector<char> row(columns.max_row_chars());
  for (std::uint64_t i = 0; i < 8; ++i) {
    const std::string& line = lines[2 + i];
    // Column 2 is the cycle: 15..22 in order.
    const auto c1 = line.find(',');
    const auto c2 = line.find(',', c1 + 1);
    EXPECT_EQ(line.substr(c1 + 1, c2 - c1 - 1), std::to_string(15 + i));
    // And the whole row is the telemetry writer's row for that record.
    const std::size_t len = columns.format_row(at_cycle(15 + i), row);
    EXPECT_EQ(line + "\n", std::string(row.data(), len));
  }
}

auto parse(const std::string& yaml) {
  return rig::testing::read_section(
      yaml, "flight_recorder", [](config::Reader& r) { return read_flight_recorder_config(r); });
}

TEST(FlightRecorderConfig, DefaultsToTenSecondsWith50msAfterTheTrigger) {
  const auto p = parse("flight_recorder: {}\n");
  EXPECT_EQ(p.errors, "");
  EXPECT_DOUBLE_EQ(p.cfg.seconds, 10.0);
  EXPECT_DOUBLE_EQ(p.cfg.post_trigger_s, 0.05);
  const FlightRecorder fr(p.cfg, 1e-3);
  EXPECT_EQ(fr.capacity(), 10000u);
  EXPECT_EQ(fr.post_trigger_records(), 50u);
}

TEST(FlightRecorderConfig, SizesTheRingFromTheLoopPeriod) {
  const auto p = parse("flight_recorder: {seconds: 2, post_trigger_s: 0.5}\n");
  EXPECT_EQ(p.errors, "");
  const FlightRecorder fr(p.cfg, 0.5e-3);  // a 2 kHz loop
  EXPECT_EQ(fr.capacity(), 4000u);
  EXPECT_EQ(fr.post_trigger_records(), 1000u);
}

TEST(FlightRecorderConfig, RejectsAPostTriggerAsLongAsTheWindowAndUnknownKeys) {
  EXPECT_NE(parse("flight_recorder: {seconds: 1, post_trigger_s: 1}\n")
                .errors.find("flight_recorder.post_trigger_s"),
            std::string::npos);
  EXPECT_NE(parse("flight_recorder: {seconds: 0}\n").errors.find("flight_recorder.seconds"),
            std::string::npos);
  EXPECT_NE(parse("flight_recorder: {length_s: 3}\n").errors.find("length_s"), std::string::npos);
  EXPECT_THROW(FlightRecorder(4, 4), std::invalid_argument);
}

}  // namespace
}  // namespace rig::telemetry
