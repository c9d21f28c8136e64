#include "telemetry/window.hpp"

#include <algorithm>
#include <cmath>

namespace rig::telemetry {
namespace {

WindowConfig read_window_map(config::Reader w) {
  WindowConfig c;
  const bool periods = w.has("last_periods");
  const bool range = w.has("from_s") || w.has("to_s");
  if (periods && range) {
    w.error("last_periods", "give either last_periods or from_s/to_s, not both");
  }
  if (periods) {
    c.kind = WindowKind::last_periods;
    c.periods = w.integer("last_periods", 1, 1'000'000);
  } else if (range) {
    c.kind = WindowKind::range;
    c.from_s = w.number("from_s", config::Range::non_negative(), 0.0);
    c.to_s = w.number("to_s", config::Range::positive(), c.to_s);
    if (c.to_s <= c.from_s) w.error("to_s", "must be greater than from_s");
  } else {
    w.error("last_periods", "expected last_periods, or from_s and/or to_s");
  }
  w.done();
  return c;
}

}  // namespace

Window resolve_window(const WindowConfig& cfg, double duration_s, double period_s) {
  const bool finite_run = std::isfinite(duration_s);
  Window w;
  w.end_s = finite_run ? duration_s : std::numeric_limits<double>::infinity();
  switch (cfg.kind) {
    case WindowKind::all:
      break;
    case WindowKind::last_periods:
      if (period_s > 0.0 && finite_run) {
        w.start_s = std::max(0.0, duration_s - static_cast<double>(cfg.periods) * period_s);
      } else {
        w.whole_run_fallback = true;
      }
      break;
    case WindowKind::range:
      w.start_s = cfg.from_s;
      w.end_s = std::min(cfg.to_s, w.end_s);
      break;
  }
  return w;
}

MetricsConfig read_metrics_config(config::Reader& r) {
  MetricsConfig c;
  if (r.has("window") && !r.is_map("window")) {
    c.window.kind = r.choice<WindowKind>("window", {{"all", WindowKind::all}});
  } else if (auto w = r.optional_child("window")) {
    c.window = read_window_map(*w);
  }
  r.done();
  return c;
}

}  // namespace rig::telemetry
