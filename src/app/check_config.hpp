#pragma once
#include <string>
#include <vector>

namespace rig::app {

// `rigd check-config FILE...`: prints every error of every file; returns kExitConfig if any.
int check_config_command(const std::vector<std::string>& files);

}  // namespace rig::app
