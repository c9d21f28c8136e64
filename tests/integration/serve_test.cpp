// rigd serve's control socket and rigctl, against a real `rigd serve` process on the simulated
// rig (config/sim.yaml on the real clock) with its socket and telemetry in a temporary folder.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/control_protocol.hpp"
#include "app/control_server.hpp"
#include "serve_fixture.hpp"
#include "support/as_unprivileged.hpp"

namespace rig {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

using namespace serve_testing;

TEST_F(ServeTest, StatusReportsStateLoopStatsChannelsAndLimits) {
  Client c(socket_);
  ASSERT_TRUE(c.connected());
  const YAML::Node first = c.ask("{\"v\":1,\"id\":\"q1\",\"cmd\":\"status\"}");
  ASSERT_TRUE(ok(first)) << first;
  EXPECT_EQ(str(first["v"]), "1");
  EXPECT_EQ(str(first["id"]), "q1");
  EXPECT_EQ(str(first["state"]), "SAFE");
  EXPECT_EQ(str(first["fault"]["latched"]), "false");
  EXPECT_EQ(str(first["backend"]), "sim");
  ASSERT_EQ(first["channels"].size(), 1u);
  EXPECT_EQ(str(first["channels"][0]["name"]), "force");
  EXPECT_EQ(str(first["channels"][0]["controller"]), "pid");
  EXPECT_EQ(str(first["channels"][0]["controlled"]), "force");
  // config/sim.yaml commissions five limits on the channel; the force interlock among them.
  const YAML::Node limits = first["channels"][0]["limits"];
  ASSERT_EQ(limits.size(), 5u);
  EXPECT_EQ(str(limits[0]["quantity"]), "force_N");
  EXPECT_DOUBLE_EQ(limits[0]["upper"].as<double>(), 12000.0);
  EXPECT_DOUBLE_EQ(first["period_s"].as<double>(), 1e-3);
  // The loop runs on the real clock: every millisecond between the two snapshots is a cycle
  // run or a tick skipped (overrun policy skip). Snapshots are published every 20 cycles.
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(200ms);
  const YAML::Node second = c.ask(cmd("status"));
  const double elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto ticks = [](const YAML::Node& s) {
    return s["loop"]["cycles"].as<double>() + s["loop"]["skipped_ticks"].as<double>();
  };
  EXPECT_NEAR(ticks(second) - ticks(first), elapsed_ms, 0.2 * elapsed_ms + 25.0);
  EXPECT_GE(second["loop"]["latency_us"]["max"].as<double>(),
            second["loop"]["latency_us"]["p99"].as<double>());
  EXPECT_GE(second["loop"]["latency_us"]["p99"].as<double>(),
            second["loop"]["latency_us"]["p50"].as<double>());
}

TEST_F(ServeTest, OperatorSessionThroughTheSocketWalksTheStationStates) {
  Client c(socket_);
  ASSERT_TRUE(c.connected());
  YAML::Node r = c.ask(cmd("hydraulics", ",\"level\":\"low\""));
  ASSERT_TRUE(ok(r)) << r;
  EXPECT_EQ(str(r["from"]), "SAFE");
  EXPECT_EQ(str(r["state"]), "HYDRAULICS_LOW");
  std::this_thread::sleep_for(100ms);
  r = c.ask(cmd("hydraulics", ",\"level\":\"high\""));
  ASSERT_TRUE(ok(r)) << r;
  EXPECT_EQ(str(r["state"]), "HYDRAULICS_HIGH");
  std::this_thread::sleep_for(300ms);
  r = c.ask(cmd("start"));
  ASSERT_TRUE(ok(r)) << r;
  EXPECT_EQ(str(r["state"]), "RUNNING");
  std::this_thread::sleep_for(400ms);
  r = c.ask(cmd("status"));
  EXPECT_EQ(str(r["state"]), "RUNNING");
  EXPECT_GT(r["t_s"].as<double>(), 0.25);  // test time runs from the start
  r = c.ask(cmd("stop"));
  ASSERT_TRUE(ok(r)) << r;
  EXPECT_EQ(str(r["state"]), "STOPPING");
  EXPECT_TRUE(wait_for_state(c, "HYDRAULICS_HIGH", 5000ms));
  r = c.ask(cmd("hydraulics", ",\"level\":\"off\""));
  ASSERT_TRUE(ok(r)) << r;
  EXPECT_EQ(str(r["state"]), "SAFE");
  EXPECT_EQ(str(c.ask(cmd("status"))["fault"]["latched"]), "false");
}

TEST_F(ServeTest, StartInSafeIsRefusedWithTheSupervisorsReason) {
  Client c(socket_);
  const YAML::Node r = c.ask(cmd("start"));
  EXPECT_FALSE(ok(r));
  EXPECT_EQ(code(r), "refused");
  EXPECT_NE(str(r["error"]["message"]).find("SAFE"), std::string::npos) << r;
  EXPECT_EQ(str(c.ask(cmd("status"))["state"]), "SAFE");
}

TEST_F(ServeTest, BadJsonIsAnsweredAndTheConnectionSurvives) {
  Client c(socket_);
  EXPECT_EQ(code(c.ask("{\"v\":1,\"cmd\":")), "bad_json");
  EXPECT_EQ(code(c.ask("[1,2,3]")), "bad_json");  // JSON, but not an object
  EXPECT_EQ(code(c.ask("{\"v\":2,\"id\":1,\"cmd\":\"status\"}")), "bad_argument");
  EXPECT_EQ(code(c.ask(cmd("hydraulics", ",\"level\":\"max\""))), "bad_argument");
  const YAML::Node r = c.ask(cmd("status"));
  EXPECT_TRUE(ok(r));
  EXPECT_EQ(str(r["id"]), "7");
}

TEST_F(ServeTest, UnknownCommandEchoesTheIdAndNamesTheKnownOnes) {
  Client c(socket_);
  const YAML::Node r = c.ask("{\"v\":1,\"id\":{\"n\":[1,\"x\"]},\"cmd\":\"launch\"}");
  EXPECT_EQ(code(r), "unknown_command");
  EXPECT_EQ(str(r["id"]["n"][1]), "x");
  EXPECT_NE(str(r["error"]["message"]).find("reload, set"), std::string::npos) << r;
}

TEST_F(ServeTest, UnprivilegedPeerMayWatchButNotMoveTheActuator) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to have a peer of another uid";
  const std::string socket = socket_;
  const std::string seen = testing::as_unprivileged([&socket] {
    Client c(socket);
    if (!c.connected()) return std::string("no connection");
    const YAML::Node h = c.ask(cmd("hydraulics", ",\"level\":\"low\""));
    const YAML::Node s = c.ask(cmd("status"));
    const YAML::Node stop = c.ask(cmd("stop"));  // safe, so anyone may ask (SAFE refuses it)
    return code(h) + " " + str(s["state"]) + " " + code(stop);
  });
  EXPECT_EQ(seen, "unauthorised SAFE refused");
  Client root(socket_);
  EXPECT_EQ(str(root.ask(cmd("status"))["state"]), "SAFE");  // nothing moved
}

