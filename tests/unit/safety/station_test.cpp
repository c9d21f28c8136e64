// The station state machine of safety/station.hpp, driven through decide() without a loop: every
// documented transition, every refusal reason, the FAULT latch's only exit and the hydraulic
// power and loop state of each station state.
#include "safety/station.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>

namespace rig::safety {
namespace {

using ::testing::HasSubstr;

constexpr std::array kStates{
    StationState::safe,    StationState::hydraulics_low, StationState::hydraulics_high,
    StationState::running, StationState::stopping,       StationState::fault};
constexpr std::array kNonFault{StationState::safe, StationState::hydraulics_low,
                               StationState::hydraulics_high, StationState::running,
                               StationState::stopping};
constexpr std::array kCommands{
    Command::hydraulics_off, Command::hydraulics_low, Command::hydraulics_high,
    Command::start,          Command::hold,           Command::resume,
    Command::stop,           Command::reset};

Conditions healthy() {
  return {};
}
Conditions estop_open() {
  Conditions c;
  c.estop_closed = false;
  return c;
}
Conditions invalid_feedback() {
  Conditions c;
  c.feedbacks_valid = false;
  return c;
}
Conditions trip_present() {
  Conditions c;
  c.trip_conditions_clear = false;
  return c;
}
Conditions held() {
  Conditions c;
  c.held = true;
  return c;
}

void expect_accepted(StationState from, Command cmd, const Conditions& c, StationState to) {
  const Decision d = decide(from, cmd, c);
  EXPECT_TRUE(d.accepted) << name(from) << " + " << name(cmd) << ": " << d.reason;
  EXPECT_EQ(d.next, to) << name(from) << " + " << name(cmd) << " -> " << name(d.next);
  EXPECT_TRUE(d.reason.empty());
}

// A refusal leaves the state where it is and says why, with `why` in the sentence.
void expect_refused(StationState from, Command cmd, const Conditions& c, const char* why) {
  const Decision d = decide(from, cmd, c);
  EXPECT_FALSE(d.accepted) << name(from) << " + " << name(cmd) << " was accepted";
  EXPECT_EQ(d.next, from) << name(from) << " + " << name(cmd);
  EXPECT_THAT(std::string(d.reason), HasSubstr(why)) << name(from) << " + " << name(cmd);
}

TEST(Station, WalksTheDocumentedSequenceUpAndBackDown) {
  expect_accepted(StationState::safe, Command::hydraulics_low, healthy(),
                  StationState::hydraulics_low);
  expect_accepted(StationState::hydraulics_low, Command::hydraulics_high, healthy(),
                  StationState::hydraulics_high);
  expect_accepted(StationState::hydraulics_high, Command::start, healthy(), StationState::running);
  expect_accepted(StationState::running, Command::stop, healthy(), StationState::stopping);
  expect_accepted(StationState::hydraulics_high, Command::hydraulics_low, healthy(),
                  StationState::hydraulics_low);
  expect_accepted(StationState::hydraulics_low, Command::hydraulics_off, healthy(),
                  StationState::safe);
}

TEST(Station, HoldAndResumeStayInRunningAndToggleOnlyWithTheHeldFlag) {
  expect_accepted(StationState::running, Command::hold, healthy(), StationState::running);
  expect_accepted(StationState::running, Command::resume, held(), StationState::running);
  expect_refused(StationState::running, Command::hold, held(), "already held");
  expect_refused(StationState::running, Command::resume, healthy(), "not held");
}

TEST(Station, HoldResumeAndStopAreRefusedOutsideARunningTest) {
  for (const auto s : {StationState::safe, StationState::hydraulics_low,
                       StationState::hydraulics_high, StationState::stopping}) {
    expect_refused(s, Command::hold, healthy(), "no test is running");
    expect_refused(s, Command::resume, held(), "no test is running");
  }
  for (const auto s :
       {StationState::safe, StationState::hydraulics_low, StationState::hydraulics_high}) {
    expect_refused(s, Command::stop, healthy(), "no test is running");
  }
  expect_refused(StationState::stopping, Command::stop, healthy(), "already stopping");
}

TEST(Station, HydraulicsOffIsAcceptedFromEveryNonFaultStateWhateverTheConditions) {
  Conditions worst;
  worst.estop_closed = false;
  worst.feedbacks_valid = false;
  worst.trip_conditions_clear = false;
  worst.held = true;
  for (const auto s : kNonFault) {
    expect_accepted(s, Command::hydraulics_off, healthy(), StationState::safe);
    expect_accepted(s, Command::hydraulics_off, worst, StationState::safe);
  }
}

TEST(Station, PressurisingIsRefusedWhileTheEstopChainIsOpen) {
  expect_refused(StationState::safe, Command::hydraulics_low, estop_open(), "e-stop");
  expect_refused(StationState::hydraulics_low, Command::hydraulics_high, estop_open(), "e-stop");
  expect_refused(StationState::hydraulics_high, Command::start, estop_open(), "e-stop");
}

TEST(Station, PressurisingIsRefusedWhileAUsedFeedbackIsInvalid) {
  expect_refused(StationState::safe, Command::hydraulics_low, invalid_feedback(), "feedback");
  expect_refused(StationState::hydraulics_low, Command::hydraulics_high, invalid_feedback(),
                 "feedback");
  expect_refused(StationState::hydraulics_high, Command::start, invalid_feedback(), "feedback");
}

TEST(Station, StartIsRefusedWhileATripConditionIsPresent) {
  expect_refused(StationState::hydraulics_high, Command::start, trip_present(), "trip condition");
}

TEST(Station, StepsDownFromHighToLowButNotFromATest) {
  // Stepping down reduces the pressure: it is accepted with the loop healthy, not mid-test.
  expect_refused(StationState::running, Command::hydraulics_low, healthy(), "stop the test");
  expect_refused(StationState::stopping, Command::hydraulics_low, healthy(), "stop the test");
  expect_refused(StationState::hydraulics_low, Command::hydraulics_low, healthy(), "already low");
}

TEST(Station, HydraulicsHighNeedsLowFirstAndIsRefusedWhenAlreadyHigh) {
  expect_refused(StationState::safe, Command::hydraulics_high, healthy(), "low first");
  for (const auto s :
       {StationState::hydraulics_high, StationState::running, StationState::stopping}) {
    expect_refused(s, Command::hydraulics_high, healthy(), "already high");
  }
}

TEST(Station, StartNeedsHighHydraulics) {
  for (const auto s : {StationState::safe, StationState::hydraulics_low, StationState::running,
                       StationState::stopping}) {
    expect_refused(s, Command::start, healthy(), "hydraulics must be high");
  }
}

TEST(Station, ResetIsRefusedWhenTheStationIsNotFaulted) {
  for (const auto s : kNonFault) expect_refused(s, Command::reset, healthy(), "not faulted");
}

TEST(Station, ResetLeavesFaultOnlyToSafeAndOnlyWithEveryConditionClear) {
  expect_accepted(StationState::fault, Command::reset, healthy(), StationState::safe);
  expect_refused(StationState::fault, Command::reset, trip_present(), "trip condition");
  expect_refused(StationState::fault, Command::reset, estop_open(), "e-stop");
}

TEST(Station, FaultRefusesEveryCommandButReset) {
  for (const auto cmd : kCommands) {
    if (cmd == Command::reset) continue;
    expect_refused(StationState::fault, cmd, healthy(), "reset first");
    expect_refused(StationState::fault, cmd, held(), "reset first");
  }
}

// The invariants over every (state, command, conditions) combination: FAULT is never entered by
// a command, never left for anything but SAFE, and a refusal keeps the state and says why.
TEST(Station, NoCommandEverLeavesFaultForAPressurisedStateOrEntersFault) {
  for (const auto s : kStates) {
    for (const auto cmd : kCommands) {
      for (unsigned bits = 0; bits < 16; ++bits) {
        Conditions c;
        c.estop_closed = (bits & 1u) != 0;
        c.feedbacks_valid = (bits & 2u) != 0;
        c.trip_conditions_clear = (bits & 4u) != 0;
        c.held = (bits & 8u) != 0;
        const Decision d = decide(s, cmd, c);
        if (s == StationState::fault && d.accepted) {
          EXPECT_EQ(d.next, StationState::safe) << name(cmd);
          EXPECT_EQ(cmd, Command::reset);
          EXPECT_TRUE(c.estop_closed && c.trip_conditions_clear);
        }
        if (d.accepted) {
          EXPECT_NE(d.next, StationState::fault) << name(s) << " + " << name(cmd);
        } else {
          EXPECT_EQ(d.next, s);
          EXPECT_FALSE(d.reason.empty()) << name(s) << " + " << name(cmd);
        }
        // Anything that raises hydraulic power needs the e-stop chain closed and valid feedbacks.
        const bool raises = d.accepted && hydraulics_of(d.next) > hydraulics_of(s);
        if (raises) {
          EXPECT_TRUE(c.estop_closed) << name(s) << " + " << name(cmd);
          EXPECT_TRUE(c.feedbacks_valid) << name(s) << " + " << name(cmd);
        }
      }
    }
  }
}

TEST(Station, HydraulicPowerOfEachState) {
  EXPECT_EQ(hydraulics_of(StationState::safe), Hydraulics::off);
  EXPECT_EQ(hydraulics_of(StationState::hydraulics_low), Hydraulics::low);
  EXPECT_EQ(hydraulics_of(StationState::hydraulics_high), Hydraulics::high);
  EXPECT_EQ(hydraulics_of(StationState::running), Hydraulics::high);
  EXPECT_EQ(hydraulics_of(StationState::stopping), Hydraulics::high);
  EXPECT_EQ(hydraulics_of(StationState::fault), Hydraulics::off);
}

TEST(Station, LoopIsClosedExactlyWhilePressurisedAndNotFaulted) {
  EXPECT_FALSE(loop_closed(StationState::safe));
  EXPECT_TRUE(loop_closed(StationState::hydraulics_low));
  EXPECT_TRUE(loop_closed(StationState::hydraulics_high));
  EXPECT_TRUE(loop_closed(StationState::running));
  EXPECT_TRUE(loop_closed(StationState::stopping));
  EXPECT_FALSE(loop_closed(StationState::fault));
}

TEST(Station, StateAndCommandNamesAreTheDocumentedIdentifiers) {
  EXPECT_EQ(name(StationState::safe), "SAFE");
  EXPECT_EQ(name(StationState::hydraulics_low), "HYDRAULICS_LOW");
  EXPECT_EQ(name(StationState::fault), "FAULT");
  EXPECT_EQ(name(Command::hydraulics_low), "hydraulics_low");
  EXPECT_EQ(name(Command::start), "start");
}

}  // namespace
}  // namespace rig::safety
