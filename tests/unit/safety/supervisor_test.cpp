// The safety supervisor (safety/supervisor.hpp) driven cycle by cycle without a loop: validity
// marking and its events, the invalid-feedback and e-stop trips, graded limit actions, the fault
// latch and its reset, and the events of operator commands.
#include "safety/supervisor.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace rig::safety {
namespace {

using ::testing::HasSubstr;

class VectorSink final : public EventSink {
 public:
  VectorSink() { events.reserve(1024); }
  bool push(const Event& e) noexcept override {
    events.push_back(e);
    return true;
  }
  [[nodiscard]] std::vector<Event> of(EventKind k) const {
    std::vector<Event> out;
    for (const auto& e : events) {
      if (e.kind == k) out.push_back(e);
    }
    return out;
  }
  std::vector<Event> events;
};

constexpr std::size_t idx(Signal s) {
  return static_cast<std::size_t>(s);
}
constexpr std::uint32_t bit(Signal s) {
  return 1u << static_cast<unsigned>(s);
}

LimitSpec limit(Quantity q, double lower, double upper, Action a, double hysteresis = 0.0) {
  LimitSpec s;
  s.quantity = q;
  s.lower = lower;
  s.upper = upper;
  s.action = a;
  s.hysteresis = hysteresis;
  s.when = ActiveWhen::always;
  return s;
}

// One channel whose controller closes the loop on force.
ChannelSafety force_channel(std::vector<LimitSpec> limits = {}) {
  ChannelSafety c;
  c.limits = std::move(limits);
  c.used_signals = bit(Signal::force);
  return c;
}

struct Rig {
  explicit Rig(std::vector<ChannelSafety> channels) : sup(std::move(channels), &sink) {}
  VectorSink sink;
  Supervisor sup;
  Sample y{};
  std::uint64_t k = 0;

  Stamp now() const { return {static_cast<double>(k) * 1e-3, k}; }
  // One cycle's validate() with this->y (the HAL's verdicts in y.ch[].fault are restored first,
  // as a fresh read would deliver them).
  void validate(std::array<Fault, kSignalCount> hal = {}) {
    y.ch[0].fault = hal;
    sup.validate(y, 1e-3, now());
    ++k;
  }
  Action measured(double force, double tracking_error = 0.0) {
    y.ch[0].force_N = force;
    return sup.check_measured(0, y.ch[0], tracking_error, now());
  }
  Decision command(Command c, bool revoked = false) { return sup.request(c, now(), revoked); }
  // Walks the station up to `target` through accepted commands.
  void go_to(StationState target) {
    const std::array<std::pair<StationState, Command>, 4> path{
        {{StationState::hydraulics_low, Command::hydraulics_low},
         {StationState::hydraulics_high, Command::hydraulics_high},
         {StationState::running, Command::start},
         {StationState::stopping, Command::stop}}};
    for (const auto& [state, cmd] : path) {
      if (sup.state() == target) return;
      ASSERT_TRUE(command(cmd).accepted) << name(cmd);
      ASSERT_EQ(sup.state(), state);
    }
  }
};

// ---- validity ----

TEST(Supervisor, ValidateMarksAnInvalidSignalInTheSample) {
  Rig r({force_channel()});
  r.y.ch[0].force_N = std::nan("");
  r.validate();
  EXPECT_EQ(r.y.ch[0].fault[idx(Signal::force)], Fault::non_finite);
  EXPECT_FALSE(r.y.ch[0].valid(Signal::force));
  EXPECT_TRUE(r.y.ch[0].valid(Signal::position));
  EXPECT_FALSE(r.sup.feedbacks_valid());
}

TEST(Supervisor, SignalValidityEventsAreEmittedOncePerChange) {
  Rig r({force_channel()});
  for (int i = 0; i < 3; ++i) r.validate();
  EXPECT_TRUE(r.sink.events.empty());

  r.y.ch[0].position_m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 5; ++i) r.validate();
  auto invalid = r.sink.of(EventKind::signal_invalid);
  ASSERT_EQ(invalid.size(), 1u);
  EXPECT_EQ(invalid[0].quantity, Quantity::position);
  EXPECT_EQ(invalid[0].fault, Fault::non_finite);
  EXPECT_EQ(invalid[0].channel, 0u);
  EXPECT_EQ(invalid[0].cycle, 3u);

