#pragma once
// Builds a controller from a YAML text whose top-level `controller:` map is read by the factory,
// keeping the document so tests can inspect the errors it reported.

#include <memory>
#include <string>

#include "rig/config.hpp"
#include "rig/control/factory.hpp"

namespace rig::control::testing {

struct Built {
  config::Document doc;
  std::unique_ptr<Controller> controller;
  [[nodiscard]] std::string errors() const { return config::report(*doc.context); }
};

inline Built build(const std::string& yaml, ChannelContext channel = {}) {
  Built b{config::load_text(yaml, "test.yaml", {}), nullptr};
  if (!b.doc.root) return b;
  config::Reader r = b.doc.root->child("controller");
  b.controller = make(r, channel);
  return b;
}

}  // namespace rig::control::testing
