#include "app/metrics_report.hpp"

#include <fstream>

#include "telemetry/columns.hpp"
#include "telemetry/json_writer.hpp"

namespace rig::app {

namespace {

void histogram_fields(telemetry::JsonWriter& j, const telemetry::Histogram& h) {
  j.begin_object()
      .field("p50", h.percentile(50.0))
      .field("p99", h.percentile(99.0))
      .field("p99_9", h.percentile(99.9))
      .field("max", h.max())
      .field("mean", h.mean())
      .end_object();
}

void metric_fields(telemetry::JsonWriter& j, const ChannelResult& c) {
  j.field("pe", c.metrics.pe)
      .field("rmse", c.metrics.rmse)
      .field("mean_abs", c.metrics.mean_abs)
      .field("std_abs", c.metrics.std_abs)
      .field("unit", telemetry::unit_of(c.controlled))
      .field("samples", c.metrics.samples);
  j.key("window")
      .begin_object()
      .field("start_s", c.window.start_s)
      .field("end_s", c.window.end_s)
      .field("whole_run_fallback", c.window.whole_run_fallback)
      .end_object();
}

}  // namespace

std::string metrics_json(const RunResult& r, const RigSetup& setup) {
  telemetry::JsonWriter j;
  j.begin_object();
  j.field("config", setup.source);
  j.field("controller", r.channels.empty() ? std::string_view("") : r.channels.front().controller);
  j.field("duration_s", r.duration_s);
  j.field("cycles", r.stats.cycles);
  j.field("period_s", setup.loop.period_s);
  j.field("clock", setup.clock == ClockKind::virtual_time ? "virtual" : "real");
  j.field("overruns", r.stats.overruns);
  j.field("skipped_ticks", r.stats.skipped_ticks);
  j.field("dropped_records", r.dropped_records);
  j.field("records_written", r.records_written);
  if (!r.channels.empty()) metric_fields(j, r.channels.front());
  j.key("latency_us");
  histogram_fields(j, r.stats.latency_us);
  j.key("compute_us");
  histogram_fields(j, r.stats.compute_us);
  j.key("channels").begin_array();
  for (const auto& c : r.channels) {
    j.begin_object().field("name", c.name).field("controller", c.controller);
    metric_fields(j, c);
    j.end_object();
  }
  j.end_array();
  j.key("faults").begin_array();
  if (r.trip.code != safety::FaultCode::none) {
    const auto& t = r.trip;
    j.begin_object()
        .field("t_s", t.t_s)
        .field("code", static_cast<std::uint64_t>(t.code))
        .field("message", safety::describe(t.code))
        .field("channel", r.channels.size() > t.channel ? r.channels[t.channel].name : "")
        .field("value", t.value)
        .field("limit", t.limit)
        .end_object();
  }
  j.end_array();
  j.end_object();
  return j.str();
}

SetupResult write_metrics_json(const RunResult& result, const RigSetup& setup) {
  std::ofstream f(result.metrics_json);
  f << metrics_json(result, setup) << "\n";
  if (!f) return SetupResult::failure("cannot write " + result.metrics_json.string());
  return SetupResult::success();
}

}  // namespace rig::app
