#include "app/rig_setup.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>

#include "app/backends.hpp"
#include "app/embedded_config.hpp"
#include "app/test_profiles.hpp"
#include "rig/control/factory.hpp"
#include "rig/reference.hpp"
#include "telemetry/config_hash.hpp"

namespace rig::app {

namespace {

using config::Range;

rt::Channel read_channel(config::Reader& r, std::size_t index, const rt::LoopConfig& loop) {
  rt::Channel c;
  c.name = r.text("name", "ch" + std::to_string(index));
  c.controlled = r.choice<ControlledVariable>(
      "controlled",
      {{"force", ControlledVariable::force}, {"position", ControlledVariable::position}},
      ControlledVariable::force);
  c.actuator = r.choice<Actuator>(
      "actuator", {{"valve", Actuator::valve}, {"drive", Actuator::drive}}, Actuator::valve);
  if (c.actuator == Actuator::valve) {
    c.valve_limit_V = r.number("valve_limit_V", Range::open_closed(0.0, 10.0), 10.0);
  } else {
    // A pump drive has no default speed: the motor's rating is the rig's, not rigd's.
    c.drive_speed_limit_radps = r.number("drive_speed_limit_radps", Range::positive());
  }
  if (auto f = r.optional_child("velocity_filter")) {
    c.velocity_filter = estimate::read_filter_config(*f);
    // The filter is discretised at the loop period; above Nyquist it has no meaning.
    const double nyquist_Hz = 0.5 / loop.period_s;
    if (c.velocity_filter.cutoff_Hz >= nyquist_Hz) {
      f->error("cutoff_Hz",
               "must be below the loop's Nyquist frequency " + std::to_string(nyquist_Hz) + " Hz");
    }
  }
  {
    auto ref = r.child("reference");
    c.reference = reference::make(ref);
  }
  if (auto far = r.optional_child("far_end")) c.far_end = reference::make(*far);
  {
    const control::ChannelContext context{c.controlled, loop.period_s, c.valve_limit_V, c.actuator,
                                          c.drive_speed_limit_radps};
    auto ctl = r.child("controller");
    c.controller = control::make(ctl, context);
  }
  if (auto lim = r.optional_child("limits")) c.safety.limits = safety::read_limit_map(*lim);
  if (auto v = r.optional_child("validity")) safety::read_validity_map(*v, c.safety);
  c.safety.used_signals = control::signal_bit(controlled_signal(c.controlled)) |
                          (c.controller ? c.controller->feedbacks() : 0u);
  if (auto stop = r.optional_child("stop")) {
    c.stop_target = stop->number("target", Range::any(), 0.0);
    c.stop_rate = stop->number("rate", Range::positive(), c.stop_rate);
    stop->done();
  }
  r.done();
  return c;
}

rt::RunPlan read_run(config::Reader& r, RigSetup& setup) {
  rt::RunPlan plan;
  plan.duration_s = r.number("duration_s", Range::positive(), 10.0);
  plan.fade_s = r.number("fade_s", Range::non_negative(), 0.5);
  plan.post_fault_s = r.number("post_fault_s", Range::non_negative(), 0.1);
  if (auto seq = r.optional_child("sequence")) {
    plan.low_s = seq->number("low_s", Range::non_negative(), plan.low_s);
    plan.high_s = seq->number("high_s", Range::non_negative(), plan.high_s);
    plan.hold_timeout_s = seq->number("hold_timeout_s", Range::positive(), plan.hold_timeout_s);
    seq->done();
  }
  setup.clock = r.choice<ClockKind>(
      "clock", {{"virtual", ClockKind::virtual_time}, {"real", ClockKind::real_time}},
      ClockKind::virtual_time);
  setup.out_dir = r.text("out_dir", "runs/latest");
  r.done();
  return plan;
}

void read_root(config::Reader& root, RigSetup& setup) {
  setup.description = root.text("rig", "");
  {
    auto loop = root.optional_child("loop");
    if (loop) {
      setup.loop = rt::read_loop_config(*loop);
    }
  }
  if (auto run = root.optional_child("run")) {
    setup.plan = read_run(*run, setup);
  }
  setup.plan.period_s = setup.loop.period_s;
  if (auto t = root.optional_child("telemetry"))
    setup.telemetry = telemetry::read_telemetry_config(*t);
  if (auto m = root.optional_child("metrics")) setup.metrics = telemetry::read_metrics_config(*m);

  // A virtual-time run shares the CPU with whatever else runs, so its heartbeat may pause for
  // reasons that are no stall of a real rig; unless configured, its watchdog is lenient.
  setup.watchdog.timeout_s = setup.clock == ClockKind::real_time ? 0.1 : 2.0;
  if (auto w = root.optional_child("watchdog")) setup.watchdog = safety::read_monitor_config(*w);
  if (auto f = root.optional_child("flight_recorder")) {
    setup.recorder = telemetry::read_flight_recorder_config(*f);
    if (setup.recorder.post_trigger_s > setup.plan.post_fault_s) {
      f->error("post_trigger_s", "must not exceed run.post_fault_s (" +
                                     std::to_string(setup.plan.post_fault_s) +
                                     " s): the run ends before the window after a trip fills");
    }
  } else {
    setup.recorder.post_trigger_s =
        std::min(setup.recorder.post_trigger_s, setup.plan.post_fault_s);
  }

  if (auto s = root.optional_child("serve")) setup.serve = read_serve_config(*s);

  auto channels = root.list("channels", 1, kMaxChannels);
  for (std::size_t i = 0; i < channels.size(); ++i) {
    setup.channels.push_back(read_channel(channels[i], i, setup.loop));
  }
  for (std::size_t i = 0; i < setup.channels.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (setup.channels[i].name == setup.channels[j].name) {
        channels[i].error("name", "duplicate channel name '" + setup.channels[i].name + "'");
      }
    }
  }
  setup.plan.tests = std::make_shared<const std::vector<rt::TestProfile>>(
      read_test_profiles(root, setup.channels));
  {
    auto hal = root.child("hal");
    setup.backend = make_backend(hal, setup.channels.size(), setup.loop.period_s);
  }
  root.done();
}

RigSetup finish(config::Document doc, std::string source, std::string hash) {
  RigSetup setup;
  setup.source = std::move(source);
  setup.config_hash = std::move(hash);
  if (doc.root) read_root(*doc.root, setup);
  config::report_unapplied_overrides(*doc.context);
  setup.errors = doc.context->errors;
  return setup;
}

}  // namespace

