// The registry of controller types. Adding a controller: one .hpp/.cpp pair named after its YAML
// type, exposing make_<type>(Reader&, const ChannelContext&), and one row in kRegistry.

#include "rig/control/factory.hpp"

#include <array>
#include <string_view>

#include "control/adaptive_nn.hpp"
#include "control/aprise.hpp"
#include "control/arc.hpp"
#include "control/lsfi.hpp"
#include "control/nlc.hpp"
#include "control/open_loop.hpp"
#include "control/pid.hpp"
#include "control/tvcrc.hpp"

namespace rig::control {
namespace {

using Builder = std::unique_ptr<Controller> (*)(config::Reader&, const ChannelContext&);

struct Entry {
  std::string_view type;
  Builder build;
};

constexpr std::array kRegistry{
    Entry{"pid", &make_pid},
    Entry{"open_loop", &make_open_loop},
    Entry{"nlc", &make_nlc},
    Entry{"lsfi", &make_lsfi},
    Entry{"tvcrc", &make_tvcrc},
    Entry{"aprise", &make_aprise},
    Entry{"arc", &make_arc},
    Entry{"flc", &make_flc},
    Entry{"adaptive_nn", &make_adaptive_nn},
};

std::string expected_types() {
  std::string s = "expected one of {";
  for (const auto& entry : kRegistry) {
    if (&entry != kRegistry.data()) s += ", ";
    s += entry.type;
  }
  return s + "}";
}

}  // namespace

std::unique_ptr<Controller> make(config::Reader& r, const ChannelContext& channel) {
  const auto errors_before = r.context()->errors.size();
  const std::string type = r.text("type");
  if (r.context()->errors.size() != errors_before) return nullptr;
  for (const auto& entry : kRegistry) {
    if (entry.type != type) continue;
    auto controller = entry.build(r, channel);
    // A controller built from invalid gains is never handed out, even though the builder
    // returned one (readers carry on after an error to report every problem at once).
    if (r.context()->errors.size() != errors_before) return nullptr;
    return controller;
  }
  // No r.done() here: with the type unknown, every other key would be reported as unknown too.
  r.error("type", expected_types() + ", got '" + type + "'");
  return nullptr;
}

std::vector<std::string> types() {
  std::vector<std::string> names;
  for (const auto& entry : kRegistry) names.emplace_back(entry.type);
  return names;
}

}  // namespace rig::control
