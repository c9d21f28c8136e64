#include "app/rig_host.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "safety/systemd_notify.hpp"

namespace rig::app {

namespace {

using protocol::ErrorCode;

ConfigChange refused(ErrorCode code, std::string message) {
  return {false, code, {}, std::move(message)};
}

std::vector<std::string> names_of(const RigSetup& setup) {
  std::vector<std::string> names;
  for (const auto& c : setup.channels) names.push_back(c.name);
  return names;
}

std::string join_reasons(const ReloadPlan& plan) {
  std::string out;
  for (const auto& r : plan.reasons) out += "\n  " + r;
  for (const auto& c : plan.channels) {
    for (const auto& r : c.reasons) out += "\n  " + r;
  }
  return out;
}

// Waits for the RT thread's answer to a restart request; false when the loop did not answer in
// time (it is not cycling), which leaves the request to be withdrawn by the next attach().
bool wait_restart_answer(const ServeBridge& bridge, const ServedRig& rig) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (bridge.restart() == ServeBridge::Restart::requested) {
    if (rig.finished() || std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return true;
}

}  // namespace

std::optional<ConfigSource> read_config_source(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return ConfigSource{file, s.str(), {}};
}

SetPath resolve_set_key(const std::string& key, const std::vector<std::string>& channel_names) {
  const auto dot = key.find('.');
  const std::string head = key.substr(0, dot);
  if (key.empty() || head.empty()) return {{}, "set needs a key, e.g. controller.kp"};
  if (head == "channels") {
    if (dot == std::string::npos) return {{}, "set cannot replace the whole channel list"};
    const auto next = key.find('.', dot + 1);
    const std::string name = key.substr(dot + 1, next - dot - 1);
    for (std::size_t i = 0; i < channel_names.size(); ++i) {
      if (channel_names[i] == name) {
        return {"channels." + std::to_string(i) +
                    (next == std::string::npos ? std::string() : key.substr(next)),
                {}};
      }
    }
    return {key, {}};  // an index (channels.0.x), or a name the reader will refuse
  }
  if (is_rig_section(head)) return {key, {}};
  if (channel_names.size() == 1) return {"channels.0." + key, {}};
  std::string names;
  for (const auto& n : channel_names) names += (names.empty() ? "" : ", ") + n;
  return {{},
          "'" + key + "' is not a top-level section; name its channel: channels.<name>." + key +
              " (channels: " + names + ")"};
}

RigHost::RigHost(ServeBridge& bridge, std::filesystem::path session_dir)
    : bridge_(bridge), dir_(std::move(session_dir)) {}

RigHost::~RigHost() {
  stop();
}

std::filesystem::path RigHost::next_csv() {
  ++files_;
  return dir_ / (files_ == 1 ? std::string("telemetry.csv")
                             : "telemetry-" + std::to_string(files_) + ".csv");
}

SetupResult RigHost::start(ConfigSource source, RigSetup setup,
                           std::vector<std::string>& warnings) {
  RigNodes nodes = load_rig_nodes_text(source.text, source.file, source.sets);
  rig_ =
      std::make_unique<ServedRig>(std::move(source), std::move(setup), std::move(nodes), bridge_);
  if (const auto s = rig_->open(next_csv()); !s) return s;
  ++generation_;
  return rig_->run(warnings);
}

void RigHost::stop() {
  if (rig_) rig_->stop();
}

ConfigChange RigHost::reload() {
  auto source = read_config_source(rig_->source().file);
  if (!source) {
    return refused(ErrorCode::refused, "reload rejected, the running configuration is kept:\n  " +
                                           rig_->source().file + ": cannot read the file");
  }
  return apply(std::move(*source));
}

ConfigChange RigHost::set(const std::string& key, const std::string& value) {
  const SetPath path = resolve_set_key(key, names_of(rig_->setup()));
  if (!path.error.empty()) return refused(ErrorCode::bad_argument, path.error);
  ConfigSource source = rig_->source();
  const std::string prefix = path.path + "=";
  std::erase_if(source.sets, [&](const std::string& s) { return s.starts_with(prefix); });
  source.sets.push_back(prefix + value);
  return apply(std::move(source));
}

ConfigChange RigHost::apply(ConfigSource source) {
  RigSetup candidate = load_rig_text(source.text, source.file, source.sets);
  RigNodes nodes = load_rig_nodes_text(source.text, source.file, source.sets);
  const ReloadPlan plan = plan_reload(rig_->setup(), rig_->nodes(), candidate, nodes);
  if (plan.rejected) return refused(ErrorCode::bad_argument, plan.report());
  switch (plan.kind()) {
    case ChangeKind::none: {
      // An edit that changes nothing the loop does (comments, the rig description) is not
      // adopted: status and the telemetry header keep naming the bytes the loop was built from.
      std::string message = plan.report();
      if (candidate.config_hash != rig_->setup().config_hash) {
        message += "(the file's bytes changed, not what the loop does: it keeps sha256 " +
                   rig_->setup().config_hash + ")\n";
      }
      return {true, ErrorCode::refused, "none", message};
    }
    case ChangeKind::gains: {
      const ApplyResult r =
          rig_->retune(plan, std::move(source), candidate, std::move(nodes), next_csv());
      if (!r.ok) return refused(ErrorCode::busy, r.message);
      ++generation_;
      spdlog::info("{}", r.message);
      return {true, ErrorCode::refused, "gains", r.message};
    }
    case ChangeKind::needs_safe:
      break;
  }
  return restart(std::move(source), std::move(candidate), std::move(nodes), plan);
}

ConfigChange RigHost::restart(ConfigSource source, RigSetup candidate, RigNodes nodes,
                              const ReloadPlan& plan) {
  const std::string reasons = join_reasons(plan);
  const auto state = bridge_.status().state;
  if (state != safety::StationState::safe) {
    return refused(ErrorCode::refused, "needs SAFE state (the station is " +
                                           std::string(safety::name(state)) +
                                           "); the running configuration is kept:" + reasons);
  }
  bridge_.request_restart();
  if (!wait_restart_answer(bridge_, *rig_) || bridge_.restart() != ServeBridge::Restart::accepted) {
    return refused(ErrorCode::refused,
                   "needs SAFE state (the station left SAFE); the running configuration is "
                   "kept:" +
                       reasons);
  }
  safety::systemd::notify_reloading();
  rig_->stop();  // the loop ended in SAFE: the HAL is driven safe and closed
  auto next = std::make_unique<ServedRig>(std::move(source), std::move(candidate), std::move(nodes),
                                          bridge_);
  std::vector<std::string> warnings;
  SetupResult up = next->open(next_csv());
  if (up) up = next->run(warnings);
  for (const auto& w : warnings) spdlog::warn("real-time: {}", w);
  if (!up) {
    next.reset();
    spdlog::error("reload: the new configuration did not start ({}); restarting the previous one",
                  up.reason);
    SetupResult back = rig_->open(next_csv());
    std::vector<std::string> ignored;
    if (back) back = rig_->run(ignored);
    safety::systemd::notify_ready();
    if (!back) {
      spdlog::critical("reload: the previous configuration did not start again either: {}",
                       back.reason);
    }
    return refused(ErrorCode::refused,
                   "reload: the new configuration did not start: " + up.reason +
                       (back ? "; the previous configuration runs again"
                             : "; the previous one did not start again either: " + back.reason));
  }
  rig_ = std::move(next);
  ++generation_;
  safety::systemd::notify_ready();
  const std::string message = "reload: applied in SAFE state (the loop restarted):" + reasons;
  spdlog::info("{}", message);
  return {true, ErrorCode::refused, "restart", message};
}

}  // namespace rig::app
