// The one-shot run's operator sequence (rt/run_sequence.hpp) played against the real station
// state machine (safety::decide) in 1 ms loop time: which command comes when, and how a refusal,
// a fault, finish() and an over-long hold end the run.
#include "rt/run_sequence.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <vector>

#include "safety/station.hpp"

namespace rig::rt {
namespace {

using safety::Command;
using safety::StationState;

constexpr double kDt = 1e-3;

struct Issued {
  double t_s;
  Command command;
  bool accepted;
};

// A station for the sequence to drive: commands are judged by decide() under `conditions`,
// program time runs from the start while RUNNING or STOPPING, and a stop ramp takes stop_s.
struct Station {
  explicit Station(const SequencePlan& plan) : seq(plan) {}
  RunSequence seq;
  StationState state = StationState::safe;
  safety::Conditions conditions;
  bool held = false;
  double program_s = 0.0;
  double stop_s = 0.05;
  double stopping_since = -1.0;
  std::vector<Issued> issued;
  std::vector<StationState> state_at;  // state after each cycle
  std::uint64_t k = 0;
  // Called before each cycle's next(): lets a test change the station (fault, hold, finish).
  std::function<void(Station&, double)> before = [](Station&, double) {};

  [[nodiscard]] double t() const { return static_cast<double>(k) * kDt; }

