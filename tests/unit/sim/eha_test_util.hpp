#pragma once
// Shared helper of the EHA tests: paper 002's rig file as EhaParams.

#include <gtest/gtest.h>

#include <string>

#include "rig/config.hpp"
#include "sim/eha_params.hpp"

namespace rig::sim::testing {

inline EhaParams load_eha(const std::string& name = "paper002") {
  auto doc = config::load(std::string(RIG_SOURCE_DIR) + "/config/rigs/" + name + ".yaml", {});
  EXPECT_TRUE(doc.root.has_value()) << config::report(*doc.context);
  EhaParams p;
  if (doc.root) p = read_eha(*doc.root);
  EXPECT_TRUE(doc.context->errors.empty()) << config::report(*doc.context);
  return p;
}

}  // namespace rig::sim::testing
