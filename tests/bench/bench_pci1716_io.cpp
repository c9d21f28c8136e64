// The PCI-1716 driver's per-cycle call path: one read() + write() of 7 analog inputs (channels
// 0..6, one span scan), 4 DI and 3 DO lines, 2 analog outputs, over an in-memory PortIo that
// answers like an idle card with an instant converter (each trigger's sample is ready at the
// first status poll). Counters: port accesses per cycle and time per converted channel.
//
// MemoryPort measures the driver's own software; SyscallPort adds one pread/pwrite of the same
// size per access on a temporary file, the floor of what the sysfs resource file costs (the
// kernel's pci-sysfs path adds its inw/outw, ~0.5-1 us each on a PCI bus, not measurable here).
// Real cost per cycle ~ accesses x (syscall + bus cycle) + 7 x 4 us of conversion.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <memory>

#include "pci1716/pci1716_device.hpp"

namespace {

using rig::pci1716::PortIo;

class MemoryPort : public PortIo {
 public:
  std::uint64_t accesses = 0;
  bool read16(std::uint16_t offset, std::uint16_t& value) noexcept override {
    ++accesses;
    if (offset == rig::pci1716::reg::kStatus) {
      value = pending_ ? 0 : rig::pci1716::kStatusFifoEmpty;
    } else if (offset == rig::pci1716::reg::kAdData) {
      pending_ = false;
      value = 0x8000;
    } else {
      value = regs_[offset / 2];
    }
    return true;
  }
  bool write16(std::uint16_t offset, std::uint16_t value) noexcept override {
    ++accesses;
    if (offset == rig::pci1716::reg::kAdData) pending_ = true;
    regs_[offset / 2] = value;
    return true;
  }
  bool write8(std::uint16_t offset, std::uint8_t) noexcept override {
    ++accesses;
    if (offset == rig::pci1716::reg::kClearFifo) pending_ = false;
    return true;
  }

 private:
  std::array<std::uint16_t, 16> regs_{};
  bool pending_ = false;
};

class SyscallPort final : public MemoryPort {
 public:
  SyscallPort() {
    char name[] = "/tmp/rig_bench_pci1716_XXXXXX";
    fd_ = ::mkstemp(name);
    ::unlink(name);
    std::array<char, 32> zeros{};
    (void)!::pwrite(fd_, zeros.data(), zeros.size(), 0);
  }
  ~SyscallPort() override { ::close(fd_); }
  bool read16(std::uint16_t offset, std::uint16_t& value) noexcept override {
    std::uint16_t word = 0;
    if (::pread(fd_, &word, 2, offset) != 2) return false;
    return MemoryPort::read16(offset, value);
  }
  bool write16(std::uint16_t offset, std::uint16_t value) noexcept override {
    if (::pwrite(fd_, &value, 2, offset) != 2) return false;
    return MemoryPort::write16(offset, value);
  }
  bool write8(std::uint16_t offset, std::uint8_t value) noexcept override {
    if (::pwrite(fd_, &value, 1, offset) != 1) return false;
    return MemoryPort::write8(offset, value);
  }

 private:
  int fd_ = -1;
};

template <class Port>
void pci1716_cycle(benchmark::State& state) {
  auto owned = std::make_unique<Port>();
  Port& port = *owned;
  rig::pci1716::Pci1716Device device("daq0", {}, std::move(owned));
  rig::hal::daq::IoPlan plan;
  constexpr unsigned kInputs = 7;
  for (unsigned c = 0; c < kInputs; ++c) plan.analog_inputs.push_back({-1, c, {-10.0, 10.0}});
  plan.analog_outputs = {{-1, 0, {0.0, 10.0}}, {-1, 1, {0.0, 5.0}}};
  plan.digital_inputs = {{-1, 0}, {-1, 1}, {-1, 2}, {-1, 3}};
  plan.digital_outputs = {{-1, 0}, {-1, 1}, {-1, 2}};
  rig::hal::daq::Resolved resolved;
  if (!device.open() || !device.configure(plan, resolved) || !device.write_safe()) {
    state.SkipWithError("set-up failed");
    return;
  }
  rig::hal::daq::InputFrame in;
  rig::hal::daq::OutputFrame out;
  bool ok = true;
  const std::uint64_t before = port.accesses;
  for (auto _ : state) {
    ok = device.read(in) == rig::StepStatus::ok && ok;
    out.value[0] = 2.0 + 1e-3 * in.value[0];
    out.value[1] = 1.0;
    out.digital = in.digital & 0x7u;
    ok = device.write(out) == rig::StepStatus::ok && ok;
    benchmark::DoNotOptimize(in);
  }
  if (!ok) state.SkipWithError("a cycle reported an error");
  const auto n = static_cast<double>(state.iterations());
  state.counters["accesses"] = static_cast<double>(port.accesses - before) / n;
  state.counters["per_ai_channel"] = benchmark::Counter(
      kInputs, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK_TEMPLATE(pci1716_cycle, MemoryPort);
BENCHMARK_TEMPLATE(pci1716_cycle, SyscallPort);

}  // namespace

BENCHMARK_MAIN();
