#include "app/plot_command.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "app/exit_codes.hpp"

extern char** environ;

namespace rig::app {

namespace {

// Debian's interpreter: python3-matplotlib installs for it, not for a pyenv shim earlier on
// PATH.
constexpr const char* kPython = "/usr/bin/python3";

constexpr const char* kUsage = "usage: rigd plot RUN_DIR [--out DIR]\n";

}  // namespace

std::string plot_script_path() {
  // RIG_PLOT_SCRIPT / RIG_INSTALLED_PLOT_SCRIPT name plot_compare.py (src/app/CMakeLists.txt);
  // rigd_plot.py sits beside it in both places.
  for (const char* compare : {RIG_PLOT_SCRIPT, RIG_INSTALLED_PLOT_SCRIPT}) {
    if (*compare == '\0') continue;
    const auto candidate = std::filesystem::path(compare).parent_path() / "rigd_plot.py";
    if (std::filesystem::exists(candidate)) return candidate.string();
  }
  return "";
}

int plot_command(const std::vector<std::string>& args) {
  std::size_t positional = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out") {
      if (++i == args.size()) {
        std::cerr << "rigd plot: --out needs a folder\n" << kUsage;
        return kExitUsage;
      }
    } else if (args[i].starts_with("-")) {
      std::cerr << "rigd plot: unknown option '" << args[i] << "'\n" << kUsage;
      return kExitUsage;
    } else {
      ++positional;
    }
  }
  if (positional != 1) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  const std::string script = plot_script_path();
  if (script.empty()) {
    std::cerr << "rigd plot: rigd_plot.py is not installed (looked beside " << RIG_PLOT_SCRIPT
              << " and " << RIG_INSTALLED_PLOT_SCRIPT << ")\n";
    return kExitIo;
  }
  if (!std::filesystem::exists(kPython)) {
    std::cerr << "rigd plot: " << kPython
              << " not found; install Debian's python3 and python3-matplotlib\n";
    return kExitIo;
  }
  // -B: no __pycache__ beside the script (read-only under /usr/share).
  std::vector<std::string> words{kPython, "-B", script, "run"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::cout.flush();  // the child writes the PNG paths to the same stdout
  pid_t pid = 0;
  if (const int rc = posix_spawn(&pid, kPython, nullptr, nullptr, argv.data(), environ); rc != 0) {
    std::cerr << "rigd plot: cannot run " << kPython << ": " << std::strerror(rc) << "\n";
    return kExitIo;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      std::cerr << "rigd plot: waiting for " << kPython << ": " << std::strerror(errno) << "\n";
      return kExitIo;
    }
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  std::cerr << "rigd plot: " << kPython << " ended by signal " << WTERMSIG(status) << "\n";
  return kExitIo;
}

}  // namespace rig::app
