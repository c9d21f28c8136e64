#pragma once
// The fault matrix (issue 5): every fault the sim can inject, run on the default job's rig in
// virtual time (the overrun and SIGTERM cases need the real clock), each judged on
//   - the action the supervisor took against the one expected, and the cycles from the fault's
//     onset to it (the detecting cycle counts as 1: the outputs are safe at its end);
//   - the peak of the TRUE specimen force beyond its limit (the sim's truth: a faulty sensor may
//     lie about it);
//   - every record kept: no dropped telemetry records or events, a telemetry row per cycle, a
//     flight recording around the trip;
//   - the fault latched with its cause, and an operator reset followed by a re-arm that runs.
// `rigd fault-matrix` prints it and writes DIR/fault-matrix.json; tests/integration asserts it.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "safety/action.hpp"
#include "safety/interlock.hpp"

namespace rig::app {

struct FaultRow {
  std::string fault;                 // injection kind (or "overrun", "sigterm")
  std::string expected;              // expected action grade
  std::string action;                // the action taken (the most severe one seen after the onset)
  std::string cause;                 // the latched fault code ("none" if no fault)
  std::int64_t cycles_to_safe = -1;  // -1: the expected action never came
  std::int64_t max_cycles = 0;       // the bound the row is judged against
  double peak_true_force_N = 0.0;    // largest |true specimen force| of the run
  double peak_over_limit_N = 0.0;
  std::uint64_t dropped_records = 0;
  bool records_whole = false;  // a telemetry row per cycle, flight recording present if tripped
  // After the fault is gone: "yes" (reset, re-arm and a new test ran), "refused" (reset
  // refused because a limit is still exceeded, as it must be), "n/a", or "NO".
  std::string rearm;
  bool passed = false;
  std::string note;
};

struct FaultMatrixOptions {
  std::filesystem::path out_dir = "runs/fault-matrix";
  double margin_N = 500.0;      // documented margin of the true force beyond its limit
  bool real_time_cases = true;  // include the overrun and SIGTERM cases (real clock, ~3 s each)
};

std::vector<FaultRow> run_fault_matrix(const FaultMatrixOptions& options);
// The matrix as a table for people.
std::string fault_matrix_text(const std::vector<FaultRow>& rows);
// DIR/fault-matrix.json: a list of {fault, action, cycles_to_safe, peak_over_limit,
// dropped_records, passed, ...}.
bool write_fault_matrix_json(const std::vector<FaultRow>& rows, const std::filesystem::path& file);

int fault_matrix_command(const std::vector<std::string>& args);

}  // namespace rig::app
