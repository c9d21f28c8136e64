#pragma once
// Shared helpers of the sim tests: load a shipped rig file, build a plant from YAML text.

#include <gtest/gtest.h>

#include <string>

#include "rig/config.hpp"
#include "sim/plant_params.hpp"

namespace rig::sim::testing {

inline PlantParams load_rig(const std::string& name) {
  auto doc = config::load(std::string(RIG_SOURCE_DIR) + "/config/rigs/" + name + ".yaml", {});
  EXPECT_TRUE(doc.root.has_value()) << config::report(*doc.context);
  PlantParams p;
  if (doc.root) p = read_plant(*doc.root);
  EXPECT_TRUE(doc.context->errors.empty()) << config::report(*doc.context);
  return p;
}

// Paper 000's rig with every dissipative and coupling term removed that a test does not want.
inline PlantParams frictionless(PlantParams p) {
  p.mechanics.friction = FrictionParams{};
  p.mechanics.friction.viscous_Ns_per_m = 0.0;
  p.mechanics.specimen.damping_Ns_per_m = 0.0;
  p.cylinder.leakage_m3_per_s_Pa = 0.0;
  return p;
}

}  // namespace rig::sim::testing
