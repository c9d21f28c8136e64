#pragma once
// Which part of a run the performance indexes are computed over.
//
// YAML (the metrics map):
//   metrics: {window: all}                      # the whole run (default)
//   metrics: {window: {last_periods: 3}}        # the last 3 periods of a periodic reference
//   metrics: {window: {from_s: 10, to_s: 20}}   # an explicit interval; to_s may be omitted
//
// Paper 001 reports its indexes (27)-(29) "during the last three cycles" (Table 2), "the last
// five cycles" (Table 3) and "the last ten cycles" (Table 4) of the sinusoidal reference, to
// measure the final tracking performance after adaptation; last_periods reproduces that.

#include <cstdint>
#include <limits>

#include "rig/config.hpp"

namespace rig::telemetry {

enum class WindowKind : std::uint8_t { all, last_periods, range };

struct WindowConfig {
  WindowKind kind = WindowKind::all;
  std::int64_t periods = 0;  // last_periods
  double from_s = 0.0;       // range
  double to_s = std::numeric_limits<double>::infinity();
};

struct MetricsConfig {
  WindowConfig window;
};

// A resolved window, closed: samples with start_s <= t <= end_s count.
struct Window {
  double start_s = 0.0;
  double end_s = std::numeric_limits<double>::infinity();
  // True when last_periods was asked for but could not be honoured (non-periodic reference or
  // unknown run duration) and the whole run is used instead.
  bool whole_run_fallback = false;
};

// Resolves `cfg` for a run of `duration_s` (infinity = until stopped) whose reference repeats
// with `period_s` (0 = not periodic). last_periods gives [max(0, duration - N*period), duration];
// it falls back to the whole run when the reference is not periodic or the duration is not
// finite, since "the last N periods" is then undefined before the run ends. A range is clipped
// to the run. Must be resolved before the run: the accumulators filter on the fly.
[[nodiscard]] Window resolve_window(const WindowConfig& cfg, double duration_s, double period_s);

// Non-RT. `r` is the metrics map; calls r.done().
MetricsConfig read_metrics_config(config::Reader& r);

}  // namespace rig::telemetry
