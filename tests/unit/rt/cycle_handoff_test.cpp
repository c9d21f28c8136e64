// A live retune through the cycle: a controller offered to a channel's ControllerHandoff takes
// over at the top of the next control step, is told the command the HAL was last given (the
// saturated one, not what the old controller asked for), and the old controller comes back for
// disposal off the RT thread.
#include <gtest/gtest.h>

#include "control/controller_handoff.hpp"
#include "fakes.hpp"
#include "rt/cycle.hpp"

namespace rig::rt {
namespace {

using safety::Command;
using safety::StationState;

// Answers a fixed command and remembers what bumpless_from() told it.
class Recorder final : public control::Controller {
 public:
  explicit Recorder(double out) : out_(out) {}
  std::string_view type() const noexcept override { return "recorder"; }
  void reset(const ChannelSample&) noexcept override {}
  StepStatus step(const control::StepInput&, ChannelCommand& u) noexcept override {
    ++steps;
    u.valve_V = out_;
    return StepStatus::ok;
  }
  bool bumpless_capable() const noexcept override { return true; }
  void bumpless_from(double last, const ChannelSample&, const ChannelReference&) noexcept override {
    told = last;
  }
  double told = -1.0;
  int steps = 0;

 private:
  double out_;
};

TEST(CycleHandoff, TheOfferedControllerTakesOverWithTheLastWrittenCommand) {
  testing::ScriptedBackend hal;
  std::vector<Channel> channels(1);
  channels[0].name = "force";
  channels[0].controller = std::make_unique<Recorder>(25.0);  // beyond the valve's 10 V
  channels[0].reference = std::make_unique<testing::ConstantTrajectory>(0.0);
  channels[0].valve_limit_V = 10.0;
  RunPlan plan;
  plan.fade_s = 0.0;
  control::ControllerHandoff handoff;
  CycleIo io;
  io.handoffs = &handoff;
  Cycle cycle(hal, channels, io, plan, {});
  cycle.arm(0.0);
  std::uint64_t k = 0;
  const auto step = [&] {
    ++k;
    cycle.step(1e-3 * static_cast<double>(k), k, 0, 0.0);
  };
  cycle.command(Command::hydraulics_low);
  step();
  step();
  ASSERT_EQ(cycle.state(), StationState::hydraulics_low);
  ASSERT_DOUBLE_EQ(hal.written.ch[0].valve_V, 10.0);

  auto next = std::unique_ptr<control::Controller>(std::make_unique<Recorder>(3.0));
  const auto* next_raw = static_cast<const Recorder*>(next.get());
  ASSERT_TRUE(handoff.offer(next));
  step();
  EXPECT_EQ(channels[0].controller.get(), next_raw);
  EXPECT_DOUBLE_EQ(next_raw->told, 10.0) << "bumpless from the saturated command";
  EXPECT_EQ(next_raw->steps, 1) << "the new controller computes the cycle it took over";
  EXPECT_DOUBLE_EQ(hal.written.ch[0].valve_V, 3.0);
  const auto old = handoff.collect();
  ASSERT_NE(old, nullptr);
  EXPECT_EQ(static_cast<const Recorder&>(*old).steps, 2);
  step();
  EXPECT_EQ(handoff.collect(), nullptr) << "one swap per offer";
}

}  // namespace
}  // namespace rig::rt
