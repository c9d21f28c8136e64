#pragma once
// Factory of trajectory generators from YAML (src/reference). Used for channel references,
// far-end motions and the sim's injected disturbances alike.

#include <memory>
#include <string>
#include <vector>

#include "rig/config.hpp"
#include "rig/trajectory.hpp"

namespace rig::reference {

// Reads `type:` and that type's keys from `r` (and calls r.done()). Errors go to r's context;
// on error a usable placeholder (a constant 0) is still returned so reading can go on.
// Types: constant, sine, tanh_step, chirp, multisine, ramps, csv, random.
std::unique_ptr<Trajectory> make(config::Reader& r);

// The registered type names (the JSON Schema generator enumerates them).
std::vector<std::string> types();

}  // namespace rig::reference
