#pragma once
// The hardware abstraction every backend (sim, comedi, socketcan) implements.
//
// Life cycle: construct (parse config, may throw) -> open() (non-RT: open devices, drive outputs
// safe) -> read()/write() each cycle (RT: noexcept, no allocation) -> safe() at any time, from
// the RT thread or after it stopped -> close() (non-RT).

#include <string>
#include <string_view>

#include "rig/signals.hpp"
#include "rig/status.hpp"

namespace rig::hal {

class Backend {
 public:
  virtual ~Backend() = default;

  // Non-RT. Opens devices and leaves every output in its safe state.
  [[nodiscard]] virtual SetupResult open() = 0;
  // Non-RT. Releases devices; outputs are left safe.
  virtual void close() noexcept = 0;

  // RT. Fills every configured channel of `sample` (SI values and validity). `sample.t_s` is set
  // by the loop before the call: a simulated plant integrates up to that instant, hardware
  // ignores it.
  [[nodiscard]] virtual StepStatus read(Sample& sample) noexcept = 0;
  // RT. Writes the commands of every configured channel.
  [[nodiscard]] virtual StepStatus write(const CommandSet& command) noexcept = 0;
  // Drives every output to its safe value: valve null, drive quick-stop, hydraulics off, the
  // watchdog output held. Contract (the RT-heartbeat watchdog and the second SIGTERM depend on
  // it, see src/safety/output_gate.hpp): RT-safe, callable from any thread concurrently with
  // read()/write() without a data race, and async-signal-safe -- so it touches only atomics and
  // issues plain syscalls (an ioctl, a CAN frame), never a lock or an allocation.
  virtual void safe() noexcept = 0;

  // RT. Called on the RT thread when the operator's reset command is accepted (the station goes
  // FAULT -> SAFE, hydraulics off): clear the faults the backend latched itself (a drive's lost
  // heartbeat, an emergency message) and ask devices that latch faults of their own to reset
  // them. It must not re-enable any output: the station re-pressurises, and the backend follows
  // CommandSet::station, only on the operator's next command.
  virtual void reset_faults() noexcept {}

  // Non-RT. Why the backend failed, in the operator's words ("node 1: heartbeat lost (none for
  // 0.58 s, limit 0.50 s)"); empty when it knows nothing more than the error its read() or
  // write() returned. Reads state the RT thread writes, so call it only after the loop thread
  // was joined (an implementation that must be callable earlier reads atomics only).
  [[nodiscard]] virtual std::string fault_detail() const { return {}; }

  [[nodiscard]] virtual std::string_view name() const noexcept = 0;
};

}  // namespace rig::hal
