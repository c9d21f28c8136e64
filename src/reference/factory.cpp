// reference::make: dispatch on `type:` to the generator readers.

#include <string>
#include <string_view>

#include "reference/chirp.hpp"
#include "reference/constant.hpp"
#include "reference/csv_profile.hpp"
#include "reference/multisine.hpp"
#include "reference/ramps.hpp"
#include "reference/random.hpp"
#include "reference/sine.hpp"
#include "reference/tanh_step.hpp"
#include "rig/reference.hpp"

namespace rig::reference {

namespace {

std::unique_ptr<Trajectory> make_constant(config::Reader& r) {
  return std::make_unique<Constant>(r.number("value", config::Range::any()));
}

struct Maker {
  std::string_view type;
  std::unique_ptr<Trajectory> (*make)(config::Reader&);
};

constexpr Maker kMakers[] = {
    {"constant", make_constant}, {"sine", make_sine},           {"tanh_step", make_tanh_step},
    {"chirp", make_chirp},       {"multisine", make_multisine}, {"ramps", make_ramps},
    {"csv", make_csv},           {"random", make_random},
};

}  // namespace

std::unique_ptr<Trajectory> make(config::Reader& r) {
  const std::string type = r.text("type");
  for (const auto& m : kMakers) {
    if (m.type == type) {
      auto trajectory = m.make(r);
      r.done();
      return trajectory;
    }
  }
  std::string names;
  for (const auto& m : kMakers) names += (names.empty() ? "" : ", ") + std::string(m.type);
  // No r.done(): with an unknown type every other key would also be reported, burying the one
  // error that matters.
  if (r.has("type")) r.error("type", "expected one of {" + names + "}, got '" + type + "'");
  return std::make_unique<Constant>(0.0);
}

std::vector<std::string> types() {
  std::vector<std::string> names;
  for (const auto& m : kMakers) names.emplace_back(m.type);
  return names;
}

}  // namespace rig::reference
