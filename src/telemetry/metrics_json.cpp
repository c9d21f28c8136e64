#include "telemetry/metrics_json.hpp"

#include <fstream>
#include <system_error>

#include "telemetry/json_writer.hpp"

namespace rig::telemetry {
namespace {

void write_duration(JsonWriter& j, std::string_view key, const DurationSummary& d) {
  j.key(key).begin_object();
  j.field("count", d.count);
  j.field("p50", d.p50).field("p99", d.p99).field("p99_9", d.p99_9);
  j.field("max", d.max).field("mean", d.mean);
  j.end_object();
}

void write_indexes(JsonWriter& j, const Metrics& m) {
  j.field("pe", m.pe).field("rmse", m.rmse).field("mean_abs", m.mean_abs);
  j.field("std_abs", m.std_abs);
}

}  // namespace

DurationSummary summarize(const Histogram& h) noexcept {
  return {h.count(), h.percentile(50.0), h.percentile(99.0), h.percentile(99.9), h.max(), h.mean()};
}

std::string to_json(const RunReport& r) {
  JsonWriter j;
  j.begin_object();
  j.field("controller", r.controller).field("rig", r.rig);
  j.field("duration_s", r.duration_s).field("cycles", r.cycles).field("overruns", r.overruns);
  j.field("dropped_records", r.dropped_records);

  const Metrics none;
  const Metrics& top = r.channels.empty() ? none : r.channels.front().metrics;
  write_indexes(j, top);
  j.field("unit", r.channels.empty() ? std::string() : r.channels.front().unit);
  j.field("samples", top.samples);

  j.key("window").begin_object();
  j.field("start_s", r.window.start_s).field("end_s", r.window.end_s);
  j.field("whole_run_fallback", r.window.whole_run_fallback);
  j.end_object();

  write_duration(j, "latency_us", r.latency_us);
  write_duration(j, "compute_us", r.compute_us);

  j.key("channels").begin_array();
  for (const auto& c : r.channels) {
    j.begin_object();
    j.field("name", c.name).field("controller", c.controller).field("unit", c.unit);
    j.field("samples", c.metrics.samples).field("non_finite", c.metrics.non_finite);
    write_indexes(j, c.metrics);
    j.field("t_pe_s", c.metrics.t_pe_s);
    j.end_object();
  }
  j.end_array();

  j.key("faults").begin_array();
  for (const auto& f : r.faults) {
    j.begin_object().field("t_s", f.t_s).field("code", f.code).field("message", f.message);
    if (!f.detail.empty()) j.field("detail", f.detail);
    j.end_object();
  }
  j.end_array();

  j.key("info").begin_object();
  for (const auto& [k, v] : r.info) j.field(k, v);
  j.end_object();

  j.end_object();
  return j.str() + "\n";
}

SetupResult write_json(const std::filesystem::path& path, const RunReport& report) {
  const std::string text = to_json(report);
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return SetupResult::failure("cannot open " + tmp.string() + " for writing");
    out << text;
    out.flush();
    if (!out) return SetupResult::failure("cannot write " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return SetupResult::failure("cannot rename " + tmp.string() + ": " + ec.message());
  return SetupResult::success();
}

}  // namespace rig::telemetry
