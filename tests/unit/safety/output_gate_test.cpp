#include "safety/output_gate.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace rig::safety {
namespace {

enum class Op : std::uint8_t { write, safe };

// Records every call in order; `during_write` runs inside write(), after the command landed.
class RecordingBackend final : public hal::Backend {
 public:
  std::vector<Op> ops;
  CommandSet last;
  StepStatus write_status = StepStatus::ok;
  std::function<void()> during_write = [] {};

  SetupResult open() override { return SetupResult::success(); }
  void close() noexcept override {}
  StepStatus read(Sample&) noexcept override { return StepStatus::ok; }
  StepStatus write(const CommandSet& c) noexcept override {
    ops.push_back(Op::write);
    last = c;
    during_write();
    return write_status;
  }
  void safe() noexcept override { ops.push_back(Op::safe); }
  std::string_view name() const noexcept override { return "recording"; }
};

CommandSet command(double valve_V) {
  CommandSet c;
  c.ch[0].valve_V = valve_V;
  return c;
}

TEST(OutputGate, OpenGateWritesTheCommandAndNeverDrivesSafe) {
  RecordingBackend hal;
  OutputGate gate;
  EXPECT_EQ(gate.write_through(hal, command(2.5)), GatedWrite::written);
  EXPECT_EQ(gate.write_through(hal, command(-1.0)), GatedWrite::written);
  EXPECT_EQ(hal.ops, (std::vector<Op>{Op::write, Op::write}));
  EXPECT_EQ(hal.last.ch[0].valve_V, -1.0);
  EXPECT_FALSE(gate.revoked());
}

TEST(OutputGate, ReportsAHalWriteErrorAsFailedWhileOpen) {
  RecordingBackend hal;
  hal.write_status = StepStatus::error;
  OutputGate gate;
  EXPECT_EQ(gate.write_through(hal, command(1.0)), GatedWrite::failed);
  EXPECT_EQ(hal.ops, (std::vector<Op>{Op::write}));
}

TEST(OutputGate, RevokeDrivesSafeAndBlocksEveryLaterWrite) {
  RecordingBackend hal;
  OutputGate gate;
  gate.revoke(hal);
  EXPECT_TRUE(gate.revoked());
  EXPECT_EQ(gate.write_through(hal, command(3.0)), GatedWrite::blocked);
  EXPECT_EQ(gate.write_through(hal, command(3.0)), GatedWrite::blocked);
  // The revoker's safe, then one safe per blocked write, and no write at all.
  EXPECT_EQ(hal.ops, (std::vector<Op>{Op::safe, Op::safe, Op::safe}));
}

TEST(OutputGate, RevocationLandingDuringTheWriteIsFollowedBySafe) {
  RecordingBackend hal;
  OutputGate gate;
  hal.during_write = [&] { gate.revoke(hal); };
  EXPECT_EQ(gate.write_through(hal, command(4.0)), GatedWrite::blocked);
  // write, the revoker's safe (inside the write), the RT's post-check safe: safe comes last.
  EXPECT_EQ(hal.ops, (std::vector<Op>{Op::write, Op::safe, Op::safe}));
}

TEST(OutputGate, RevocationTakesPrecedenceOverAWriteError) {
  RecordingBackend hal;
  hal.write_status = StepStatus::error;
  OutputGate gate;
  hal.during_write = [&] { gate.revoke(hal); };
  EXPECT_EQ(gate.write_through(hal, command(4.0)), GatedWrite::blocked);
  EXPECT_EQ(hal.ops.back(), Op::safe);
}

TEST(OutputGate, RestoreHandsTheOutputsBack) {
  RecordingBackend hal;
  OutputGate gate;
  gate.revoke(hal);
  gate.restore();
  EXPECT_FALSE(gate.revoked());
  EXPECT_EQ(gate.write_through(hal, command(1.5)), GatedWrite::written);
  EXPECT_EQ(hal.ops.back(), Op::write);
}

// Outputs as an atomic "last operation": the seq_cst stores give the total order the protocol
// argument in output_gate.hpp relies on.
class LastOpBackend final : public hal::Backend {
 public:
  static constexpr int kNone = 0, kWrite = 1, kSafe = 2;
  std::atomic<int> last{kNone};

  SetupResult open() override { return SetupResult::success(); }
  void close() noexcept override {}
  StepStatus read(Sample&) noexcept override { return StepStatus::ok; }
  StepStatus write(const CommandSet&) noexcept override {
    last.store(kWrite);
    return StepStatus::ok;
  }
  void safe() noexcept override { last.store(kSafe); }
  std::string_view name() const noexcept override { return "last-op"; }
};

// Blocks (futex, not a spin: the test machines have few cores) until `a` holds `value`.
void wait_for(std::atomic<int>& a, int value) {
  for (int v = a.load(); v != value; v = a.load()) a.wait(v);
}

// Two threads race on every iteration: the RT side writes until it sees the gate closed, the
// revoker revokes after a varying spin. Whatever the interleaving, once both are done the last
// operation the outputs saw must be safe().
TEST(OutputGate, OutputsEndSafeInEveryInterleavingOfWriteAndRevoke) {
  constexpr int kIterations = 5000;
  LastOpBackend hal;
  OutputGate gate;
  std::atomic<int> go{0};     // iteration number both threads may start
  std::atomic<int> done{0};   // threads finished with the current iteration
  std::atomic<int> delay{0};  // the revoker's spin, kept by the compiler
  int failures = 0;
  long writes = 0;

  std::thread rt([&] {
    for (int i = 1; i <= kIterations; ++i) {
      wait_for(go, i);
      for (int n = 0; n < 100000; ++n) {
        const GatedWrite w = gate.write_through(hal, CommandSet{});
        if (w == GatedWrite::blocked) break;
        ++writes;
      }
      done.fetch_add(1);
      done.notify_one();
    }
  });
  std::thread revoker([&] {
    for (int i = 1; i <= kIterations; ++i) {
      wait_for(go, i);
      for (int spin = 0; spin < (i * 7) % 200; ++spin) delay.store(spin, std::memory_order_relaxed);
      gate.revoke(hal);
      done.fetch_add(1);
      done.notify_one();
    }
  });
  for (int i = 1; i <= kIterations; ++i) {
    gate.restore();
    hal.last.store(LastOpBackend::kNone);
    done.store(0);
    go.store(i);
    go.notify_all();
    wait_for(done, 2);
    if (hal.last.load() != LastOpBackend::kSafe) ++failures;
  }
  rt.join();
  revoker.join();
  EXPECT_EQ(failures, 0);
  // The race was real: the RT side got writes in before the revocations.
  EXPECT_GT(writes, 0);
}

}  // namespace
}  // namespace rig::safety