  // A different fault of the same signal is a change worth reporting.
  r.y.ch[0].position_m = 0.01;
  std::array<Fault, kSignalCount> hal{};
  hal[idx(Signal::position)] = Fault::saturated;
  for (int i = 0; i < 4; ++i) r.validate(hal);
  invalid = r.sink.of(EventKind::signal_invalid);
  ASSERT_EQ(invalid.size(), 2u);
  EXPECT_EQ(invalid[1].fault, Fault::saturated);

  for (int i = 0; i < 5; ++i) r.validate();
  const auto valid = r.sink.of(EventKind::signal_valid);
  ASSERT_EQ(valid.size(), 1u);
  EXPECT_EQ(valid[0].quantity, Quantity::position);
  EXPECT_EQ(valid[0].cycle, 12u);
  EXPECT_TRUE(r.y.ch[0].valid(Signal::position));
}

TEST(Supervisor, MissingSignalsProduceNoEventsAndStayMarkedMissing) {
  Rig r({force_channel()});
  std::array<Fault, kSignalCount> hal{};
  hal[idx(Signal::far_end_position)] = Fault::missing;
  hal[idx(Signal::return_line)] = Fault::missing;
  r.y.ch[0].far_end_position_m = std::nan("");  // whatever an unwired input reads
  for (int i = 0; i < 10; ++i) {
    r.validate(hal);
    EXPECT_EQ(r.y.ch[0].fault[idx(Signal::far_end_position)], Fault::missing);
  }
  EXPECT_TRUE(r.sink.events.empty());
  EXPECT_TRUE(r.sup.feedbacks_valid());
}

TEST(Supervisor, ValidityChecksOfTheChannelConfigurationAreApplied) {
  ChannelSafety c = force_channel();
  c.validity[idx(Signal::supply)].stuck_cycles = 4;
  Rig r({c});
  r.y.ch[0].supply_Pa = 2.0e7;
  for (int i = 0; i < 3; ++i) r.validate();
  EXPECT_TRUE(r.y.ch[0].valid(Signal::supply));
  r.validate();
  EXPECT_EQ(r.y.ch[0].fault[idx(Signal::supply)], Fault::stuck);
  ASSERT_EQ(r.sink.of(EventKind::signal_invalid).size(), 1u);
  EXPECT_EQ(r.sink.of(EventKind::signal_invalid)[0].quantity, Quantity::supply);
}

TEST(Supervisor, AnInvalidUsedFeedbackInSafeOnlyBlocksPressurising) {
  Rig r({force_channel()});
  r.y.ch[0].force_N = std::nan("");
  for (int i = 0; i < 3; ++i) r.validate();
  EXPECT_EQ(r.sup.state(), StationState::safe);
  EXPECT_FALSE(r.sup.interlock().faulted());
  EXPECT_TRUE(r.sink.of(EventKind::fault_latched).empty());

  const Decision d = r.command(Command::hydraulics_low);
  EXPECT_FALSE(d.accepted);
  EXPECT_THAT(std::string(d.reason), HasSubstr("feedback"));
  EXPECT_EQ(r.sup.state(), StationState::safe);

  r.y.ch[0].force_N = 1.0;
  r.validate();
  EXPECT_TRUE(r.command(Command::hydraulics_low).accepted);
}

TEST(Supervisor, AnInvalidUsedFeedbackTripsInTheSameCycleWhileTheLoopIsClosed) {
  for (const auto state : {StationState::hydraulics_low, StationState::hydraulics_high,
                           StationState::running, StationState::stopping}) {
    Rig r({force_channel()});
    r.validate();
    r.go_to(state);
    r.y.ch[0].force_N = std::nan("");
    r.validate();
    EXPECT_EQ(r.sup.state(), StationState::fault) << name(state);
    ASSERT_TRUE(r.sup.interlock().faulted());
    const Trip& t = r.sup.interlock().first_trip();
    EXPECT_EQ(t.code, FaultCode::invalid_feedback);
    EXPECT_EQ(t.quantity, Quantity::force);
    EXPECT_EQ(t.channel, 0u);
    const auto latched = r.sink.of(EventKind::fault_latched);
    ASSERT_EQ(latched.size(), 1u);
    EXPECT_EQ(latched[0].code, FaultCode::invalid_feedback);
    EXPECT_EQ(latched[0].quantity, Quantity::force);
  }
}