TEST_F(ServeTest, SubscriberThatHangsUpMidStreamDisturbsNoOne) {
  Client a(socket_);
  Client b(socket_);
  const std::string sub = ",\"signals\":[\"force\",\"reference\",\"force.valve\"],\"rate_Hz\":100";
  ASSERT_TRUE(ok(a.ask(cmd("subscribe", sub))));
  const YAML::Node ack = b.ask(cmd("subscribe", sub));
  ASSERT_TRUE(ok(ack)) << ack;
  EXPECT_DOUBLE_EQ(ack["rate_Hz"].as<double>(), 100.0);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(a.line().has_value());
  a.close();  // mid-stream
  const auto t0 = std::chrono::steady_clock::now();
  int lines = 0;
  double last_t = -1e9;
  bool increasing = true;
  while (std::chrono::steady_clock::now() - t0 < 500ms) {
    const auto l = b.line(1000ms);
    ASSERT_TRUE(l.has_value());
    const YAML::Node u = YAML::Load(*l);
    ASSERT_TRUE(u["values"]["force"]) << *l;
    ASSERT_TRUE(u["values"]["force.valve"]) << *l;
    EXPECT_EQ(str(u["state"]), "SAFE");
    increasing = increasing && u["t_s"].as<double>() > last_t;
    last_t = u["t_s"].as<double>();
    ++lines;
  }
  // 100 Hz for 0.5 s, less the start-up of the reading.
  EXPECT_GT(lines, 30);
  EXPECT_LT(lines, 80);
  EXPECT_TRUE(increasing);
  Client c(socket_);
  const YAML::Node s = c.ask(cmd("status"));
  EXPECT_EQ(str(s["state"]), "SAFE");
  EXPECT_EQ(str(s["fault"]["latched"]), "false");
}

