#include "app/summary.hpp"

#include <cstdio>

#include "telemetry/columns.hpp"

namespace rig::app {

namespace {

std::string format(const char* fmt, auto... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

std::string histogram_line(const char* name, const telemetry::Histogram& h) {
  return format("  %-11s p50 %8.1f   p99 %8.1f   p99.9 %8.1f   max %8.1f\n", name,
                h.percentile(50.0), h.percentile(99.0), h.percentile(99.9), h.max());
}

}  // namespace

std::string window_text(const telemetry::Window& w, double run_end_s) {
  if (run_end_s < w.start_s) {
    return format("%.2f.. s: the run ended at %.2f s, before the window (no samples)", w.start_s,
                  run_end_s);
  }
  return format("%.2f..%.2f s%s", w.start_s, std::min(w.end_s, run_end_s),
                w.whole_run_fallback ? " (whole run)" : "");
}

std::string summary_text(const RunResult& r, const RigSetup& setup) {
  std::string s;
  s += "rigd run: " + setup.source;
  if (!setup.description.empty()) s += " (" + setup.description + ")";
  s += format("\n  backend %s, %s clock, period %.3f ms, test %.2f s + fade %.2f s\n\n",
              std::string(setup.backend->name()).c_str(),
              setup.clock == ClockKind::virtual_time ? "virtual" : "real",
              setup.loop.period_s * 1e3, setup.plan.duration_s, setup.plan.fade_s);
  s += format("  %-10s %-10s %12s %12s %12s %12s   %s\n", "channel", "controller", "PE", "RMSE",
              "mean|e|", "std|e|", "window");
  for (const auto& c : r.channels) {
    const char* unit = telemetry::unit_of(c.controlled);
    s += format("  %-10s %-10s %10.4g %-1s %10.4g %-1s %10.4g %-1s %10.4g %-1s   %s\n",
                c.name.c_str(), c.controller.c_str(), c.metrics.pe, unit, c.metrics.rmse, unit,
                c.metrics.mean_abs, unit, c.metrics.std_abs, unit,
                window_text(c.window, r.duration_s).c_str());
  }
  s += format(
      "\nloop: %llu cycles, %llu overruns, %llu skipped ticks, %llu records written, "
      "%llu dropped\n",
      static_cast<unsigned long long>(r.stats.cycles),
      static_cast<unsigned long long>(r.stats.overruns),
      static_cast<unsigned long long>(r.stats.skipped_ticks),
      static_cast<unsigned long long>(r.records_written),
      static_cast<unsigned long long>(r.dropped_records));
  s += histogram_line("latency_us", r.stats.latency_us);
  s += histogram_line("compute_us", r.stats.compute_us);
  for (const auto& c : r.channels) {
    if (!c.warning.empty())
      s += "WARNING channel " + c.name + " (" + c.controller + "): " + c.warning + "\n";
  }
  std::size_t indications = 0;
  for (const auto& e : r.events) {
    if (e.kind == safety::EventKind::limit_tripped && !safety::faults(e.action)) ++indications;
  }
  if (r.trip.code == safety::FaultCode::none) {
    s +=
        format("faults: none; %zu limit event(s) below interlock grade; station %s; outputs safe\n",
               indications, std::string(safety::name(r.final_state)).c_str());
  } else {
    s += format("FAULT at t = %.4f s: %s; outputs safe\n", r.trip.t_s, describe_trip(r).c_str());
    // The backend's reason, which the trip's code ("HAL read failed") cannot carry.
    if (!r.hal_detail.empty()) {
      s += "  " + std::string(setup.backend->name()) + ": " + r.hal_detail + "\n";
    }
  }
  s += "telemetry: " + r.telemetry_csv.string() + "\nmetrics:   " + r.metrics_json.string() +
       "\nevents:    " + r.events_jsonl.string() + "\n";
  if (!r.flight_recording.empty()) s += "flight recording: " + r.flight_recording.string() + "\n";
  return s;
}

std::string describe_trip(const RunResult& r) {
  const auto& t = r.trip;
  std::string what(safety::describe(t.code));
  if (t.code == safety::FaultCode::limit || t.code == safety::FaultCode::invalid_feedback) {
    what += std::string(": ") + std::string(safety::name(t.quantity));
  }
  const char* channel = t.channel < r.channels.size() ? r.channels[t.channel].name.c_str() : "?";
  const bool has_limit = t.code == safety::FaultCode::limit ||
                         t.code == safety::FaultCode::overruns ||
                         t.code == safety::FaultCode::overrun_budget;
  if (!has_limit) return format("%s (channel %s, value %.6g)", what.c_str(), channel, t.value);
  return format("%s (channel %s, value %.6g, limit %.6g)", what.c_str(), channel, t.value, t.limit);
}

}  // namespace rig::app
