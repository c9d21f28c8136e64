// The composite backend above two fake parts: which part's signal wins, what counts as an error,
// that every part sees every write/safe/reset/close, how open() fails, and no allocation per
// cycle.
#include "composite/composite_backend.hpp"

#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"
#include "unit/composite/fake_backend.hpp"

namespace rig::composite {
namespace {

using test::FakeBackend;

struct Rig {
  std::vector<std::string> events;
  FakeBackend* a = nullptr;
  FakeBackend* b = nullptr;
  std::unique_ptr<CompositeBackend> backend;

  Rig() {
    auto pa = std::make_unique<FakeBackend>("a", events);
    auto pb = std::make_unique<FakeBackend>("b", events);
    a = pa.get();
    b = pb.get();
    std::vector<Part> parts;
    parts.push_back({"A", std::move(pa)});
    parts.push_back({"B", std::move(pb)});
    backend = std::make_unique<CompositeBackend>(std::move(parts));
  }
};

TEST(Composite, EachSignalComesFromThePartThatProvidesIt) {
  Rig rig;
  rig.a->provide(0, Signal::force, 1200.0);
  rig.a->provide(1, Signal::pressure_a, 3.0e6, Fault::below_range);
  rig.b->provide(0, Signal::position, 0.02);
  ASSERT_TRUE(rig.backend->open());
  Sample y;
  y.t_s = 0.25;
  ASSERT_EQ(rig.backend->read(y), StepStatus::ok);
  EXPECT_DOUBLE_EQ(y.ch[0].force_N, 1200.0);
  EXPECT_TRUE(y.ch[0].valid(Signal::force));
  EXPECT_DOUBLE_EQ(y.ch[0].position_m, 0.02);
  EXPECT_DOUBLE_EQ(y.ch[0].velocity_mps, 0.2);  // b's estimate, with b's position
  EXPECT_TRUE(y.ch[0].valid(Signal::position));
  EXPECT_DOUBLE_EQ(y.ch[1].pressure_a_Pa, 3.0e6);
  EXPECT_EQ(y.ch[1].fault[static_cast<std::size_t>(Signal::pressure_a)], Fault::below_range);
  EXPECT_DOUBLE_EQ(rig.a->last_t_s, 0.25);
  EXPECT_DOUBLE_EQ(rig.b->last_t_s, 0.25);
}

TEST(Composite, ASignalNoPartProvidesIsMissing) {
  Rig rig;
  rig.a->provide(0, Signal::force, 1.0);
  rig.b->touches = {false, false, false, false};  // a CAN master with no drive here
  ASSERT_TRUE(rig.backend->open());
  Sample y;
  ASSERT_EQ(rig.backend->read(y), StepStatus::ok);
  for (std::size_t c = 0; c < kMaxChannels; ++c) {
    for (std::size_t s = 0; s < kSignalCount; ++s) {
      if (c == 0 && s == static_cast<std::size_t>(Signal::force)) continue;
      EXPECT_EQ(y.ch[c].fault[s], Fault::missing) << "channel " << c << " " << kSignalKeys[s];
    }
  }
}

// Overlap is refused at open(); should a part start to provide a signal later, the first part
// in list order keeps it, faulted or not (a stale value is still that sensor's verdict).
TEST(Composite, TheFirstPartWinsASignalBothProvideAfterOpen) {
  Rig rig;
  rig.a->provide(0, Signal::force, 100.0, Fault::stale);
  ASSERT_TRUE(rig.backend->open());
  rig.b->provide(0, Signal::force, 200.0);
  Sample y;
  ASSERT_EQ(rig.backend->read(y), StepStatus::ok);
  EXPECT_DOUBLE_EQ(y.ch[0].force_N, 100.0);
  EXPECT_EQ(y.ch[0].fault[0], Fault::stale);
}

TEST(Composite, TwoPartsProvidingOneSignalIsAnOpenErrorNamingBoth) {
  Rig rig;
  rig.a->provide(1, Signal::position, 0.0);
  rig.b->provide(1, Signal::position, 0.0);
  const auto r = rig.backend->open();
  ASSERT_FALSE(r);
  EXPECT_NE(r.reason.find("channel 1 position"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("both A and B"), std::string::npos) << r.reason;
  EXPECT_EQ(rig.a->closes, 1);
  EXPECT_EQ(rig.b->closes, 1);
}

TEST(Composite, AReadErrorOfEitherPartIsAReadError) {
  for (int failing = 0; failing < 2; ++failing) {
    Rig rig;
    rig.a->provide(0, Signal::force, 5.0);
    rig.b->provide(0, Signal::position, 0.1);
    ASSERT_TRUE(rig.backend->open());
    (failing == 0 ? rig.a : rig.b)->read_status = StepStatus::error;
    Sample y;
    EXPECT_EQ(rig.backend->read(y), StepStatus::error) << "part " << failing;
    EXPECT_EQ(rig.a->reads, 2);  // the probe of open() and this one: both parts still read
    EXPECT_EQ(rig.b->reads, 2);
    EXPECT_DOUBLE_EQ(y.ch[0].force_N, 5.0);
  }
}

TEST(Composite, TheEstopChainIsOpenWhenAnyPartSeesItOpen) {
  Rig rig;
  ASSERT_TRUE(rig.backend->open());
  Sample y;
  ASSERT_EQ(rig.backend->read(y), StepStatus::ok);
  EXPECT_TRUE(y.inputs.estop_closed);
  rig.b->out.inputs.estop_closed = false;
  ASSERT_EQ(rig.backend->read(y), StepStatus::ok);
  EXPECT_FALSE(y.inputs.estop_closed);
}

TEST(Composite, WriteReachesEveryPartEvenWhenTheFirstErrors) {
  Rig rig;
  ASSERT_TRUE(rig.backend->open());
  rig.a->write_status = StepStatus::error;
  CommandSet u;
  u.ch[0].drive_speed_radps = 42.0;
  u.ch[1].valve_V = -3.5;
  u.station.hydraulics = Hydraulics::low;
  EXPECT_EQ(rig.backend->write(u), StepStatus::error);
  for (const FakeBackend* p : {rig.a, rig.b}) {
    EXPECT_EQ(p->writes, 1);
    EXPECT_DOUBLE_EQ(p->last_command.ch[0].drive_speed_radps, 42.0);
    EXPECT_DOUBLE_EQ(p->last_command.ch[1].valve_V, -3.5);
    EXPECT_EQ(p->last_command.station.hydraulics, Hydraulics::low);
  }
  rig.a->write_status = StepStatus::ok;
  EXPECT_EQ(rig.backend->write(u), StepStatus::ok);
}

TEST(Composite, SafeResetAndCloseReachEveryPart) {
  Rig rig;
  ASSERT_TRUE(rig.backend->open());
  rig.backend->safe();
  rig.backend->reset_faults();
  rig.backend->close();
  for (const FakeBackend* p : {rig.a, rig.b}) {
    EXPECT_EQ(p->safes, 1);
    EXPECT_EQ(p->resets, 1);
    EXPECT_EQ(p->closes, 1);
  }
  rig.backend->close();  // already closed: not closed again
  EXPECT_EQ(rig.a->closes, 1);
}

TEST(Composite, ASecondPartFailingToOpenLeavesTheFirstSafeAndClosed) {
  Rig rig;
  rig.b->open_result = SetupResult::failure("can0: no such device");
  const auto r = rig.backend->open();
  ASSERT_FALSE(r);
  EXPECT_EQ(r.reason, "B: can0: no such device");
  EXPECT_EQ(rig.a->safes, 1);
  EXPECT_EQ(rig.a->closes, 1);
  EXPECT_EQ(rig.b->closes, 1);  // a failed open may hold some devices: released too
  EXPECT_EQ(rig.events, (std::vector<std::string>{"a.open", "b.open", "a.close", "b.close"}));
  rig.backend->safe();  // nothing open any more
  EXPECT_EQ(rig.a->safes, 1);
}

TEST(Composite, AFirstPartFailingToOpenOpensNoOther) {
  Rig rig;
  rig.a->open_result = SetupResult::failure("adc: no board");
  const auto r = rig.backend->open();
  ASSERT_FALSE(r);
  EXPECT_EQ(r.reason, "A: adc: no board");
  EXPECT_EQ(rig.events, (std::vector<std::string>{"a.open", "a.close"}));
}

TEST(Composite, FaultDetailNamesThePartsThatHaveOne) {
  Rig rig;
  EXPECT_EQ(rig.backend->fault_detail(), "");
  rig.b->detail = "node 1: heartbeat lost";
  EXPECT_EQ(rig.backend->fault_detail(), "B: node 1: heartbeat lost");
  rig.a->detail = "device adc (fake): 3 of 10 reads failed";
  EXPECT_EQ(rig.backend->fault_detail(),
            "A: device adc (fake): 3 of 10 reads failed; B: node 1: heartbeat lost");
}

TEST(Composite, NameIsComposite) {
  Rig rig;
  EXPECT_EQ(rig.backend->name(), "composite");
}

TEST(Composite, ReadAndWriteDoNotAllocate) {
  Rig rig;
  rig.a->provide(0, Signal::force, 1.0);
  rig.a->provide(1, Signal::pressure_b, 2.0e6);
  rig.b->provide(0, Signal::position, 0.01);
  ASSERT_TRUE(rig.backend->open());
  Sample y;
  CommandSet u;
  rig::testing::CountAllocations count;
  for (int i = 0; i < 1000; ++i) {
    y.t_s = i * 1e-3;
    (void)rig.backend->read(y);
    u.ch[0].drive_speed_radps = i;
    (void)rig.backend->write(u);
  }
  EXPECT_EQ(count.count(), 0);
  EXPECT_EQ(rig.b->writes, 1000);
}

}  // namespace
}  // namespace rig::composite