TEST(Supervisor, AnInvalidSignalTheControllerDoesNotUseDoesNotTrip) {
  Rig r({force_channel()});
  r.validate();
  r.go_to(StationState::running);
  r.y.ch[0].pressure_b_Pa = std::nan("");
  for (int i = 0; i < 5; ++i) r.validate();
  EXPECT_EQ(r.sup.state(), StationState::running);
  EXPECT_TRUE(r.sup.feedbacks_valid());
  EXPECT_EQ(r.sink.of(EventKind::signal_invalid).size(), 1u);
}

TEST(Supervisor, AnInvalidFeedbackOfASecondChannelTripsWithThatChannel) {
  ChannelSafety position;
  position.used_signals = bit(Signal::position);
  Rig r({force_channel(), position});
  r.validate();
  r.go_to(StationState::hydraulics_low);
  r.y.ch[1].position_m = std::nan("");
  r.validate();
  ASSERT_EQ(r.sup.state(), StationState::fault);
  EXPECT_EQ(r.sup.interlock().first_trip().channel, 1u);
  EXPECT_EQ(r.sup.interlock().first_trip().quantity, Quantity::position);
}

TEST(Supervisor, AnOpenEstopChainTripsWithPowerOffInEveryState) {
  for (const auto state :
       {StationState::safe, StationState::hydraulics_low, StationState::hydraulics_high,
        StationState::running, StationState::stopping}) {
    Rig r({force_channel()});
    r.validate();
    r.go_to(state);
    r.y.inputs.estop_closed = false;
    r.validate();
    EXPECT_EQ(r.sup.state(), StationState::fault) << name(state);
    const Trip& t = r.sup.interlock().first_trip();
    EXPECT_EQ(t.code, FaultCode::estop_open);
    EXPECT_EQ(t.action, Action::power_off);
    const auto latched = r.sink.of(EventKind::fault_latched);
    ASSERT_EQ(latched.size(), 1u);
    EXPECT_EQ(latched[0].code, FaultCode::estop_open);
    EXPECT_EQ(latched[0].action, Action::power_off);
  }
}

TEST(Supervisor, ResetIsRefusedWhileTheEstopChainIsOpenAndAcceptedOnceItCloses) {
  Rig r({force_channel()});
  r.y.inputs.estop_closed = false;
  r.validate();
  ASSERT_EQ(r.sup.state(), StationState::fault);
  const Decision d = r.command(Command::reset);
  EXPECT_FALSE(d.accepted);
  EXPECT_THAT(std::string(d.reason), HasSubstr("e-stop"));
  r.y.inputs.estop_closed = true;
  r.validate();
  EXPECT_TRUE(r.command(Command::reset).accepted);
  EXPECT_EQ(r.sup.state(), StationState::safe);
  EXPECT_FALSE(r.sup.interlock().faulted());
}

// ---- limits ----

TEST(Supervisor, IndicateHoldAndStopTripButDoNotFault) {
  for (const auto a : {Action::indicate, Action::hold, Action::stop}) {
    Rig r({force_channel({limit(Quantity::force, -100.0, 100.0, a)})});
    r.validate();
    r.go_to(StationState::running);
    EXPECT_EQ(r.measured(150.0), a) << name(a);
    EXPECT_EQ(r.sup.state(), StationState::running) << name(a);
    EXPECT_FALSE(r.sup.interlock().faulted());
    const auto tripped = r.sink.of(EventKind::limit_tripped);
    ASSERT_EQ(tripped.size(), 1u);
    EXPECT_EQ(tripped[0].action, a);
    EXPECT_EQ(tripped[0].quantity, Quantity::force);
    EXPECT_EQ(tripped[0].value, 150.0);
    EXPECT_EQ(tripped[0].limit, 100.0);
    EXPECT_TRUE(r.sink.of(EventKind::fault_latched).empty());
  }
}

TEST(Supervisor, CheckMeasuredReturnsTheMostSevereActionOfTheCycle) {
  Rig r({force_channel({limit(Quantity::force, -100.0, 100.0, Action::indicate),
                        limit(Quantity::force, -200.0, 200.0, Action::stop),
                        limit(Quantity::force, -150.0, 150.0, Action::hold)})});
  r.validate();
  r.go_to(StationState::running);
  EXPECT_EQ(r.measured(50.0), Action::none);
  EXPECT_EQ(r.measured(250.0), Action::stop);
  EXPECT_EQ(r.sink.of(EventKind::limit_tripped).size(), 3u);
}

