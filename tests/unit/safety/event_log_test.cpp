#include "safety/event_log.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace rig::safety {
namespace {

class EventLogFile : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/rig_events_XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    path_ = dir_ / "run" / "events.jsonl";  // the writer creates run/
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::vector<std::string> lines() const {
    std::ifstream in(path_);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }
  // JSON is YAML: yaml-cpp parses each line back.
  std::vector<YAML::Node> parsed() const {
    std::vector<YAML::Node> out;
    for (const auto& l : lines()) out.push_back(YAML::Load(l));
    return out;
  }

  std::filesystem::path dir_;
  std::filesystem::path path_;
  const std::vector<std::string> names_{"main", "far_end"};
};

std::set<std::string> keys_of(const YAML::Node& n) {
  std::set<std::string> k;
  for (const auto& kv : n) k.insert(kv.first.as<std::string>());
  return k;
}

std::set<std::string> common_plus(std::initializer_list<std::string> extra) {
  std::set<std::string> k{"t_s", "cycle", "kind", "channel", "channel_name"};
  k.insert(extra);
  return k;
}

Event make(EventKind kind, std::uint64_t cycle) {
  Event e;
  e.kind = kind;
  e.cycle = cycle;
  e.t_s = static_cast<double>(cycle) * 1e-3;
  return e;
}

TEST_F(EventLogFile, WritesOneParsableLineWithTheFieldsOfEachKind) {
  EventLog log(64);
  EventLogWriter writer;
  ASSERT_TRUE(writer.start(log, path_, names_).ok);

  Event trip = make(EventKind::limit_tripped, 7);
  trip.t_s = 0.1 + 0.2;  // 0.30000000000000004: only a shortest-round-trip format keeps it
  trip.channel = 1;
  trip.quantity = Quantity::supply;
  trip.value = 2.1e7;
  trip.limit = 2.0e7;
  trip.action = Action::interlock;
  Event rearm = make(EventKind::limit_rearmed, 8);
  rearm.quantity = Quantity::force;
  rearm.value = -1234.5;
  Event invalid = make(EventKind::signal_invalid, 9);
  invalid.quantity = Quantity::position;
  invalid.fault = Fault::stuck;  // value left NaN
  Event valid = make(EventKind::signal_valid, 10);
  valid.quantity = Quantity::position;
  Event latched = make(EventKind::fault_latched, 11);
  latched.code = FaultCode::limit;
  latched.quantity = Quantity::force;
  latched.value = 5.5e4;
  latched.limit = 5e4;
  latched.action = Action::power_off;
  Event stall = make(EventKind::fault_latched, 12);
  stall.code = FaultCode::rt_stall;
  stall.value = std::numeric_limits<double>::infinity();
  Event changed = make(EventKind::state_changed, 13);
  changed.from = StationState::running;
  changed.to = StationState::fault;
  Event accepted = make(EventKind::command_accepted, 14);
  accepted.command = Command::reset;
  accepted.from = StationState::fault;
  accepted.to = StationState::safe;
  Event refused = make(EventKind::command_refused, 15);
  refused.command = Command::start;
  refused.from = StationState::safe;
  refused.reason = "hydraulics \"off\"";
  refused.channel = 3;  // beyond the name table

  for (const Event& e : {trip, rearm, invalid, valid, latched, stall, changed, accepted, refused}) {
    ASSERT_TRUE(log.push(e));
  }
  writer.stop();
  const auto n = parsed();
  ASSERT_EQ(n.size(), 9u);

  EXPECT_EQ(keys_of(n[0]), common_plus({"quantity", "value", "limit", "action"}));
  EXPECT_EQ(n[0]["kind"].as<std::string>(), "limit_tripped");
  EXPECT_EQ(n[0]["t_s"].as<double>(), 0.1 + 0.2);
  EXPECT_EQ(n[0]["cycle"].as<std::uint64_t>(), 7u);
  EXPECT_EQ(n[0]["channel"].as<int>(), 1);
  EXPECT_EQ(n[0]["channel_name"].as<std::string>(), "far_end");
  EXPECT_EQ(n[0]["quantity"].as<std::string>(), "supply");
  EXPECT_EQ(n[0]["value"].as<double>(), 2.1e7);
  EXPECT_EQ(n[0]["limit"].as<double>(), 2.0e7);
  EXPECT_EQ(n[0]["action"].as<std::string>(), "interlock");

  EXPECT_EQ(keys_of(n[1]), common_plus({"quantity", "value"}));
  EXPECT_EQ(n[1]["channel_name"].as<std::string>(), "main");
  EXPECT_EQ(n[1]["value"].as<double>(), -1234.5);

  EXPECT_EQ(keys_of(n[2]), common_plus({"quantity", "fault", "value"}));
  EXPECT_EQ(n[2]["fault"].as<std::string>(), "stuck");
  EXPECT_TRUE(n[2]["value"].IsNull());  // NaN

  EXPECT_EQ(keys_of(n[3]), common_plus({"quantity"}));
  EXPECT_EQ(n[3]["quantity"].as<std::string>(), "position");

  EXPECT_EQ(keys_of(n[4]), common_plus({"code", "quantity", "value", "limit", "action"}));
  EXPECT_EQ(n[4]["code"].as<std::string>(), "limit");
  EXPECT_EQ(n[4]["action"].as<std::string>(), "power_off");
  EXPECT_EQ(n[4]["limit"].as<double>(), 5e4);

  // A stall concerns no quantity; infinity is not JSON either.
  EXPECT_EQ(keys_of(n[5]), common_plus({"code", "value", "limit", "action"}));
  EXPECT_EQ(n[5]["code"].as<std::string>(), "rt_stall");
  EXPECT_TRUE(n[5]["value"].IsNull());
  EXPECT_TRUE(n[5]["limit"].IsNull());

  EXPECT_EQ(keys_of(n[6]), common_plus({"from", "to"}));
  EXPECT_EQ(n[6]["from"].as<std::string>(), "RUNNING");
  EXPECT_EQ(n[6]["to"].as<std::string>(), "FAULT");

  EXPECT_EQ(keys_of(n[7]), common_plus({"command", "from", "to"}));
  EXPECT_EQ(n[7]["command"].as<std::string>(), "reset");
  EXPECT_EQ(n[7]["to"].as<std::string>(), "SAFE");

  EXPECT_EQ(keys_of(n[8]), common_plus({"command", "from", "reason"}));
  EXPECT_EQ(n[8]["reason"].as<std::string>(), "hydraulics \"off\"");
  EXPECT_EQ(n[8]["channel"].as<int>(), 3);
  EXPECT_EQ(n[8]["channel_name"].as<std::string>(), "");

  const auto kept = writer.events();
  ASSERT_EQ(kept.size(), 9u);
  EXPECT_EQ(kept[4].code, FaultCode::limit);
  EXPECT_EQ(kept[8].reason, refused.reason);
}

