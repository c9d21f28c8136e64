// The registry of controller types. Adding a controller: one .hpp/.cpp pair named after its YAML
// type, exposing make_<type>(Reader&, const ChannelContext&), and one row in kRegistry.

#include "rig/control/factory.hpp"

#include <array>
#include <string_view>

#include "control/adaptive_backstepping.hpp"
#include "control/adaptive_nn.hpp"
#include "control/aprise.hpp"
#include "control/arc.hpp"
#include "control/fuzzy_pid.hpp"
#include "control/lsfi.hpp"
#include "control/nlc.hpp"
#include "control/open_loop.hpp"
#include "control/pid.hpp"
#include "control/tvcrc.hpp"

namespace rig::control {
namespace {

using Builder = std::unique_ptr<Controller> (*)(config::Reader&, const ChannelContext&);

// Which actuators a law can command: the model-based force laws invert a servovalve's flow
// equation, so they only make sense on a valve channel; pid and open_loop command either.
enum class Drives : unsigned char { valve = 1, drive = 2, both = 3 };

struct Entry {
  std::string_view type;
  Builder build;
  Drives drives;
};

constexpr std::array kRegistry{
    Entry{"pid", &make_pid, Drives::both},
    Entry{"open_loop", &make_open_loop, Drives::both},
    Entry{"nlc", &make_nlc, Drives::valve},
    Entry{"lsfi", &make_lsfi, Drives::valve},
    Entry{"tvcrc", &make_tvcrc, Drives::valve},
    Entry{"aprise", &make_aprise, Drives::valve},
    Entry{"arc", &make_arc, Drives::valve},
    Entry{"flc", &make_flc, Drives::valve},
    Entry{"adaptive_nn", &make_adaptive_nn, Drives::valve},
    Entry{"adaptive_backstepping", &make_adaptive_backstepping, Drives::drive},
    Entry{"fuzzy_pid", &make_fuzzy_pid, Drives::both},
};

bool can_drive(Drives d, Actuator a) {
  const auto bit = a == Actuator::valve ? Drives::valve : Drives::drive;
  return (static_cast<unsigned>(d) & static_cast<unsigned>(bit)) != 0;
}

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
    if (!can_drive(entry.drives, channel.actuator)) {
      r.error("type",
              "'" + type + "' commands a " +
                  (channel.actuator == Actuator::valve ? "servo-pump drive" : "servovalve") +
                  ", but this channel's actuator is a " +
                  (channel.actuator == Actuator::valve ? "valve" : "drive"));
      return nullptr;
    }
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