TEST_F(ServeTest, EventsListTheCommandsAndFollowStreamsNewOnes) {
  Client op(socket_);
  ASSERT_TRUE(ok(op.ask(cmd("hydraulics", ",\"level\":\"low\""))));
  Client watcher(socket_);
  std::this_thread::sleep_for(100ms);  // the event log's writer thread hands events on
  const YAML::Node r = watcher.ask(cmd("events", ",\"follow\":true"));
  ASSERT_TRUE(ok(r)) << r;
  bool saw_low = false;
  for (const auto& e : r["events"]) {
    saw_low =
        saw_low || (str(e["kind"]) == "command_accepted" && str(e["command"]) == "hydraulics_low");
  }
  EXPECT_TRUE(saw_low);
  ASSERT_TRUE(ok(op.ask(cmd("hydraulics", ",\"level\":\"off\""))));
  bool saw_off = false;
  for (int i = 0; i < 10 && !saw_off; ++i) {
    const auto l = watcher.line(2000ms);
    ASSERT_TRUE(l.has_value());
    const YAML::Node e = YAML::Load(*l)["event"];
    saw_off = str(e["kind"]) == "command_accepted" && str(e["command"]) == "hydraulics_off";
  }
  EXPECT_TRUE(saw_off);
}

TEST_F(ServeTest, SigtermEndsInSafeWithExitZeroAndTheRecordOnDisk) {
  Client c(socket_);
  ASSERT_TRUE(ok(c.ask(cmd("hydraulics", ",\"level\":\"low\""))));
  EXPECT_EQ(stop(), 0);
  EXPECT_FALSE(fs::exists(socket_));
  const auto runs = dir_ / "runs";
  ASSERT_TRUE(fs::exists(runs));
  int sessions = 0;
  for (const auto& d : fs::directory_iterator(runs)) {
    ++sessions;
    EXPECT_TRUE(fs::exists(d.path() / "telemetry.csv"));
    std::ifstream ev(d.path() / "events.jsonl");
    std::stringstream ss;
    ss << ev.rdbuf();
    // The signal depressurised the rig the orderly way: hydraulics_off accepted, SAFE.
    EXPECT_NE(ss.str().find("\"command\":\"hydraulics_off\""), std::string::npos) << ss.str();
  }
  EXPECT_EQ(sessions, 1);
  EXPECT_NE(log_text().find("outputs safe"), std::string::npos);
}

