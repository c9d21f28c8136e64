#include "app/compare_command.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/exit_codes.hpp"
#include "app/summary.hpp"
#include "app/telemetry_csv.hpp"
#include "rt/cycle.hpp"
#include "telemetry/columns.hpp"
#include "telemetry/json_writer.hpp"

#ifndef RIG_PLOT_SCRIPT
#define RIG_PLOT_SCRIPT ""
#endif
#ifndef RIG_INSTALLED_PLOT_SCRIPT
#define RIG_INSTALLED_PLOT_SCRIPT ""
#endif

namespace rig::app {

namespace {

std::string default_out_dir(const std::string& scenario) {
  return (std::filesystem::path("runs/compare") / std::filesystem::path(scenario).stem()).string();
}

std::string fault_name(const RunResult& r) {
  return std::string(safety::code_name(r.trip.code));
}

std::string summary_json(const CompareResult& c, const Scenario& s) {
  telemetry::JsonWriter j;
  j.begin_array();
  for (const auto& v : c.variants) {
    const auto& ch = v.run.channels.front();
    j.begin_object()
        .field("variant", v.variant)
        .field("controller", ch.controller)
        .field("pe", ch.metrics.pe)
        .field("rmse", ch.metrics.rmse)
        .field("mean_abs", ch.metrics.mean_abs)
        .field("std_abs", ch.metrics.std_abs)
        .field("unit", telemetry::unit_of(ch.controlled))
        .field("cycles", v.run.stats.cycles)
        .field("dropped_records", v.run.dropped_records)
        .field("fault", fault_name(v.run))
        .field("warning", v.run.channels.front().warning)
        .field("telemetry", v.slug + "/telemetry.csv");
    // The top-level figures are channel 0's (the channel the scenario compares); every
    // channel's are listed too (paper 002: the load simulator's force error beside the EHA's).
    j.key("channels").begin_array();
    for (const auto& each : v.run.channels) {
      j.begin_object()
          .field("channel", each.name)
          .field("controller", each.controller)
          .field("pe", each.metrics.pe)
          .field("rmse", each.metrics.rmse)
          .field("mean_abs", each.metrics.mean_abs)
          .field("std_abs", each.metrics.std_abs)
          .field("unit", telemetry::unit_of(each.controlled))
          .end_object();
    }
    j.end_array();
    if (v.step.valid) {
      j.key("step")
          .begin_object()
          .field("rise_s", v.step.rise_s)
          .field("overshoot_pct", v.step.overshoot_pct)
          .field("settling_s", v.step.settling_s)
          .field("final_error", v.step.final_error)
          .end_object();
    }
    j.field("scenario", s.title).end_object();
  }
  j.end_array();
  return j.str();
}

std::string summary_csv(const CompareResult& c) {
  std::string out =
      "variant,controller,unit,pe,rmse,mean_abs,std_abs,cycles,dropped_records,fault\n";
  for (const auto& v : c.variants) {
    const auto& ch = v.run.channels.front();
    char line[512];
    std::snprintf(line, sizeof line, "\"%s\",%s,%s,%.17g,%.17g,%.17g,%.17g,%llu,%llu,%s\n",
                  v.variant.c_str(), ch.controller.c_str(), telemetry::unit_of(ch.controlled),
                  ch.metrics.pe, ch.metrics.rmse, ch.metrics.mean_abs, ch.metrics.std_abs,
                  static_cast<unsigned long long>(v.run.stats.cycles),
                  static_cast<unsigned long long>(v.run.dropped_records),
                  fault_name(v.run).c_str());
    out += line;
  }
  return out;
}

std::string table(const CompareResult& c, const Scenario& s) {
  std::string out = "rigd compare: " + s.file + "\n  " + s.title + "\n\n";
  int width = 7;
  int cwidth = 10;
  for (const auto& v : c.variants) {
    width = std::max(width, static_cast<int>(v.variant.size()));
    for (const auto& ch : v.run.channels) {
      width = std::max(width, 2 + static_cast<int>(ch.name.size()));
      cwidth = std::max(cwidth, static_cast<int>(ch.controller.size()));
    }
  }
  char line[512];
  std::snprintf(line, sizeof line, "  %-*s %-*s %11s %11s %11s %11s %8s %8s  %s\n", width,
                "variant", cwidth, "controller", "PE", "RMSE", "mean|e|", "std|e|", "cycles",
                "dropped", "fault");
  out += line;
  for (const auto& v : c.variants) {
    // One row per channel; a second channel's row (a load simulator) is indented under it.
    for (std::size_t i = 0; i < v.run.channels.size(); ++i) {
      const auto& ch = v.run.channels[i];
      const char* u = telemetry::unit_of(ch.controlled);
      const std::string label = i == 0 ? v.variant : "  " + ch.name;
      std::snprintf(
          line, sizeof line,
          "  %-*s %-12s %9.4g %-1s %9.4g %-1s %9.4g %-1s %9.4g %-1s %8llu %8llu  %s\n", width,
          label.c_str(), ch.controller.c_str(), ch.metrics.pe, u, ch.metrics.rmse, u,
          ch.metrics.mean_abs, u, ch.metrics.std_abs, u,
          static_cast<unsigned long long>(v.run.stats.cycles),
          static_cast<unsigned long long>(v.run.dropped_records),
          v.run.trip.code == safety::FaultCode::none || i > 0 ? "-" : fault_name(v.run).c_str());
      out += line;
    }
  }
  for (const auto& v : c.variants) {
    for (const auto& ch : v.run.channels) {
      if (!ch.warning.empty()) out += "  WARNING " + v.variant + ": " + ch.warning + "\n";
    }
  }
  if (s.step_analysis) {
    std::snprintf(line, sizeof line, "\n  %-*s %10s %11s %11s %12s\n", width, "step response",
                  "rise 10-90", "overshoot", "settle 2 %", "final error");
    out += line;
    for (const auto& v : c.variants) {
      if (!v.step.valid) {
        std::snprintf(line, sizeof line, "  %-*s %10s\n", width, v.variant.c_str(), "no step");
      } else {
        std::snprintf(line, sizeof line, "  %-*s %7.1f ms %9.1f %% %8.1f ms %10.4g %s\n", width,
                      v.variant.c_str(), 1e3 * v.step.rise_s, v.step.overshoot_pct,
                      1e3 * v.step.settling_s, v.step.final_error,
                      telemetry::unit_of(v.run.channels.front().controlled));
      }
      out += line;
    }
  }
  if (!c.variants.empty()) {
    // The window as the longest variant filled it: a variant that tripped early is visible in
    // its fault column, not as a window that ends before it starts.
    double end_s = 0.0;
    for (const auto& v : c.variants) end_s = std::max(end_s, v.run.duration_s);
    out += "\n  metrics window " +
           window_text(c.variants.front().run.channels.front().window, end_s) + "\n";
  }
  return out;
}

// Step figures of channel 0 over the test phase proper (state running, before the fade-out).
telemetry::StepResponse step_of(const RunResult& r) {
  const auto& ch = r.channels.front();
  const std::string unit = telemetry::unit_of(ch.controlled);
  const std::string measured =
      ch.controlled == ControlledVariable::force ? "force_N" : "position_m";
  const auto cols = read_telemetry_columns(
      r.telemetry_csv, {"t_s", "state", ch.name + ".reference_" + unit, ch.name + "." + measured});
  if (!cols) return {};
  std::vector<double> t, ref, y;
  for (std::size_t i = 0; i < (*cols)[0].size(); ++i) {
    if ((*cols)[1][i] != static_cast<double>(safety::StationState::running)) continue;
    t.push_back((*cols)[0][i]);
    ref.push_back((*cols)[2][i]);
    y.push_back((*cols)[3][i]);
  }
  return telemetry::analyse_step(t, ref, y);
}

bool write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  return static_cast<bool>(f);
}

// The plotting script beside the sources (a build tree) or where `install` put it.
std::string plot_script() {
  for (const char* candidate : {RIG_PLOT_SCRIPT, RIG_INSTALLED_PLOT_SCRIPT}) {
    if (*candidate != '\0' && std::filesystem::exists(candidate)) return candidate;
  }
  return "";
}

void make_plots(const std::string& out_dir) {
  const std::string script = plot_script();
  if (script.empty()) {
    std::cerr << "plots skipped: plot_compare.py is not installed\n";
    return;
  }
  // Debian's python3 (not a user's pyenv shim) is the one that sees python3-matplotlib.
  const std::string python =
      std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " '" + script + "' '" + out_dir + "'";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::cerr << "plots skipped: " << cmd << " failed (exit " << rc
              << "); install python3-matplotlib (Debian) for --plots\n";
  }
}

}  // namespace

