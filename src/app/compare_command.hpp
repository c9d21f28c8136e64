#pragma once
// `rigd compare --scenario FILE [--out DIR] [--plots] [--set key=value]... [--quiet]`: runs every
// variant of a scenario on the same rig, reference, disturbances and seed in virtual time, one
// after the other, and prints the papers' table (PE, RMSE, mean|e|, std|e|); writes
// DIR/summary.json, DIR/summary.csv and each variant's telemetry under DIR/<variant>/.

#include <string>
#include <vector>

#include "app/run.hpp"
#include "app/scenario.hpp"
#include "telemetry/step_response.hpp"

namespace rig::app {

struct CompareOptions {
  std::string scenario;
  std::string out_dir;  // empty: runs/compare/<scenario file stem>
  bool plots = false;
  bool quiet = false;
  std::vector<std::string> overrides;
};

struct VariantResult {
  std::string variant;
  std::string slug;
  RunResult run;
  telemetry::StepResponse step;  // valid only with `analysis: step`
};

struct CompareResult {
  int exit_code = 0;
  std::string out_dir;
  std::vector<VariantResult> variants;
};

// Parses the arguments after "compare"; returns an error message on bad usage.
std::optional<std::string> parse_compare_options(const std::vector<std::string>& args,
                                                 CompareOptions& out);
// Runs the scenario without printing (for tests); config errors give exit_code kExitConfig.
CompareResult run_compare(const Scenario& scenario, const CompareOptions& options);
int compare_command(const CompareOptions& options);

}  // namespace rig::app
