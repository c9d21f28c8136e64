#include "app/backends.hpp"

#ifdef RIG_HAVE_HAL_SIM
#include "sim/sim_backend.hpp"
#endif

namespace rig::app {

std::vector<std::string> backend_names() {
  std::vector<std::string> names;
#ifdef RIG_HAVE_HAL_SIM
  names.emplace_back("sim");
#endif
  return names;
}

std::unique_ptr<hal::Backend> make_backend(config::Reader& hal, std::size_t channels,
                                           double period_s) {
  const std::string name = hal.text("backend");
  std::unique_ptr<hal::Backend> backend;
#ifdef RIG_HAVE_HAL_SIM
  if (name == "sim") {
    auto sim = hal.child("sim");
    backend = sim::make_backend(sim, channels, period_s);
  }
#endif
  if (!backend && hal.ok()) {
    std::string known;
    for (const auto& n : backend_names()) known += (known.empty() ? "" : ", ") + n;
    hal.error("backend",
              "unknown or unavailable backend '" + name + "' (this build has: " + known + ")");
  }
  hal.done();
  return backend;
}

}  // namespace rig::app
