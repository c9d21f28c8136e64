#pragma once
// A daemon's seam into the RT cycle (rigd serve): called by Cycle::step on the RT thread, so
// every override is noexcept, allocation-free and lock-free. before_step() runs after the read
// and validation and before the pending operator command is applied, so a command queued there
// with Cycle::command() is judged this very cycle; after_step() runs once the cycle's record is
// complete (status snapshots, a decimated telemetry tap). finished() ends the loop the way a
// one-shot run's sequence does.

#include "telemetry/record.hpp"

namespace rig::rt {

class Cycle;

class CycleHook {
 public:
  virtual ~CycleHook() = default;
  virtual void before_step(Cycle& cycle) noexcept = 0;
  virtual void after_step(const Cycle& cycle, const telemetry::Record& record) noexcept = 0;
  [[nodiscard]] virtual bool finished() const noexcept = 0;
};

}  // namespace rig::rt