TEST_F(EventLogFile, StopWritesEveryEventPushedBeforeIt) {
  constexpr std::uint64_t kPushes = 20000;
  EventLog log(256);  // much smaller than the burst: the writer must keep up or count drops
  EventLogWriter writer;
  ASSERT_TRUE(writer.start(log, path_, names_).ok);
  std::vector<std::uint64_t> accepted;
  accepted.reserve(kPushes);
  std::thread rt([&] {
    for (std::uint64_t c = 0; c < kPushes; ++c) {
      if (log.push(make(EventKind::state_changed, c))) accepted.push_back(c);
      if (c % 64 == 0) std::this_thread::yield();
    }
  });
  rt.join();
  writer.stop();
  EXPECT_EQ(accepted.size() + log.dropped(), kPushes);
  std::vector<std::uint64_t> written;
  for (const auto& n : parsed()) written.push_back(n["cycle"].as<std::uint64_t>());
  EXPECT_EQ(written, accepted);  // every accepted event, in push order, nothing else
  // Kept by default: every one, the same as the file.
  std::vector<std::uint64_t> kept;
  for (const auto& e : writer.events()) kept.push_back(e.cycle);
  EXPECT_EQ(kept, accepted);
  EXPECT_EQ(writer.events_not_kept(), 0u);
}

TEST_F(EventLogFile, KeepsOnlyTheFirstEventsUnderManyButWritesThemAll) {
  constexpr std::uint64_t kPushes = 20000;
  constexpr std::size_t kKeep = 100;
  EventLog log(256);
  EventLogWriter writer(kKeep);
  ASSERT_TRUE(writer.start(log, path_, names_).ok);
  std::vector<std::uint64_t> accepted;
  std::thread rt([&] {
    for (std::uint64_t c = 0; c < kPushes; ++c) {
      if (log.push(make(EventKind::limit_tripped, c))) accepted.push_back(c);
      if (c % 64 == 0) std::this_thread::yield();
    }
  });
  rt.join();
  writer.stop();
  ASSERT_GT(accepted.size(), kKeep);  // the ring takes far more than 100 of 20000
  const auto kept = writer.events();
  ASSERT_EQ(kept.size(), kKeep);
  for (std::size_t i = 0; i < kKeep; ++i) EXPECT_EQ(kept[i].cycle, accepted[i]) << i;
  EXPECT_EQ(writer.events_not_kept(), accepted.size() - kKeep);
  EXPECT_EQ(lines().size(), accepted.size());  // the file is not bounded by the keep
}