  void cycle() {
    const double t_s = t();
    before(*this, t_s);
    conditions.held = held;
    if (const auto c = seq.next(t_s, program_s, state, held)) {
      const auto d = safety::decide(state, *c, conditions);
      issued.push_back({t_s, *c, d.accepted});
      if (d.accepted) {
        if (*c == Command::start) program_s = 0.0;
        if (*c == Command::stop) stopping_since = t_s;
        if (*c == Command::hold) held = true;
        if (*c == Command::resume) held = false;
        state = d.next;
      } else {
        seq.refused();
      }
    }
    if (state == StationState::stopping && t_s - stopping_since >= stop_s) {
      state = StationState::hydraulics_high;  // the supervisor's stop_finished()
    }
    if ((state == StationState::running && !held) || state == StationState::stopping) {
      program_s += kDt;
    }
    state_at.push_back(state);
    ++k;
  }
  // Runs until the sequence is done (or a safety bound); returns the cycles run.
  std::uint64_t run(std::uint64_t max_cycles = 100000) {
    while (!seq.done() && k < max_cycles) cycle();
    return k;
  }
  [[nodiscard]] std::optional<Issued> first(Command c) const {
    for (const auto& i : issued) {
      if (i.command == c) return i;
    }
    return std::nullopt;
  }
  [[nodiscard]] bool ever(Command c) const { return first(c).has_value(); }
};

SequencePlan plan() {
  SequencePlan p;
  p.low_s = 0.1;
  p.high_s = 0.3;
  p.duration_s = 1.0;
  p.post_fault_s = 0.1;
  p.hold_timeout_s = 0.5;
  return p;
}

// The first cycle time at or after `t`, within loop-time rounding.
void expect_first_cycle_at(double actual, double t) {
  EXPECT_GE(actual, t - 1e-9);
  EXPECT_LT(actual, t + kDt + 1e-9);
}

TEST(RunSequence, PlaysTheCommandsAtThePlannedTimes) {
  Station s(plan());
  s.run();
  ASSERT_TRUE(s.seq.done());
  std::vector<Command> order;
  for (const auto& i : s.issued) {
    EXPECT_TRUE(i.accepted) << safety::name(i.command) << " at " << i.t_s;
    order.push_back(i.command);
  }
  EXPECT_EQ(order, (std::vector<Command>{Command::hydraulics_low, Command::hydraulics_high,
                                         Command::start, Command::stop, Command::hydraulics_low,
                                         Command::hydraulics_off}));
  ASSERT_EQ(s.issued.size(), 6u);
  EXPECT_EQ(s.issued[0].t_s, 0.0);
  expect_first_cycle_at(s.issued[1].t_s, 0.1);  // low_s
  expect_first_cycle_at(s.issued[2].t_s, 0.4);  // low_s + high_s
  EXPECT_DOUBLE_EQ(s.seq.start_s(), 0.4);
  // Stop once the program has run duration_s: 1 s after the start.
  expect_first_cycle_at(s.issued[3].t_s, s.issued[2].t_s + 1.0);
  // Down to low in the cycle after the stop ramp ends (stop_s = 0.05), off low_s later.
  EXPECT_GT(s.issued[4].t_s, s.issued[3].t_s + 0.05 - 1e-9);
  EXPECT_LE(s.issued[4].t_s, s.issued[3].t_s + 0.05 + 2 * kDt + 1e-9);
  expect_first_cycle_at(s.issued[5].t_s, s.issued[4].t_s + 0.1);
  EXPECT_EQ(s.state, StationState::safe);
}

TEST(RunSequence, IsDoneOnlyOnceBackInSafeAndThenIssuesNothing) {
  Station s(plan());
  s.run();
  ASSERT_TRUE(s.seq.done());
  ASSERT_FALSE(s.issued.empty());
  // Done in the cycle after hydraulics_off, not in the one that issued it.
  EXPECT_NEAR(s.t() - kDt, s.issued.back().t_s + kDt, 1e-9);
  for (int i = 0; i < 100; ++i) {
    EXPECT_FALSE(s.seq.next(s.t() + i * kDt, 99.0, StationState::hydraulics_high, false));
  }
}

TEST(RunSequence, ARefusedCommandEndsTheRunDepressurised) {
  Station s(plan());
  // The feedback goes invalid before hydraulics high: that command is refused.
  s.before = [](Station& st, double t) {
    if (t >= 0.05) st.conditions.feedbacks_valid = false;
  };
  s.run();
  ASSERT_TRUE(s.seq.done());
  const auto high = s.first(Command::hydraulics_high);
  ASSERT_TRUE(high);
  EXPECT_FALSE(high->accepted);
  EXPECT_FALSE(s.ever(Command::start));
  EXPECT_EQ(s.issued.back().command, Command::hydraulics_off);
  EXPECT_TRUE(s.issued.back().accepted);
  EXPECT_EQ(s.state, StationState::safe);
}

TEST(RunSequence, ARefusedStartEndsTheRunDepressurised) {
  Station s(plan());
  s.before = [](Station& st, double t) {
    if (t >= 0.2) st.conditions.trip_conditions_clear = false;
  };
  s.run();
  ASSERT_TRUE(s.seq.done());
  const auto start = s.first(Command::start);
  ASSERT_TRUE(start);
  EXPECT_FALSE(start->accepted);
  EXPECT_EQ(s.issued.back().command, Command::hydraulics_off);
  EXPECT_EQ(s.state, StationState::safe);
}

TEST(RunSequence, AFaultEndsTheRunPostFaultSAfterTheFault) {
  Station s(plan());
  constexpr double kFaultAt = 0.7;
  s.before = [](Station& st, double t) {
    if (t >= kFaultAt - 1e-9 && st.state != StationState::fault) st.state = StationState::fault;
  };
  s.run();
  ASSERT_TRUE(s.seq.done());
  // Done in the first cycle at or after the fault + post_fault_s, not before.
  expect_first_cycle_at(s.t() - kDt, kFaultAt + 0.1);
  for (const auto& i : s.issued) EXPECT_LT(i.t_s, kFaultAt) << safety::name(i.command);
  EXPECT_FALSE(s.ever(Command::stop));
}

TEST(RunSequence, AFaultBeforeTheStartAlsoEndsTheRun) {
  Station s(plan());
  s.before = [](Station& st, double t) {
    if (t >= 0.15 - 1e-9) st.state = StationState::fault;
  };
  s.run();
  ASSERT_TRUE(s.seq.done());
  expect_first_cycle_at(s.t() - kDt, 0.25);
  EXPECT_FALSE(s.ever(Command::start));
}

TEST(RunSequence, FinishBeforeTheStartDepressurisesWithoutStarting) {
  Station s(plan());
  s.before = [](Station& st, double t) {
    if (t >= 0.25 - 1e-9) st.seq.finish();
  };
  s.run();
  ASSERT_TRUE(s.seq.done());
  EXPECT_FALSE(s.ever(Command::start));
  EXPECT_FALSE(s.ever(Command::stop));
  const auto off = s.first(Command::hydraulics_off);
  ASSERT_TRUE(off);
  expect_first_cycle_at(off->t_s, 0.25);
  EXPECT_EQ(s.state, StationState::safe);
  EXPECT_LT(s.t(), 0.3);  // it did not wait for the planned start
}

TEST(RunSequence, FinishBeforeTheFirstCycleEndsWithoutPressurising) {
  Station s(plan());
  s.seq.finish();
  s.run();
  EXPECT_TRUE(s.seq.done());
  EXPECT_FALSE(s.ever(Command::hydraulics_low));
  EXPECT_FALSE(s.ever(Command::hydraulics_high));
  EXPECT_EQ(s.state, StationState::safe);
}

TEST(RunSequence, FinishDuringTheTestStopsItTheOrderlyWay) {
  Station s(plan());
  s.before = [](Station& st, double t) {
    if (t >= 0.6 - 1e-9) st.seq.finish();
  };
  s.run();
  ASSERT_TRUE(s.seq.done());
  const auto stop = s.first(Command::stop);
  ASSERT_TRUE(stop);
  expect_first_cycle_at(stop->t_s, 0.6);  // long before the program's duration
  std::vector<Command> after;
  for (const auto& i : s.issued) {
    if (i.t_s > stop->t_s) after.push_back(i.command);
  }
  EXPECT_EQ(after, (std::vector<Command>{Command::hydraulics_low, Command::hydraulics_off}));
  EXPECT_EQ(s.state, StationState::safe);
}

TEST(RunSequence, AHoldLongerThanTheTimeoutStopsTheTest) {
  Station s(plan());
  constexpr double kHoldAt = 0.6;  // program time 0.2 of 1.0
  s.before = [](Station& st, double t) {
    if (t >= kHoldAt - 1e-9 && st.state == StationState::running) st.held = true;
  };
  s.run();
  ASSERT_TRUE(s.seq.done());
  const auto stop = s.first(Command::stop);
  ASSERT_TRUE(stop);
  expect_first_cycle_at(stop->t_s, kHoldAt + 0.5);  // hold_timeout_s
  EXPECT_EQ(s.state, StationState::safe);
}

TEST(RunSequence, AHoldShorterThanTheTimeoutDoesNotStopAndEachHoldIsTimedAfresh) {
  Station s(plan());
  // Two holds of 0.4 s (timeout 0.5 s) with a released stretch between them.
  s.before = [](Station& st, double t) {
    if (st.state != StationState::running) return;
    st.held = (t >= 0.5 && t < 0.9) || (t >= 1.0 && t < 1.4);
  };
  s.run();
  ASSERT_TRUE(s.seq.done());
  const auto stop = s.first(Command::stop);
  ASSERT_TRUE(stop);
  // Program time stood still for 0.8 s of holds: the stop comes when it reaches 1.0 s.
  expect_first_cycle_at(stop->t_s, 0.4 + 1.0 + 0.8);
}

}  // namespace
}  // namespace rig::rt