RigSetup load_rig(const std::string& file, const std::vector<std::string>& overrides,
                  const std::vector<config::NodeOverride>& node_overrides) {
  // An unreadable file hashes as empty; config::load reports it and the setup never runs.
  std::ifstream f(file, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
  // In the order config::load applies them: subtrees first, then --set.
  std::vector<std::string> applied;
  for (const auto& n : node_overrides) applied.push_back(n.path + "=" + YAML::Dump(n.value));
  applied.insert(applied.end(), overrides.begin(), overrides.end());
  return finish(config::load(file, overrides, node_overrides), file,
                telemetry::config_hash(bytes, applied));
}

RigSetup load_rig_text(const std::string& text, const std::string& name,
                       const std::vector<std::string>& overrides) {
  return finish(config::load_text(text, name, overrides), name,
                telemetry::config_hash(text, overrides));
}

RigSetup load_embedded_default(const std::vector<std::string>& overrides) {
  register_embedded_files();
  const std::string text(embedded_default_text());
  return finish(config::load_text(text, kEmbeddedDefaultName, overrides), kEmbeddedDefaultName,
                telemetry::config_hash(text, overrides));
}

telemetry::Columns telemetry_columns(const RigSetup& setup) {
  std::vector<telemetry::ChannelLayout> layout;
  for (const auto& c : setup.channels) {
    telemetry::ChannelLayout l{c.name, c.controlled, {}};
    for (const auto name : c.controller->internal_names()) l.internal_names.emplace_back(name);
    layout.push_back(std::move(l));
  }
  return telemetry::Columns(std::move(layout));
}

}  // namespace rig::app