TEST(Supervisor, AnInterlockLimitLatchesFaultWithQuantityValueAndLimit) {
  Rig r({force_channel({limit(Quantity::force, -100.0, 100.0, Action::indicate),
                        limit(Quantity::force, -500.0, 500.0, Action::interlock)})});
  r.validate();
  r.go_to(StationState::running);
  EXPECT_EQ(r.measured(-612.5), Action::interlock);
  EXPECT_EQ(r.sup.state(), StationState::fault);
  const auto latched = r.sink.of(EventKind::fault_latched);
  ASSERT_EQ(latched.size(), 1u);
  EXPECT_EQ(latched[0].code, FaultCode::limit);
  EXPECT_EQ(latched[0].quantity, Quantity::force);
  EXPECT_EQ(latched[0].value, -612.5);
  EXPECT_EQ(latched[0].limit, -500.0);
  EXPECT_EQ(latched[0].action, Action::interlock);
  EXPECT_EQ(r.sup.interlock().first_trip().limit, -500.0);
}

TEST(Supervisor, APowerOffLimitLatchesFaultWithPowerOff) {
  Rig r({force_channel({limit(Quantity::pressure_a, 0.0, 2.1e7, Action::power_off)})});
  r.validate();
  r.go_to(StationState::hydraulics_high);
  r.y.ch[0].pressure_a_Pa = 2.5e7;
  EXPECT_EQ(r.measured(0.0), Action::power_off);
  EXPECT_EQ(r.sup.state(), StationState::fault);
  EXPECT_EQ(r.sup.interlock().first_trip().action, Action::power_off);
  EXPECT_EQ(r.sup.interlock().first_trip().quantity, Quantity::pressure_a);
}

TEST(Supervisor, CheckCommandWatchesValveAndDriveSpeedAndReturnsTheWorse) {
  Rig r({force_channel({limit(Quantity::valve_command, -9.0, 9.0, Action::interlock),
                        limit(Quantity::drive_speed, -300.0, 300.0, Action::indicate)})});
  r.validate();
  r.go_to(StationState::running);
  ChannelCommand u;
  u.valve_V = 5.0;
  u.drive_speed_radps = 400.0;
  EXPECT_EQ(r.sup.check_command(0, u, r.now()), Action::indicate);
  EXPECT_EQ(r.sup.state(), StationState::running);
  u.valve_V = 9.5;
  EXPECT_EQ(r.sup.check_command(0, u, r.now()), Action::interlock);
  EXPECT_EQ(r.sup.state(), StationState::fault);
  const auto latched = r.sink.of(EventKind::fault_latched);
  ASSERT_EQ(latched.size(), 1u);
  EXPECT_EQ(latched[0].quantity, Quantity::valve_command);
  EXPECT_EQ(latched[0].value, 9.5);
  EXPECT_EQ(latched[0].limit, 9.0);
}

TEST(Supervisor, VelocityAndTrackingErrorLimitsAreChecked) {
  LimitSpec error = limit(Quantity::tracking_error, -10.0, 10.0, Action::hold);
  error.when = ActiveWhen::running;
  Rig r({force_channel({limit(Quantity::velocity, -0.5, 0.5, Action::indicate), error})});
  r.validate();
  r.go_to(StationState::hydraulics_high);
  r.y.ch[0].velocity_mps = 0.7;
  EXPECT_EQ(r.measured(0.0, 50.0), Action::indicate);  // tracking error inactive until RUNNING
  ASSERT_TRUE(r.command(Command::start).accepted);
  EXPECT_EQ(r.measured(0.0, 50.0), Action::hold);
}

TEST(Supervisor, AnInvalidSignalIsNotLimitChecked) {
  Rig r({force_channel({limit(Quantity::position, -0.1, 0.1, Action::interlock)})});
  r.y.ch[0].position_m = 0.5;
  std::array<Fault, kSignalCount> hal{};
  hal[idx(Signal::position)] = Fault::above_range;
  r.validate(hal);
  EXPECT_EQ(r.measured(0.0), Action::none);
  EXPECT_EQ(r.sup.state(), StationState::safe);
  r.validate();
  EXPECT_EQ(r.measured(0.0), Action::interlock);
}

