// Named test profiles over rigd serve's control socket: status lists the rig file's `tests:`,
// `start {"test": NAME}` runs that profile's references (checked against the profile's own
// formula), an unknown name is refused listing the known ones, and a
// profile's duration_s ends its test with the normal stop ramp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "serve_fixture.hpp"

namespace rig {
namespace {

using namespace serve_testing;

// The profiles added to the fixture's copy of config/sim.yaml (as in config/rigd.yaml).
constexpr const char* kTests = R"(tests:
  - name: sine_1500N_0.5Hz
    duration_s: 20
    channels:
      - name: force
        reference: {type: sine, amplitude: 1500, frequency_Hz: 0.5, soft_start: true}
  - name: step_1kN
    channels:
      - name: force
        reference: {type: tanh_step, amplitude: 1000, tau_s: 0.2, start_s: 1}
)";

// `step_1kN`: tanh_step, amplitude 1000 N, tau_s 0.2, start_s 1.
double step_1kN(double t_s) {
  return 500.0 * (1.0 + std::tanh((t_s - 1.0) / 0.2));
}

class ServeProfileTest : public ServeTest {
 protected:
  void SetUp() override {
    ServeTest::SetUp();
    with_rig_file([](std::string& yaml) { yaml.insert(yaml.find("\nhal:\n") + 1, kTests); });
  }
  // Edits the served file and restarts rigd serve on it.
  template <class Edit>
  void with_rig_file(Edit edit) {
    stop();
    std::ifstream in(dir_ / "rig.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string yaml = ss.str();
    edit(yaml);
    std::ofstream(dir_ / "rig.yaml") << yaml;
    start();
  }
  // The one-shot run's dwells (run.sequence low_s 0.1, high_s 0.3): the supply must be up
  // before a start, or its interlock (supply_Pa >= 4 MPa while running) trips.
  void pressurise(Client& c) {
    ASSERT_TRUE(ok(c.ask(cmd("hydraulics", ",\"level\":\"low\""))));
    std::this_thread::sleep_for(100ms);
    ASSERT_TRUE(ok(c.ask(cmd("hydraulics", ",\"level\":\"high\""))));
    std::this_thread::sleep_for(400ms);
    ASSERT_EQ(str(c.ask(cmd("status"))["state"]), "HYDRAULICS_HIGH");
  }
};

TEST_F(ServeProfileTest, StatusListsTheRigFilesTestsAndNoneRunsBeforeAStart) {
  Client c(socket_);
  const YAML::Node s = c.ask(cmd("status"));
  ASSERT_TRUE(ok(s)) << s;
  EXPECT_EQ(str(s["test"]), "default");
  ASSERT_TRUE(s["tests"].IsSequence()) << s;
  ASSERT_EQ(s["tests"].size(), 2u) << s;
  EXPECT_EQ(str(s["tests"][0]["name"]), "sine_1500N_0.5Hz");
  EXPECT_DOUBLE_EQ(s["tests"][0]["duration_s"].as<double>(), 20.0);
  EXPECT_EQ(str(s["tests"][1]["name"]), "step_1kN");
  EXPECT_TRUE(s["tests"][1]["duration_s"].IsNull()) << "no duration_s: runs until stopped";

  const Ran r = rigctl("status");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("sine_1500N_0.5Hz (20 s), step_1kN"), std::string::npos) << r.out;
}

TEST_F(ServeProfileTest, StartWithATestNameRunsThatProfilesReference) {
  Client c(socket_);
  pressurise(c);
  const YAML::Node started = c.ask(cmd("start", ",\"test\":\"step_1kN\""));
  ASSERT_TRUE(ok(started)) << started;
  EXPECT_EQ(str(started["state"]), "RUNNING");
  // Past the start's 0.5 s blend the reference is the profile's step; the channel's own 3 kN
  // 1 Hz sine would swing through +-3000 N over the same second.
  int seen = 0;
  const auto end = std::chrono::steady_clock::now() + 8s;
  while (seen < 10 && std::chrono::steady_clock::now() < end) {
    const YAML::Node s = c.ask(cmd("status"));
    ASSERT_EQ(str(s["state"]), "RUNNING") << s;
    EXPECT_EQ(str(s["test"]), "step_1kN");
    const double t = s["t_s"].as<double>();
    if (t > 0.6) {
      // Program time lags loop time by any skipped ticks: compare where the step is flat or
      // allow for 50 ms of lag on its edge. It may also lead the snapshot's t_s by a few
      // periods (the program advances by one period when it evaluates; 1 ms on the edge's
      // steepest part is ~5 N): allow 5 ms of lead.
      const double r = s["channels"][0]["reference"].as<double>();
      EXPECT_LE(r, step_1kN(t + 0.005) + 1e-6) << "t " << t;
      EXPECT_GE(r, step_1kN(t - 0.05) - 1e-6) << "t " << t;
      ++seen;
    }
    std::this_thread::sleep_for(200ms);
  }
  EXPECT_EQ(seen, 10) << "too few RUNNING snapshots after the blend";
  ASSERT_TRUE(ok(c.ask(cmd("stop"))));
  EXPECT_TRUE(wait_for_state(c, "HYDRAULICS_HIGH", 5000ms));
  EXPECT_EQ(str(c.ask(cmd("status"))["test"]), "step_1kN") << "the last start's test";
}

TEST_F(ServeProfileTest, UnknownTestNameIsRefusedListingTheKnownOnes) {
  Client c(socket_);
  pressurise(c);
  const YAML::Node r = c.ask(cmd("start", ",\"test\":\"sine_9kN\""));
  EXPECT_EQ(code(r), "bad_argument") << r;
  const std::string message = str(r["error"]["message"]);
  EXPECT_NE(message.find("sine_9kN"), std::string::npos) << message;
  EXPECT_NE(message.find("sine_1500N_0.5Hz, step_1kN"), std::string::npos) << message;
  EXPECT_EQ(str(c.ask(cmd("status"))["state"]), "HYDRAULICS_HIGH") << "nothing started";

  const Ran ctl = rigctl("start sine_9kN");
  EXPECT_EQ(ctl.code, 2);
  EXPECT_NE(ctl.err.find("unknown test 'sine_9kN'"), std::string::npos) << ctl.err;
}

// The same rig with the sine profile's duration cut to 0.8 s.
class ServeShortProfileTest : public ServeProfileTest {
 protected:
  void SetUp() override {
    ServeProfileTest::SetUp();
    with_rig_file([](std::string& yaml) {
      yaml.replace(yaml.find("duration_s: 20"), 14, "duration_s: 0.8");
    });
  }
};

TEST_F(ServeShortProfileTest, AProfilesDurationStopsTheTestByItself) {
  Client c(socket_);
  pressurise(c);
  ASSERT_TRUE(ok(c.ask(cmd("start", ",\"test\":\"sine_1500N_0.5Hz\""))));
  // 0.8 s of program time, then the stop ramp (run.fade_s 0.5 s or the stop rate): no stop sent.
  EXPECT_TRUE(wait_for_state(c, "HYDRAULICS_HIGH", 5000ms));
  const YAML::Node e = c.ask(cmd("events"));
  bool stopped = false;
  for (const auto& ev : e["events"]) {
    if (str(ev["kind"]) == "command_accepted" && str(ev["command"]) == "stop") stopped = true;
  }
  EXPECT_TRUE(stopped) << "the duration's stop is a normal, logged stop: " << e;
}

}  // namespace
}  // namespace rig