std::optional<std::string> parse_compare_options(const std::vector<std::string>& args,
                                                 CompareOptions& out) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--plots") {
      out.plots = true;
    } else if (a == "--quiet" || a == "-q") {
      out.quiet = true;
    } else if (a == "--scenario" || a == "--out" || a == "--set") {
      if (i + 1 >= args.size()) return "option " + a + " needs a value";
      const std::string& value = args[++i];
      if (a == "--scenario") {
        out.scenario = value;
      } else if (a == "--out") {
        out.out_dir = value;
      } else if (value.find('=') == std::string::npos) {
        return "--set needs key.path=value, got '" + value + "'";
      } else {
        out.overrides.push_back(value);
      }
    } else {
      return "unknown option '" + a + "'";
    }
  }
  if (out.scenario.empty()) return "--scenario FILE is required";
  return std::nullopt;
}

CompareResult run_compare(const Scenario& scenario, const CompareOptions& options) {
  CompareResult c;
  c.out_dir = options.out_dir.empty() ? default_out_dir(scenario.file) : options.out_dir;
  for (const auto& v : scenario.variants) {
    Variant variant = v;
    // Virtual time for every variant: the comparison is deterministic for the scenario's seed.
    variant.sets.push_back("run.clock=virtual");
    variant.sets.push_back("run.out_dir=" + (std::filesystem::path(c.out_dir) / v.slug).string());
    RigSetup setup = variant_setup(scenario, variant);
    if (!setup.ok()) {
      c.exit_code = kExitConfig;
      return c;
    }
    if (!options.quiet) std::cerr << "  running " << v.name << " ...\n";
    VariantResult r{v.name, v.slug, run_rig(setup), {}};
    if (r.run.channels.empty()) {
      c.exit_code = r.run.exit_code;
      std::cerr << "rigd compare: variant '" << v.name << "': " << r.run.error << "\n";
      return c;
    }
    if (r.run.exit_code != kExitOk && c.exit_code == kExitOk) c.exit_code = r.run.exit_code;
    if (scenario.step_analysis) r.step = step_of(r.run);
    c.variants.push_back(std::move(r));
  }
  const std::filesystem::path out = c.out_dir;
  if (!write_file(out / "summary.json", summary_json(c, scenario) + "\n") ||
      !write_file(out / "summary.csv", summary_csv(c))) {
    c.exit_code = kExitIo;
  }
  return c;
}

int compare_command(const CompareOptions& options) {
  const Scenario scenario = load_scenario(options.scenario, options.overrides);
  if (!scenario.ok()) {
    for (const auto& e : scenario.errors) std::cerr << e.str() << "\n";
    std::cerr << "rigd compare: " << scenario.errors.size() << " configuration error"
              << (scenario.errors.size() == 1 ? "" : "s") << "; nothing was started\n";
    return kExitConfig;
  }
  const CompareResult c = run_compare(scenario, options);
  if (!c.variants.empty()) {
    std::cout << table(c, scenario);
    std::cout << "  summary:   " << (std::filesystem::path(c.out_dir) / "summary.json").string()
              << "\n  telemetry: " << c.out_dir << "/<variant>/telemetry.csv\n";
  }
  std::cout.flush();  // the plotting child writes to the same stdout
  if (options.plots && !c.variants.empty()) make_plots(c.out_dir);
  return c.exit_code;
}

}  // namespace rig::app