TEST(Supervisor, ALatchedFaultingDetectorBlocksResetUntilItRearms) {
  // Re-arm band [-80, 80].
  Rig r({force_channel({limit(Quantity::force, -100.0, 100.0, Action::interlock, 20.0)})});
  r.validate();
  r.go_to(StationState::running);
  ASSERT_EQ(r.measured(120.0), Action::interlock);
  ASSERT_EQ(r.sup.state(), StationState::fault);

  Decision d = r.command(Command::reset);
  EXPECT_FALSE(d.accepted);
  EXPECT_THAT(std::string(d.reason), HasSubstr("trip condition"));

  (void)r.measured(90.0);  // inside the limits, not yet inside the re-arm band
  EXPECT_TRUE(r.sink.of(EventKind::limit_rearmed).empty());
  EXPECT_FALSE(r.command(Command::reset).accepted);
  EXPECT_EQ(r.sup.state(), StationState::fault);

  (void)r.measured(75.0);
  const auto rearmed = r.sink.of(EventKind::limit_rearmed);
  ASSERT_EQ(rearmed.size(), 1u);
  EXPECT_EQ(rearmed[0].value, 75.0);
  EXPECT_EQ(rearmed[0].quantity, Quantity::force);
  d = r.command(Command::reset);
  EXPECT_TRUE(d.accepted) << d.reason;
  EXPECT_EQ(r.sup.state(), StationState::safe);
  EXPECT_FALSE(r.sup.interlock().faulted());
}

TEST(Supervisor, ALatchedIndicateDetectorDoesNotBlockReset) {
  Rig r({force_channel({limit(Quantity::force, -100.0, 100.0, Action::indicate, 20.0)})});
  r.validate();
  r.go_to(StationState::running);
  ASSERT_EQ(r.measured(120.0), Action::indicate);
  r.y.inputs.estop_closed = false;
  r.validate();
  r.y.inputs.estop_closed = true;
  r.validate();
  EXPECT_TRUE(r.command(Command::reset).accepted);
}

// A detector active only while a test runs (the default for tracking_error and supply) or only
// while pressurised is not evaluated in FAULT, so it cannot re-arm there. Its condition cannot be
// present in FAULT either (it means nothing there), so it must not block the reset forever.
TEST(Supervisor, AnInterlockActiveOnlyWhilePressurisedOrRunningDoesNotBlockResetForever) {
  for (const auto when : {ActiveWhen::running, ActiveWhen::hydraulics_on}) {
    LimitSpec error = limit(Quantity::tracking_error, -500.0, 500.0, Action::interlock);
    error.when = when;
    Rig r({force_channel({error})});
    r.validate();
    r.go_to(StationState::running);
    ASSERT_EQ(r.measured(0.0, 800.0), Action::interlock);
    ASSERT_EQ(r.sup.state(), StationState::fault);
    for (int i = 0; i < 100; ++i) {
      r.validate();
      (void)r.measured(0.0, 0.0);
    }
    const Decision d = r.command(Command::reset);
    EXPECT_TRUE(d.accepted) << "refused: " << d.reason;
    EXPECT_EQ(r.sup.state(), StationState::safe);
  }
}

TEST(Supervisor, ARevokedOutputStageBlocksReset) {
  Rig r({force_channel()});
  r.y.inputs.estop_closed = false;
  r.validate();
  r.y.inputs.estop_closed = true;
  r.validate();
  EXPECT_FALSE(r.command(Command::reset, /*revoked=*/true).accepted);
  EXPECT_EQ(r.sup.state(), StationState::fault);
  EXPECT_TRUE(r.command(Command::reset, /*revoked=*/false).accepted);
}

TEST(Supervisor, TheFirstTripIsKeptWhenSeveralHappen) {
  Rig r({force_channel({limit(Quantity::force, -100.0, 100.0, Action::interlock),
                        limit(Quantity::position, -0.1, 0.1, Action::power_off)})});
  r.validate();
  r.go_to(StationState::running);
  r.y.ch[0].position_m = 0.2;
  (void)r.measured(150.0);  // force (Signal order) trips before position in the same cycle
  r.y.inputs.estop_closed = false;
  r.validate();
  const Trip& t = r.sup.interlock().first_trip();
  EXPECT_EQ(t.code, FaultCode::limit);
  EXPECT_EQ(t.quantity, Quantity::force);
  EXPECT_EQ(t.value, 150.0);
  EXPECT_EQ(r.sink.of(EventKind::fault_latched).size(), 1u);
  // The later trips are still reported as limit events.
  EXPECT_EQ(r.sink.of(EventKind::limit_tripped).size(), 2u);
}