TEST_F(EventLogFile, KeepingNoneStillWritesAndCallsBackForEveryEvent) {
  EventLog log(64);
  EventLogWriter writer(0);
  std::uint64_t seen = 0;
  ASSERT_TRUE(writer.start(log, path_, names_, [&](const Event&) { ++seen; }).ok);
  for (std::uint64_t c = 0; c < 50; ++c) ASSERT_TRUE(log.push(make(EventKind::signal_valid, c)));
  writer.stop();
  EXPECT_TRUE(writer.events().empty());
  EXPECT_EQ(writer.events_not_kept(), 50u);
  EXPECT_EQ(seen, 50u);
  EXPECT_EQ(lines().size(), 50u);
}

TEST_F(EventLogFile, NotesAreWrittenAfterTheEventsBeforeThemAndNeverKeptOrCalledBack) {
  EventLog log(64);
  EventLogWriter writer;
  std::uint64_t seen = 0;
  ASSERT_TRUE(writer.start(log, path_, names_, [&](const Event&) { ++seen; }).ok);
  ASSERT_TRUE(log.push(make(EventKind::state_changed, 1)));
  // Wait until the writer has drained the first event, so the note comes after it in the file.
  for (int i = 0; i < 2000 && writer.events().empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(writer.events().size(), 1u);
  writer.note(R"({"kind":"config_applied","applied":"gains","generation":2})");
  writer.note(R"({"kind":"config_applied","applied":"restart","generation":3})");
  writer.stop();  // the notes given before stop() are on disk after it
  const auto nodes = parsed();
  ASSERT_EQ(nodes.size(), 3u);
  EXPECT_EQ(nodes[0]["cycle"].as<std::uint64_t>(), 1u);
  EXPECT_EQ(nodes[1]["applied"].as<std::string>(), "gains");
  EXPECT_EQ(nodes[2]["generation"].as<int>(), 3);
  EXPECT_EQ(writer.events().size(), 1u);
  EXPECT_EQ(seen, 1u);
}

TEST(EventLog, CountsEventsThatFindTheRingFull) {
  EventLog log(3);  // rounded up to 4 slots
  EXPECT_EQ(log.capacity(), 4u);
  for (std::uint64_t c = 0; c < 4; ++c) EXPECT_TRUE(log.push(make(EventKind::signal_valid, c)));
  EXPECT_FALSE(log.push(make(EventKind::signal_valid, 4)));
  EXPECT_FALSE(log.push(make(EventKind::signal_valid, 5)));
  EXPECT_EQ(log.dropped(), 2u);
  Event e;
  ASSERT_TRUE(log.pop(e));
  EXPECT_EQ(e.cycle, 0u);  // the oldest stays; the newest were dropped
  EXPECT_TRUE(log.push(make(EventKind::signal_valid, 6)));
  EXPECT_EQ(log.dropped(), 2u);
}

TEST_F(EventLogFile, CallbackSeesEachEventInOrderAfterItsLineIsOnDisk) {
  EventLog log(64);
  EventLogWriter writer;
  std::vector<std::uint64_t> seen;
  std::vector<std::size_t> lines_on_disk;
  ASSERT_TRUE(writer
                  .start(log, path_, names_,
                         [&](const Event& e) {
                           seen.push_back(e.cycle);
                           lines_on_disk.push_back(lines().size());
                         })
                  .ok);
  for (std::uint64_t c = 100; c < 105; ++c) ASSERT_TRUE(log.push(make(EventKind::signal_valid, c)));
  writer.stop();
  EXPECT_EQ(seen, (std::vector<std::uint64_t>{100, 101, 102, 103, 104}));
  for (std::size_t i = 0; i < lines_on_disk.size(); ++i) EXPECT_GE(lines_on_disk[i], i + 1);
}

TEST_F(EventLogFile, StartFailsForAnUnwritablePath) {
  EventLog log(8);
  EventLogWriter writer;
  std::ofstream(dir_ / "file") << "x";
  EXPECT_FALSE(writer.start(log, dir_ / "file" / "events.jsonl", names_).ok);
  EXPECT_FALSE(writer.running());
}

}  // namespace
}  // namespace rig::safety
