// Retune by editing YAML, against a real `rigd serve` on the simulated rig: `reload` (and
// SIGHUP) re-read the file, `set` adds key=value; a broken edit changes nothing, gains change
// bumplessly while the test runs, and everything else is refused outside SAFE and applied in it.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "app/rig_host.hpp"
#include "serve_fixture.hpp"
#include "support/telemetry_table.hpp"

namespace rig {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using namespace serve_testing;

class ServeReloadTest : public ServeTest {
 protected:
  std::string file_text() const {
    std::ifstream in(dir_ / "rig.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  // Rewrites rig.yaml with `from` replaced by `to` (which must be there).
  void edit(const std::string& from, const std::string& to) {
    std::string yaml = file_text();
    const auto at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    yaml.replace(at, from.size(), to);
    std::ofstream(dir_ / "rig.yaml") << yaml;
  }
  fs::path session() const {
    for (const auto& e : fs::directory_iterator(dir_ / "runs")) return e.path();
    return {};
  }
  void walk_to_running(Client& c) {
    ASSERT_TRUE(ok(c.ask(cmd("hydraulics", ",\"level\":\"low\""))));
    std::this_thread::sleep_for(100ms);
    ASSERT_TRUE(ok(c.ask(cmd("hydraulics", ",\"level\":\"high\""))));
    std::this_thread::sleep_for(300ms);
    ASSERT_TRUE(ok(c.ask(cmd("start"))));
  }
  void walk_to_safe(Client& c) {
    ASSERT_TRUE(ok(c.ask(cmd("stop"))));
    ASSERT_TRUE(wait_for_state(c, "HYDRAULICS_HIGH", 5000ms));
    ASSERT_TRUE(ok(c.ask(cmd("hydraulics", ",\"level\":\"off\""))));
  }
};

TEST_F(ServeReloadTest, ABrokenFileIsRejectedWithItsLocationAndTheRunningConfigKeepsRunning) {
  Client c(socket_);
  const YAML::Node before = c.ask(cmd("status"));
  const std::string sha = str(before["applied"]["sha256"]);
  ASSERT_EQ(sha.size(), 64u);
  edit("kp: 0.0012", "kp: -0.5\n      kq: 1");  // out of range, and an unknown key
  const YAML::Node r = c.ask(cmd("reload"));
  ASSERT_FALSE(ok(r)) << r;
  EXPECT_EQ(code(r), "bad_argument");
  const std::string message = str(r["error"]["message"]);
  EXPECT_NE(message.find("running configuration is kept"), std::string::npos) << message;
  EXPECT_NE(message.find("rig.yaml:40:"), std::string::npos) << message;  // kp's line
  EXPECT_NE(message.find("kq"), std::string::npos) << message;
  // Through rigctl too: a failing exit and the errors on stderr.
  const Ran ran = rigctl("reload");
  EXPECT_NE(ran.code, 0);
  EXPECT_NE(ran.err.find("rig.yaml:40:"), std::string::npos) << ran.err << ran.out;

  std::this_thread::sleep_for(100ms);
  const YAML::Node after = c.ask(cmd("status"));
  EXPECT_EQ(str(after["applied"]["sha256"]), sha);
  EXPECT_EQ(str(after["applied"]["generation"]), "1");
  EXPECT_GT(after["loop"]["cycles"].as<double>(), before["loop"]["cycles"].as<double>());
  // The old configuration still operates the rig.
  ASSERT_TRUE(ok(c.ask(cmd("hydraulics", ",\"level\":\"low\"")))) << log_text();
  EXPECT_EQ(str(c.ask(cmd("status"))["fault"]["latched"]), "false");
}

TEST_F(ServeReloadTest, AGainEditWhileRunningRetunesWithoutAStepInTheValveCommand) {
  Client c(socket_);
  walk_to_running(c);
  std::this_thread::sleep_for(1500ms);  // past the soft start, tracking the 1 Hz sine
  const std::string sha = str(c.ask(cmd("status"))["applied"]["sha256"]);
  edit("kp: 0.0012", "kp: 0.0024");
  const YAML::Node r = c.ask(cmd("reload"));
  ASSERT_TRUE(ok(r)) << r << log_text();
  EXPECT_EQ(str(r["applied"]), "gains");
  EXPECT_NE(str(r["sha256"]), sha);
  const YAML::Node s = c.ask(cmd("status"));
  EXPECT_EQ(str(s["state"]), "RUNNING") << "a retune does not interrupt the test";
  EXPECT_EQ(str(s["applied"]["sha256"]), str(r["sha256"]));
  std::this_thread::sleep_for(500ms);
  walk_to_safe(c);
  ASSERT_EQ(stop(), 0) << log_text();

  const testing::TelemetryTable old_file = testing::read_telemetry(session() / "telemetry.csv");
  const testing::TelemetryTable new_file = testing::read_telemetry(session() / "telemetry-2.csv");
  EXPECT_EQ(old_file.config_sha256, sha);
  EXPECT_EQ(new_file.config_sha256, str(r["sha256"]));
  // Both files as one trace by cycle (the old file also holds the first cycles of the new
  // controller: the file switches a few cycles after the controller does).
  std::map<double, std::vector<double>> by_cycle;
  for (const auto* t : {&old_file, &new_file}) {
    for (const auto& row : t->rows) by_cycle[row[t->column("cycle")]] = row;
  }
  const std::size_t cyc = old_file.column("cycle"), u = old_file.column("force.valve_V"),
                    e = old_file.column("force.error_N"), p = old_file.column("force.p_V"),
                    state = old_file.column("state");
  std::vector<std::vector<double>> trace;
  for (const auto& [k, row] : by_cycle) trace.push_back(row);
  // The swap: the first cycle whose proportional term is the new kp times the error.
  const auto has_kp = [&](const std::vector<double>& row, double kp) {
    return std::abs(row[p] - kp * row[e]) <= 1e-9 + 1e-6 * std::abs(kp * row[e]);
  };
  std::size_t swap = 0;
  for (std::size_t i = 1; i < trace.size() && swap == 0; ++i) {
    if (std::abs(trace[i][e]) > 1e-2 && has_kp(trace[i], 0.0024)) swap = i;
  }
  ASSERT_GT(swap, 100u) << "no cycle with the new kp";
  ASSERT_EQ(trace[swap][cyc], trace[swap - 1][cyc] + 1) << "a gap in the recorded cycles";
  EXPECT_TRUE(has_kp(trace[swap - 1], 0.0012)) << "the cycle before the swap ran the old kp";
  EXPECT_EQ(trace[swap][state], trace[swap - 1][state]);
  // The bound (bumpless_test.cpp, pid.hpp): the swap's command step is at most the largest
  // cycle-to-cycle step of the 100 cycles before it plus the new kp's share of the error's
  // one-cycle change.
  double du_max = 0.0;
  for (std::size_t i = swap - 100; i < swap; ++i) {
    du_max = std::max(du_max, std::abs(trace[i][u] - trace[i - 1][u]));
  }
  const double bound = du_max + 0.0012 * std::abs(trace[swap][e] - trace[swap - 1][e]);
  std::printf(
      "bumpless retune on the served sim: |du| at the swap %.3g V, bound %.3g V "
      "(largest step of the 100 cycles before: %.3g V)\n",
      std::abs(trace[swap][u] - trace[swap - 1][u]), bound, du_max);
  EXPECT_LE(std::abs(trace[swap][u] - trace[swap - 1][u]), bound)
      << "u " << trace[swap - 1][u] << " -> " << trace[swap][u] << " at cycle " << trace[swap][cyc];
}

TEST_F(ServeReloadTest, ALimitEditIsRefusedOutsideSafeAndAppliedInSafe) {
  Client c(socket_);
  ASSERT_TRUE(ok(c.ask(cmd("hydraulics", ",\"level\":\"low\""))));
  edit("force_N: {lower: -12000, upper: 12000}", "force_N: {lower: -11000, upper: 11000}");
  YAML::Node r = c.ask(cmd("reload"));
  ASSERT_FALSE(ok(r)) << r;
  EXPECT_EQ(code(r), "refused");
  const std::string why = str(r["error"]["message"]);
  EXPECT_NE(why.find("needs SAFE state"), std::string::npos) << why;
  EXPECT_NE(why.find("HYDRAULICS_LOW"), std::string::npos) << why;
  EXPECT_NE(why.find("limits changed"), std::string::npos) << why;
  EXPECT_EQ(str(c.ask(cmd("status"))["state"]), "HYDRAULICS_LOW") << "nothing was interrupted";
  EXPECT_DOUBLE_EQ(c.ask(cmd("status"))["channels"][0]["limits"][0]["upper"].as<double>(), 12000);

  ASSERT_TRUE(ok(c.ask(cmd("hydraulics", ",\"level\":\"off\""))));
  r = c.ask(cmd("reload"));
  ASSERT_TRUE(ok(r)) << r << log_text();
  EXPECT_EQ(str(r["applied"]), "restart");
  const YAML::Node s = c.ask(cmd("status"));
  EXPECT_EQ(str(s["state"]), "SAFE");
  EXPECT_DOUBLE_EQ(s["channels"][0]["limits"][0]["upper"].as<double>(), 11000);
  EXPECT_EQ(str(s["applied"]["generation"]), "2");
  // The restarted loop cycles and operates.
  std::this_thread::sleep_for(100ms);
  EXPECT_GT(c.ask(cmd("status"))["loop"]["cycles"].as<double>(), 20.0);
  ASSERT_TRUE(ok(c.ask(cmd("hydraulics", ",\"level\":\"low\""))));
  // The change is in the event history (the socket's and events.jsonl), the refusal is not.
  const YAML::Node events = c.ask(cmd("events"));
  int applied = 0;
  for (const auto& e : events["events"]) {
    if (str(e["kind"]) != "config_applied") continue;
    ++applied;
    EXPECT_EQ(str(e["applied"]), "restart");
    EXPECT_EQ(str(e["sha256"]), str(r["sha256"]));
  }
  EXPECT_EQ(applied, 1) << events;
  ASSERT_EQ(stop(), 0) << log_text();
  EXPECT_EQ(testing::read_telemetry(session() / "telemetry-2.csv").config_sha256, str(r["sha256"]));
  std::ifstream jsonl(session() / "events.jsonl");
  std::string all((std::istreambuf_iterator<char>(jsonl)), std::istreambuf_iterator<char>());
  EXPECT_NE(all.find("\"kind\":\"config_applied\",\"via\":\"reload\",\"applied\":\"restart\""),
            std::string::npos)
      << all;
}

TEST_F(ServeReloadTest, ANewHalThatDoesNotOpenBringsThePreviousConfigurationBack) {
  // A valid file for the PCI-1716/PCI-1723 rig: it loads, but this machine has no such boards.
  std::ifstream in(RIG_SOURCE_DIR "/config/hardware/paper000-pci1716-pci1723.yaml");
  std::stringstream hw;
  hw << in.rdbuf();
  const std::string hal = hw.str().substr(hw.str().find("\nhal:\n"));
  std::string yaml = file_text();
  const auto at = yaml.find("\nhal:\n");
  const auto next = yaml.find("\n\n", at + 1);  // the sim hal block ends at a blank line
  ASSERT_NE(at, std::string::npos);
  yaml = yaml.substr(0, at) + hal + (next == std::string::npos ? "" : yaml.substr(next));
  std::ofstream(dir_ / "rig.yaml") << yaml;

  Client c(socket_);
  const std::string sha = str(c.ask(cmd("status"))["applied"]["sha256"]);
  const YAML::Node r = c.ask(cmd("reload"));
  ASSERT_FALSE(ok(r)) << r;
  EXPECT_EQ(code(r), "refused");
  const std::string message = str(r["error"]["message"]);
  EXPECT_NE(message.find("did not start"), std::string::npos) << message;
  EXPECT_NE(message.find("previous configuration runs again"), std::string::npos) << message;
  const YAML::Node s = c.ask(cmd("status"));
  EXPECT_EQ(str(s["backend"]), "sim");
  EXPECT_EQ(str(s["applied"]["sha256"]), sha);
  EXPECT_EQ(str(s["applied"]["generation"]), "1");
  ASSERT_TRUE(ok(c.ask(cmd("hydraulics", ",\"level\":\"low\"")))) << log_text();
  EXPECT_EQ(str(c.ask(cmd("status"))["fault"]["latched"]), "false");
}

TEST_F(ServeReloadTest, SetValidatesItsKeyAndValueAndRetunesLikeAnEdit) {
  Client c(socket_);
  Ran ran = rigctl("set controller.kp=0.002");
  ASSERT_EQ(ran.code, 0) << ran.err << log_text();
  YAML::Node s = c.ask(cmd("status"));
  ASSERT_EQ(s["applied"]["sets"].size(), 1u) << s;
  EXPECT_EQ(str(s["applied"]["sets"][0]), "channels.0.controller.kp=0.002");
  EXPECT_EQ(str(s["applied"]["generation"]), "2");

  YAML::Node r = c.ask(cmd("set", ",\"key\":\"channels.force.controller.kq\",\"value\":\"1\""));
  EXPECT_EQ(code(r), "bad_argument");
  EXPECT_NE(str(r["error"]["message"]).find("kq"), std::string::npos) << r;
  r = c.ask(cmd("set", ",\"key\":\"controller.ki\",\"value\":\"-1\""));
  EXPECT_EQ(code(r), "bad_argument") << r;
  r = c.ask(cmd("set", ",\"key\":\"controller.ki\""));
  EXPECT_EQ(code(r), "bad_argument") << r;
  s = c.ask(cmd("status"));
  EXPECT_EQ(s["applied"]["sets"].size(), 1u) << "refused sets are not kept";

  // A reload goes back to the file as written: the set is dropped.
  r = c.ask(cmd("reload"));
  ASSERT_TRUE(ok(r)) << r;
  EXPECT_EQ(str(r["applied"]), "gains");
  EXPECT_EQ(c.ask(cmd("status"))["applied"]["sets"].size(), 0u);
}

TEST_F(ServeReloadTest, SighupReloadsTheFile) {
  Client c(socket_);
  const std::string sha = str(c.ask(cmd("status"))["applied"]["sha256"]);
  edit("ki: 0.03", "ki: 0.02");
  ::kill(pid_, SIGHUP);
  std::string now = sha;
  for (int i = 0; i < 100 && now == sha; ++i) {
    std::this_thread::sleep_for(20ms);
    now = str(c.ask(cmd("status"))["applied"]["sha256"]);
  }
  EXPECT_NE(now, sha) << log_text();
  EXPECT_NE(log_text().find("SIGHUP"), std::string::npos);
}

TEST(SetKey, ChannelNamesBecomeIndicesAndABareKeyMeansTheOnlyChannel) {
  using app::resolve_set_key;
  EXPECT_EQ(resolve_set_key("controller.kp", {"force"}).path, "channels.0.controller.kp");
  EXPECT_EQ(resolve_set_key("channels.load.controller.kp", {"main", "load"}).path,
            "channels.1.controller.kp");
  EXPECT_EQ(resolve_set_key("channels.1.controller.kp", {"main", "load"}).path,
            "channels.1.controller.kp");
  EXPECT_EQ(resolve_set_key("loop.period_s", {"main", "load"}).path, "loop.period_s");
  const auto ambiguous = resolve_set_key("controller.kp", {"main", "load"});
  EXPECT_TRUE(ambiguous.path.empty());
  EXPECT_NE(ambiguous.error.find("main, load"), std::string::npos) << ambiguous.error;
  EXPECT_FALSE(resolve_set_key("", {"force"}).error.empty());
  EXPECT_FALSE(resolve_set_key("channels", {"force"}).error.empty());
}

}  // namespace
}  // namespace rig