TEST(Supervisor, ATripFromOutsideIsLatchedAndReportedLikeAnyOther) {
  Rig r({force_channel()});
  r.validate();
  r.go_to(StationState::running);
  ASSERT_TRUE(r.command(Command::hold).accepted);
  ASSERT_TRUE(r.sup.held());
  r.sup.trip({FaultCode::overruns, 0, 0.5, 0.0, 0.0, Quantity::force, Action::interlock}, r.now());
  EXPECT_EQ(r.sup.state(), StationState::fault);
  EXPECT_FALSE(r.sup.held());
  EXPECT_EQ(r.sup.interlock().first_trip().code, FaultCode::overruns);
}

// ---- commands ----

TEST(Supervisor, CommandEventsCarryFromToAndTheRefusalReason) {
  Rig r({force_channel()});
  r.validate();
  ASSERT_TRUE(r.command(Command::hydraulics_low).accepted);
  const Decision refused = r.command(Command::start);
  ASSERT_FALSE(refused.accepted);

  const auto accepted = r.sink.of(EventKind::command_accepted);
  ASSERT_EQ(accepted.size(), 1u);
  EXPECT_EQ(accepted[0].command, Command::hydraulics_low);
  EXPECT_EQ(accepted[0].from, StationState::safe);
  EXPECT_EQ(accepted[0].to, StationState::hydraulics_low);
  EXPECT_EQ(accepted[0].reason, nullptr);

  const auto refusals = r.sink.of(EventKind::command_refused);
  ASSERT_EQ(refusals.size(), 1u);
  EXPECT_EQ(refusals[0].command, Command::start);
  EXPECT_EQ(refusals[0].from, StationState::hydraulics_low);
  EXPECT_EQ(refusals[0].to, StationState::hydraulics_low);
  ASSERT_NE(refusals[0].reason, nullptr);
  EXPECT_EQ(std::string(refusals[0].reason), std::string(refused.reason));
  EXPECT_THAT(std::string(refusals[0].reason), HasSubstr("hydraulics must be high"));

  const auto changes = r.sink.of(EventKind::state_changed);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].from, StationState::safe);
  EXPECT_EQ(changes[0].to, StationState::hydraulics_low);
}

TEST(Supervisor, EventsCarryTheCyclesStamp) {
  Rig r({force_channel()});
  r.k = 41;
  (void)r.command(Command::hydraulics_low);
  ASSERT_FALSE(r.sink.events.empty());
  for (const auto& e : r.sink.events) {
    EXPECT_EQ(e.cycle, 41u);
    EXPECT_DOUBLE_EQ(e.t_s, 0.041);
  }
}

TEST(Supervisor, HoldAndResumeSetAndClearHeld) {
  Rig r({force_channel()});
  r.validate();
  r.go_to(StationState::running);
  ASSERT_TRUE(r.command(Command::hold).accepted);
  EXPECT_TRUE(r.sup.held());
  EXPECT_FALSE(r.command(Command::hold).accepted);
  ASSERT_TRUE(r.command(Command::resume).accepted);
  EXPECT_FALSE(r.sup.held());
  ASSERT_TRUE(r.command(Command::hold).accepted);
  ASSERT_TRUE(r.command(Command::stop).accepted);
  EXPECT_FALSE(r.sup.held());
}

TEST(Supervisor, StopFinishedMovesStoppingToHydraulicsHighOnly) {
  Rig r({force_channel()});
  r.validate();
  r.go_to(StationState::running);
  r.sup.stop_finished(r.now());
  EXPECT_EQ(r.sup.state(), StationState::running);
  ASSERT_TRUE(r.command(Command::stop).accepted);
  r.sup.stop_finished(r.now());
  EXPECT_EQ(r.sup.state(), StationState::hydraulics_high);
  const auto changes = r.sink.of(EventKind::state_changed);
  ASSERT_FALSE(changes.empty());
  EXPECT_EQ(changes.back().from, StationState::stopping);
  EXPECT_EQ(changes.back().to, StationState::hydraulics_high);
}

TEST(Supervisor, WorksWithoutASink) {
  ChannelSafety c = force_channel({limit(Quantity::force, -1.0, 1.0, Action::interlock)});
  Supervisor sup({c}, nullptr);
  Sample y{};
  sup.validate(y, 1e-3, {});
  ASSERT_TRUE(sup.request(Command::hydraulics_low, {}).accepted);
  y.ch[0].force_N = 2.0;
  EXPECT_EQ(sup.check_measured(0, y.ch[0], 0.0, {}), Action::interlock);
  EXPECT_EQ(sup.state(), StationState::fault);
}

}  // namespace
}  // namespace rig::safety
