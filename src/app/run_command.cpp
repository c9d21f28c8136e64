#include "app/run_command.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <iostream>

#include "app/exit_codes.hpp"
#include "app/run.hpp"
#include "app/summary.hpp"

namespace rig::app {

namespace {

// First SIGINT/SIGTERM: the orderly end (stop ramp, depressurise, flush). Second: outputs safe
// at once. Both calls are async-signal-safe (atomics and the HAL's safe()).
std::atomic<int> g_signals{0};
extern "C" void on_signal(int) {
  if (g_signals.fetch_add(1) == 0) {
    request_finish();
  } else {
    emergency_stop();
  }
}

}  // namespace

void install_stop_signals() {
  g_signals.store(0);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

void restore_default_signals() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

std::vector<std::string> overrides_of(const RunOptions& options) {
  std::vector<std::string> sets = options.overrides;
  if (options.duration_s) sets.push_back("run.duration_s=" + std::to_string(*options.duration_s));
  if (options.clock) sets.push_back("run.clock=" + *options.clock);
  if (options.out_dir) sets.push_back("run.out_dir=" + *options.out_dir);
  return sets;
}

int run_command(const RunOptions& options) {
  const auto sets = overrides_of(options);
  RigSetup setup = options.config ? load_rig(*options.config, sets) : load_embedded_default(sets);
  if (!setup.ok()) {
    for (const auto& e : setup.errors) std::cerr << e.str() << "\n";
    std::cerr << "rigd run: " << setup.errors.size() << " configuration error"
              << (setup.errors.size() == 1 ? "" : "s") << "; nothing was started\n";
    return kExitConfig;
  }

  install_stop_signals();
  const bool status_line = !options.quiet && isatty(STDERR_FILENO) != 0;
  const ProgressFn progress = [&](double t, double total) {
    if (!status_line) return;
    std::fprintf(stderr, "\r  running %-24s t = %6.2f / %.2f s  [%3.0f%%]", setup.source.c_str(), t,
                 total, total > 0 ? 100.0 * t / total : 0.0);
    std::fflush(stderr);
  };
  const WarnFn warn = [&](const std::string& w) {
    if (status_line) std::fprintf(stderr, "\r%*s\r", 80, "");
    spdlog::warn("{}", w);
  };
  const RunResult result = run_rig(setup, progress, warn);
  if (status_line) std::fprintf(stderr, "\r%*s\r", 80, "");
  restore_default_signals();

  if (!result.error.empty()) std::cerr << "rigd run: " << result.error << "\n";
  if (!result.channels.empty()) std::cout << summary_text(result, setup);
  return result.exit_code;
}

}  // namespace rig::app