TEST_F(ServeTest, RigctlScriptedOperatorSession) {
  auto r = rigctl("status");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("SAFE"), std::string::npos);
  EXPECT_NE(r.out.find("pid"), std::string::npos);  // the channel table
  r = rigctl("start");
  EXPECT_EQ(r.code, 2);  // refused in SAFE
  EXPECT_NE(r.err.find("refused"), std::string::npos);
  r = rigctl("hydraulics low");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("SAFE -> HYDRAULICS_LOW"), std::string::npos) << r.out;
  std::this_thread::sleep_for(100ms);
  r = rigctl("hydraulics high");
  EXPECT_EQ(r.code, 0) << r.err;
  std::this_thread::sleep_for(300ms);
  r = rigctl("start");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("RUNNING"), std::string::npos);
  r = rigctl("watch force,reference --rate 20 --duration 0.5");
  EXPECT_EQ(r.code, 0) << r.err;
  int updates = 0;
  std::istringstream lines(r.out);
  for (std::string l; std::getline(lines, l);) {
    if (l.find("RUNNING") != std::string::npos && l.find("force=") != std::string::npos &&
        l.find("reference=") != std::string::npos) {
      ++updates;
    }
  }
  EXPECT_GE(updates, 5) << r.out;  // 20 Hz for 0.5 s
  EXPECT_LE(updates, 12) << r.out;
  r = rigctl("--json stop");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(ok(YAML::Load(r.out))) << r.out;
  r = rigctl("reset");
  EXPECT_EQ(r.code, 2);  // nothing to reset: not faulted
  EXPECT_NE(r.err.find("not faulted"), std::string::npos) << r.err;
  r = rigctl("hydraulics sideways");
  EXPECT_EQ(r.code, 1);
  const auto gone = RIG_BINARY_DIR "/src/app/rigctl --socket " + (dir_ / "nope.sock").string() +
                    " status 2>" + (dir_ / "err").string();
  const int status = std::system(gone.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 3);
  std::ifstream err(dir_ / "err");
  std::stringstream ss;
  ss << err.rdbuf();
  EXPECT_NE(ss.str().find("nope.sock"), std::string::npos);
  EXPECT_NE(ss.str().find("rigd serve"), std::string::npos);
}

TEST(ControlProtocol, RepliesAreOneLineAndKeepStringsIntact) {
  telemetry::JsonWriter w;
  w.begin_object().field("msg", std::string_view("a \"quoted\" word,\n two  spaces"));
  w.key("list").begin_array().value(1.5).value(std::string_view("x y")).end_array().end_object();
  const std::string line = app::protocol::ok_reply("\"id 1\"", app::protocol::members(w));
  ASSERT_EQ(line.find('\n'), line.size() - 1);  // one line, newline-terminated
  const YAML::Node back = YAML::Load(line);
  EXPECT_EQ(back["id"].as<std::string>(), "id 1");
  EXPECT_EQ(back["msg"].as<std::string>(), "a \"quoted\" word,\n two  spaces");
  EXPECT_EQ(back["list"][1].as<std::string>(), "x y");
  EXPECT_EQ(line.find(": "), std::string::npos);  // no insignificant whitespace
}

TEST(ControlProtocol, IdsOfEveryJsonTypeComeBackAsSent) {
  for (const std::string id :
       {"7", "-3", "2.5", "\"abc\"", "\"12\"", "true", "null", "[1,\"a\"]", "{\"k\":false}"}) {
    const auto p = app::protocol::parse_request("{\"v\":1,\"id\":" + id + ",\"cmd\":\"status\"}");
    ASSERT_TRUE(p.request.has_value()) << id;
    EXPECT_EQ(p.request->id_json, id);
  }
  EXPECT_TRUE(app::protocol::parse_request("\"just a string\"").error.has_value());
  EXPECT_TRUE(app::protocol::parse_request("{\"v\":1}").error.has_value());  // no cmd
}

