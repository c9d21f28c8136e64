#include "app/cli.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <charconv>
#include <iostream>

#include "app/check_config.hpp"
#include "app/compare_command.hpp"
#include "app/exit_codes.hpp"
#include "app/fault_matrix.hpp"
#include "app/hardware_commands.hpp"
#include "app/plot_command.hpp"
#include "app/run_command.hpp"
#include "app/serve_command.hpp"

namespace rig::app {

std::string usage() {
  return R"(rigd — real-time controller daemon for electro-hydraulic test rigs

usage:
  rigd run [--config FILE] [--duration S] [--clock virtual|real] [--set key.path=value]...
           [--out DIR] [--quiet]
      Runs the configured test once: arm, follow the reference for the duration, fade the
      reference to zero, drive outputs safe, write DIR/telemetry.csv and DIR/metrics.json and
      print a summary. Without --config, the embedded default (config/sim.yaml: a 3000 N, 1 Hz
      sine force test on the simulated rig of paper 000).
  rigd compare --scenario FILE [--out DIR] [--plots] [--set key.path=value]... [--quiet]
      Runs every controller variant of a scenario (config/scenarios/) on the same rig,
      reference, disturbances and seed in virtual time and prints the papers' table; writes
      DIR/summary.json, DIR/summary.csv and DIR/<variant>/telemetry.csv (PNG plots with --plots).
  rigd fault-matrix [--out DIR] [--virtual-only]
      Injects every fault the sim can (sensor open circuit, stuck, spike, noise, drift, NaN,
      supply loss, valve null shift, stuck spool, specimen failure, HAL errors, e-stop, RT stall,
      overruns, SIGTERM) into the default job with commissioned limits and prints the matrix
      (expected action, action taken, cycles to safe, true force beyond the limit, dropped
      records, reset and re-arm); writes DIR/fault-matrix.json. Exit 3 if a row fails.
  rigd serve --config FILE [--log-level trace|debug|info|warn|error] [--socket PATH]
      The daemon: opens the HAL with outputs safe, runs the loop on the real clock in SAFE and
      takes operator commands on the control socket (serve.socket.path, default
      /run/rigd/rigd.sock; drive it with rigctl). Telemetry and events go to
      run.out_dir/<UTC start time>/. SIGTERM or SIGINT: hydraulics off, outputs safe, exit 0.
  rigd plot RUN_DIR [--out DIR]
      PNG figures of a run like the papers': reference and response, tracking error, command
      (valve or drive speed) and controller internals per channel, from RUN_DIR/telemetry.csv
      (needs python3-matplotlib); written to DIR (default RUN_DIR).
  rigd check-config FILE...
      Validates rig files and scenarios and prints every error (file:line:column: key: message).
  rigd safe-outputs --config FILE
      Drives every output of the rig file's HAL to its safe value (valves at null, hydraulics
      off) and exits: the systemd unit's stop hook, since a D/A holds its last value when the
      process dies.
  rigd hwcheck --config FILE [--loopback OUTDEV:CH=INDEV:CH] [--points N] [--samples N]
               [--tolerance-mV X]
      Commissioning of a hal.backend: daq rig: lists boards, subdevices, ranges and
      calibration, reads every configured channel (raw counts, volts, scaled value, fault) and,
      with --loopback, writes a voltage staircase on an analog output wired to an analog input
      and prints the gain and offset errors (exit 4 when the largest error exceeds the
      tolerance, default 20 mV).
  rigd --help

exit codes: 0 ok, 1 usage, 2 configuration error, 3 fault during the run, 4 HAL error,
            5 real-time set-up refused (realtime: enforce), 6 telemetry/metrics write error
)";
}

std::optional<std::string> parse_run_options(const std::vector<std::string>& args,
                                             RunOptions& out) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto next = [&]() -> std::optional<std::string> {
      if (i + 1 >= args.size()) return std::nullopt;
      return args[++i];
    };
    if (a == "--quiet" || a == "-q") {
      out.quiet = true;
      continue;
    }
    if (a != "--config" && a != "--duration" && a != "--clock" && a != "--set" && a != "--out") {
      return "unknown option '" + a + "'";
    }
    const auto value = next();
    if (!value) return "option " + a + " needs a value";
    if (a == "--config") {
      out.config = *value;
    } else if (a == "--duration") {
      double d = 0.0;
      const auto* end = value->data() + value->size();
      const auto [p, ec] = std::from_chars(value->data(), end, d);
      if (ec != std::errc() || p != end || !(d > 0.0)) {
        return "--duration needs a positive number of seconds, got '" + *value + "'";
      }
      out.duration_s = d;
    } else if (a == "--clock") {
      if (*value != "virtual" && *value != "real") {
        return "--clock must be virtual or real, got '" + *value + "'";
      }
      out.clock = *value;
    } else if (a == "--set") {
      if (value->find('=') == std::string::npos) {
        return "--set needs key.path=value, got '" + *value + "'";
      }
      out.overrides.push_back(*value);
    } else {
      out.out_dir = *value;
    }
  }
  return std::nullopt;
}

int main_entry(int argc, char** argv) {
  // Diagnostics go to stderr; stdout carries the run's summary only.
  if (!spdlog::get("rigd")) spdlog::set_default_logger(spdlog::stderr_color_mt("rigd"));
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << usage();
    return args.empty() ? kExitUsage : kExitOk;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  if (command == "run") {
    RunOptions options;
    if (const auto err = parse_run_options(args, options)) {
      std::cerr << "rigd run: " << *err << "\n\n" << usage();
      return kExitUsage;
    }
    return run_command(options);
  }
  if (command == "compare") {
    CompareOptions options;
    if (const auto err = parse_compare_options(args, options)) {
      std::cerr << "rigd compare: " << *err << "\n\n" << usage();
      return kExitUsage;
    }
    return compare_command(options);
  }
  if (command == "serve") {
    ServeOptions options;
    if (const auto err = parse_serve_options(args, options)) {
      std::cerr << "rigd serve: " << *err << "\n\n" << usage();
      return kExitUsage;
    }
    return serve_command(options);
  }
  if (command == "fault-matrix") return fault_matrix_command(args);
  if (command == "plot") return plot_command(args);
  if (command == "safe-outputs") return safe_outputs_command(args);
  if (command == "hwcheck") return hwcheck_command(args);
  if (command == "check-config" || command == "--check-config") {
    if (args.empty()) {
      std::cerr << "rigd check-config: name at least one FILE\n";
      return kExitUsage;
    }
    return check_config_command(args);
  }
  std::cerr << "rigd: unknown command '" << command << "'\n\n" << usage();
  return kExitUsage;
}

}  // namespace rig::app
