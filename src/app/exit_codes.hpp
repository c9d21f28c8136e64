#pragma once
// rigd's process exit codes; documented in README.md and `rigd --help`.

namespace rig::app {

enum ExitCode : int {
  kExitOk = 0,
  kExitUsage = 1,     // bad command line
  kExitConfig = 2,    // the configuration has errors; nothing was started
  kExitFault = 3,     // the run started and an interlock tripped
  kExitHal = 4,       // the HAL could not be opened, or failed during the run
  kExitRealtime = 5,  // realtime: enforce, and SCHED_FIFO / locked memory were refused
  kExitIo = 6,        // telemetry or metrics could not be written
};

}  // namespace rig::app
