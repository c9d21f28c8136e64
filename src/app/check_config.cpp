#include "app/check_config.hpp"

#include <iostream>

#include "app/exit_codes.hpp"
#include "app/rig_setup.hpp"

namespace rig::app {

int check_config_command(const std::vector<std::string>& files) {
  bool all_ok = true;
  for (const auto& file : files) {
    const RigSetup setup = load_rig(file, {});
    if (setup.ok()) {
      std::cout << file << ": ok\n";
      continue;
    }
    all_ok = false;
    for (const auto& e : setup.errors) std::cerr << e.str() << "\n";
    std::cerr << file << ": " << setup.errors.size() << " error"
              << (setup.errors.size() == 1 ? "" : "s") << "\n";
  }
  return all_ok ? kExitOk : kExitConfig;
}

}  // namespace rig::app
