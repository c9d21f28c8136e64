#include "app/check_config.hpp"

#include <iostream>

#include "app/exit_codes.hpp"
#include "app/rig_setup.hpp"
#include "app/scenario.hpp"

namespace rig::app {

int check_config_command(const std::vector<std::string>& files) {
  bool all_ok = true;
  for (const auto& file : files) {
    const bool scenario = is_scenario_file(file);
    const std::vector<config::Error> errors =
        scenario ? load_scenario(file).errors : load_rig(file, {}).errors;
    if (errors.empty()) {
      std::cout << file << ": ok" << (scenario ? " (scenario)" : "") << "\n";
      continue;
    }
    all_ok = false;
    for (const auto& e : errors) std::cerr << e.str() << "\n";
    std::cerr << file << ": " << errors.size() << " error" << (errors.size() == 1 ? "" : "s")
              << "\n";
  }
  return all_ok ? kExitOk : kExitConfig;
}

}  // namespace rig::app
