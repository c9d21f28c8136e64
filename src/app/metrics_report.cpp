#include "app/metrics_report.hpp"

#include <cstdio>

#include "app/summary.hpp"
#include "telemetry/columns.hpp"

namespace rig::app {

telemetry::RunReport make_report(const RunResult& r, const RigSetup& setup) {
  telemetry::RunReport report;
  report.controller = r.channels.empty() ? "" : r.channels.front().controller;
  report.rig = setup.description;
  report.duration_s = r.duration_s;
  report.cycles = r.stats.cycles;
  report.overruns = r.stats.overruns;
  report.dropped_records = r.dropped_records;
  if (!r.channels.empty()) report.window = r.channels.front().window;
  report.latency_us = telemetry::summarize(r.stats.latency_us);
  report.compute_us = telemetry::summarize(r.stats.compute_us);
  for (const auto& c : r.channels) {
    report.channels.push_back({c.name, c.controller, telemetry::unit_of(c.controlled), c.metrics});
  }
  if (r.trip.code != safety::FaultCode::none) {
    report.faults.push_back(
        {r.trip.t_s, std::string(safety::code_name(r.trip.code)), describe_trip(r), r.hal_detail});
  }
  report.info = {{"config", setup.source},
                 {"config_sha256", setup.config_hash},
                 {"backend", std::string(setup.backend->name())},
                 {"clock", setup.clock == ClockKind::virtual_time ? "virtual" : "real"},
                 {"period_s", std::to_string(setup.loop.period_s)},
                 {"skipped_ticks", std::to_string(r.stats.skipped_ticks)},
                 {"records_written", std::to_string(r.records_written)},
                 {"final_state", std::string(safety::name(r.final_state))},
                 {"events", r.events_jsonl.string()},
                 {"dropped_events", std::to_string(r.dropped_events)}};
  if (!r.telemetry_mat.empty()) report.info.emplace_back("telemetry_mat", r.telemetry_mat.string());
  if (!r.flight_recording.empty())
    report.info.emplace_back("flight_recording", r.flight_recording.string());
  for (const auto& c : r.channels) {
    if (!c.warning.empty()) report.info.emplace_back("warning." + c.name, c.warning);
  }
  return report;
}

SetupResult write_metrics_json(const RunResult& result, const RigSetup& setup) {
  return telemetry::write_json(result.metrics_json, make_report(result, setup));
}

}  // namespace rig::app
