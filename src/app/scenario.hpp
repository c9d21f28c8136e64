#pragma once
// A comparison scenario (config/scenarios/*.yaml): one rig, reference, disturbances and seed,
// several controller variants run one after the other in virtual time.
//
//   scenario: "paper 000 case 1"          # title
//   rig: ../sim.yaml                      # base rig config, relative to this file
//   duration_s: 10                        # optional: run.duration_s for every variant
//   set: ["key.path=value", ...]          # optional: overrides for every variant
//   analysis: step                        # optional: also rise time, overshoot, settling
//   variants:                             # the paper's controller first, then its baselines
//     - name: TVCRC with DOs
//       controller: {type: tvcrc, ...}    # optional: replaces channels[0].controller
//       set: ["key.path=value", ...]      # optional: overrides for this variant only

#include <optional>
#include <string>
#include <vector>

#include "app/rig_setup.hpp"
#include "rig/config.hpp"

namespace rig::app {

struct Variant {
  std::string name;
  std::string slug;  // name as a file-system-safe folder name
  std::vector<std::string> sets;
  std::vector<config::NodeOverride> nodes;
};

struct Scenario {
  std::string file;
  std::string title;
  std::string rig_file;  // resolved against the scenario's folder
  std::vector<Variant> variants;
  bool step_analysis = false;
  std::vector<config::Error> errors;  // of the scenario file itself and of every variant's rig
  [[nodiscard]] bool ok() const noexcept { return errors.empty(); }
};

// Reads the scenario and validates every variant's full rig configuration, so that a typo in the
// last variant is found before the first one runs. `extra_sets` apply to every variant last.
Scenario load_scenario(const std::string& file, const std::vector<std::string>& extra_sets = {});

// The rig setup of one variant (validated again: it is built fresh for each run).
RigSetup variant_setup(const Scenario& s, const Variant& v);

// True when a YAML file is a scenario (has a top-level `variants` list) rather than a rig file.
bool is_scenario_file(const std::string& file);

}  // namespace rig::app
