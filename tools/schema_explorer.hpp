#pragma once
// Reads the documents the JSON Schema is merged from (rig/config_schema.hpp): synthetic rig
// documents that reach every discriminator value, and every shipped YAML file.
//
// Synthetic documents are `--set` override lists on a minimal rig. After each read, its record
// names what the document left unexplored: a map or list that was absent (set to {} or [{}]
// so its keys are declared) and every other value of a discriminator (from the registries, or a
// choice's own names). Each (key path without indices, value) is explored once, from the first
// document that reached it, so the work grows with the number of branches, not their product.
// The channel context (controlled, actuator) decides which controllers a channel accepts, so
// the exploration runs once per context.

#include <map>
#include <string>
#include <vector>

#include "rig/config_schema.hpp"

namespace rig::tools {

// Values to try per discriminator key name (`type`: controller and reference types, ...).
using Candidates = std::map<std::string, std::vector<std::string>>;

// Candidates from this build's registries.
Candidates registry_candidates();

// Reads synthetic rig documents from `seed` overrides on until nothing is left to explore.
// Returns the number of documents read.
std::size_t explore_rigs(const Candidates& candidates, const std::vector<std::string>& seed);

// Reads every shipped YAML under `source_dir` (config/, config/hardware, config/scenarios,
// tests/vm): scenarios with their rigs, rig files with their includes. Returns the files read.
std::vector<std::string> read_shipped(const std::string& source_dir);

}  // namespace rig::tools