// The live-retune seam, in process: a registered handler answers its command, the other
// off-RT command still says not_implemented.
TEST(ControlServer, RegisteredHandlerAnswersItsCommand) {
  struct Discard final : safety::EventSink {
    bool push(const safety::Event&) noexcept override { return true; }
  } discard;
  app::ServeBridge bridge(discard, 1e-3, 1);
  app::EventFeed feed;
  app::ControlServer server(bridge, feed, {}, {});
  app::ServeConfig config;
  config.socket_path = (fs::temp_directory_path() / "rigd_handler_test.sock").string();
  ASSERT_TRUE(server.open(config).ok);
  std::string seen_key;
  server.on("set", [&seen_key](const YAML::Node& request) {
    seen_key = request["key"].as<std::string>();
    return app::ControlServer::HandlerResult{true, ",\"applied\":true", {}, {}};
  });
  std::atomic<bool> running{true};
  std::thread t([&] { server.run([&] { return running.load(); }); });
  {
    Client c(config.socket_path);
    const YAML::Node r = c.ask(cmd("set", ",\"key\":\"channels.0.controller.kp\",\"value\":\"1\""));
    EXPECT_TRUE(ok(r)) << r;
    EXPECT_EQ(str(r["applied"]), "true");
    EXPECT_EQ(code(c.ask(cmd("reload"))), "not_implemented");
  }
  running = false;
  t.join();
  server.close();
  EXPECT_EQ(seen_key, "channels.0.controller.kp");
  EXPECT_FALSE(fs::exists(config.socket_path));
}

// rigd serve that cannot start: its exit code and what it says, with the rig file's text.
struct Refusal {
  int code;
  std::string err;
  bool session_made;  // a session folder was created under run.out_dir
};
Refusal serve_refusal(const std::string& name, const std::string& serve_yaml) {
  const fs::path dir = fs::temp_directory_path() / ("rigd_serve_refusal_" + name);
  fs::create_directories(dir);
  std::ifstream in(RIG_SOURCE_DIR "/config/sim.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string yaml = ss.str();
  const auto at = yaml.find("plant: rigs/");
  yaml.replace(at, 12, "plant: " RIG_SOURCE_DIR "/config/rigs/");
  // A refused start may already have made its session folder: keep it out of the checkout.
  const std::string out_key = "out_dir: runs/latest";
  yaml.replace(yaml.find(out_key), out_key.size(), "out_dir: " + (dir / "runs").string());
  std::ofstream(dir / "rig.yaml") << yaml << "\nserve:\n" << serve_yaml;
  const std::string command = RIG_BINARY_DIR "/src/app/rigd serve --config " +
                              (dir / "rig.yaml").string() + " 2>" + (dir / "err").string();
  const int status = std::system(command.c_str());
  std::ifstream err(dir / "err");
  std::stringstream es;
  es << err.rdbuf();
  const bool session = fs::exists(dir / "runs");
  fs::remove_all(dir);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, es.str(), session};
}

TEST(ServeStartup, AMissingGroupIsAnErrorNamingIt) {
  const auto sock = (fs::temp_directory_path() / "rigd_serve_refusal.sock").string();
  const Refusal r = serve_refusal(
      "group", "  socket: {path: " + sock + ", operators_group: no-such-group-rigd}\n");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no-such-group-rigd"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(sock));
  EXPECT_FALSE(r.session_made) << "the socket is checked before the session folder is made";
}

TEST(ServeStartup, AMissingConfigFileIsAnErrorNamingIt) {
  const fs::path missing = fs::temp_directory_path() / "rigd_serve_no_such_file.yaml";
  const fs::path err = fs::temp_directory_path() / "rigd_serve_no_such_file.err";
  const std::string command =
      RIG_BINARY_DIR "/src/app/rigd serve --config " + missing.string() + " 2>" + err.string();
  const int status = std::system(command.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove(err);
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 2);
  EXPECT_NE(text.str().find(missing.string() + ": cannot open file"), std::string::npos)
      << text.str();
}

TEST(ServeStartup, BadServeKeysAreConfigErrorsWithTheirLocation) {
  const Refusal r = serve_refusal("keys", "  socket: {mode: \"0999\"}\n  log_lvl: info\n");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("rig.yaml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("serve.socket.mode"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("log_lvl"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace rig
