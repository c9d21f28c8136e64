#include "app/reload_plan.hpp"

#include <array>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string_view>

namespace rig::app {

namespace {

constexpr std::string_view kNeedsSafe = ": needs SAFE state";

// Every top-level key rig_setup.cpp reads; `rig` (free text) is read but never compared.
constexpr std::array<std::string_view, 11> kSections{
    "rig",   "loop",     "run", "telemetry", "metrics", "watchdog", "flight_recorder",
    "serve", "channels", "hal", "tests"};

bool as_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

bool same_scalar(const std::string& a, const std::string& b) {
  if (a == b) return true;
  double x = 0.0, y = 0.0;
  return as_number(a, x) && as_number(b, y) && x == y;
}

RigNodes nodes_of(config::Document doc) {
  RigNodes nodes;
  if (!doc.root) return nodes;
  for (const auto key : kSections) {
    if (auto n = doc.root->raw(key)) nodes.sections.emplace(std::string(key), *n);
  }
  return nodes;
}

YAML::Node section(const RigNodes& nodes, const std::string& key) {
  const auto it = nodes.sections.find(key);
  return it == nodes.sections.end() ? YAML::Node{} : it->second;
}

std::set<std::string> keys_of(const YAML::Node& map) {
  std::set<std::string> keys;
  if (!map.IsMap()) return keys;
  for (const auto& kv : map) keys.insert(kv.first.as<std::string>());
  return keys;
}

// The reason a channel key's change needs SAFE state, for the keys with a specific one.
std::string why(const std::string& key) {
  if (key == "limits" || key == "validity" || key == "stop" || key == "valve_limit_V" ||
      key == "drive_speed_limit_radps") {
    return " (interlocks and saturation are armed with the channel)";
  }
  if (key == "reference" || key == "far_end") return " (a new trajectory would step the command)";
  if (key == "controlled" || key == "actuator" || key == "name") return " (what the loop closes)";
  return "";
}

ChannelChange plan_channel(std::size_t i, const rt::Channel& run_ch, const YAML::Node& run_node,
                           const rt::Channel& cand_ch, const YAML::Node& cand_node) {
  ChannelChange change{run_ch.name, ChangeKind::none, {}};
  const std::string prefix = "channels[" + std::to_string(i) + "] '" + run_ch.name + "': ";
  auto keys = keys_of(run_node);
  keys.merge(keys_of(cand_node));
  bool controller_changed = false;
  for (const auto& key : keys) {
    if (same_yaml(run_node[key], cand_node[key])) continue;
    if (key == "controller") {
      controller_changed = true;
      continue;
    }
    change.reasons.push_back(prefix + key + " changed" + why(key) + std::string(kNeedsSafe));
  }
  if (controller_changed && run_ch.controller && cand_ch.controller) {
    const auto from = run_ch.controller->type();
    const auto to = cand_ch.controller->type();
    if (from != to) {
      change.reasons.push_back(prefix + "controller type changed from " + std::string(from) +
                               " to " + std::string(to) + std::string(kNeedsSafe));
    } else if (!cand_ch.controller->bumpless_capable()) {
      change.reasons.push_back(prefix + "controller '" + std::string(to) +
                               "' has no bumpless gain change" + std::string(kNeedsSafe));
    } else if (change.reasons.empty()) {
      change.kind = ChangeKind::gains;
    }
  }
  if (!change.reasons.empty()) change.kind = ChangeKind::needs_safe;
  return change;
}

}  // namespace

bool is_rig_section(std::string_view key) noexcept {
  for (const auto s : kSections) {
    if (s == key) return true;
  }
  return false;
}

bool same_yaml(const YAML::Node& a, const YAML::Node& b) {
  if (!a.IsDefined() || !b.IsDefined()) return a.IsDefined() == b.IsDefined();
  if (a.Type() != b.Type()) return false;
  switch (a.Type()) {
    case YAML::NodeType::Scalar:
      return same_scalar(a.Scalar(), b.Scalar());
    case YAML::NodeType::Sequence:
      if (a.size() != b.size()) return false;
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (!same_yaml(a[i], b[i])) return false;
      }
      return true;
    case YAML::NodeType::Map: {
      if (a.size() != b.size()) return false;
      for (const auto& kv : a) {
        const auto key = kv.first.as<std::string>();
        if (!b[key] || !same_yaml(kv.second, b[key])) return false;
      }
      return true;
    }
    default:
      return true;  // both null
  }
}

RigNodes load_rig_nodes(const std::string& file, const std::vector<std::string>& overrides) {
  return nodes_of(config::load(file, overrides));
}

RigNodes load_rig_nodes_text(const std::string& text, const std::string& name,
                             const std::vector<std::string>& overrides) {
  return nodes_of(config::load_text(text, name, overrides));
}

ReloadPlan plan_reload(const RigSetup& running, const RigNodes& running_nodes,
                       const RigSetup& candidate, const RigNodes& candidate_nodes) {
  ReloadPlan plan;
  if (!candidate.ok()) {
    plan.rejected = true;
    for (const auto& e : candidate.errors) plan.errors.push_back(e.str());
    return plan;
  }
  for (const auto key_view : kSections) {
    const std::string key(key_view);
    if (key == "rig" || key == "channels") continue;
    if (same_yaml(section(running_nodes, key), section(candidate_nodes, key))) continue;
    if (key == "loop" && running.loop.period_s != candidate.loop.period_s) {
      std::ostringstream s;
      s << "loop.period_s changed from " << running.loop.period_s << " s to "
        << candidate.loop.period_s << " s" << kNeedsSafe;
      plan.reasons.push_back(s.str());
    } else if (key == "hal") {
      plan.reasons.push_back("hal changed (the HAL backend or its devices)" +
                             std::string(kNeedsSafe));
    } else {
      plan.reasons.push_back(key + " changed (read when the rig starts)" + std::string(kNeedsSafe));
    }
  }
  bool same_list = running.channels.size() == candidate.channels.size();
  for (std::size_t i = 0; same_list && i < running.channels.size(); ++i) {
    same_list = running.channels[i].name == candidate.channels[i].name;
  }
  if (!same_list) {
    std::string names[2];
    for (const auto* ch : {&running.channels, &candidate.channels}) {
      auto& out = names[ch == &running.channels ? 0 : 1];
      for (const auto& c : *ch) out += (out.empty() ? "" : ", ") + c.name;
    }
    plan.reasons.push_back("channel list changed from [" + names[0] + "] to [" + names[1] + "]" +
                           std::string(kNeedsSafe));
    return plan;
  }
  const YAML::Node run_list = section(running_nodes, "channels");
  const YAML::Node cand_list = section(candidate_nodes, "channels");
  for (std::size_t i = 0; i < running.channels.size(); ++i) {
    plan.channels.push_back(
        plan_channel(i, running.channels[i], run_list[i], candidate.channels[i], cand_list[i]));
  }
  return plan;
}

ChangeKind ReloadPlan::kind() const noexcept {
  if (rejected) return ChangeKind::none;
  if (!reasons.empty()) return ChangeKind::needs_safe;
  ChangeKind k = ChangeKind::none;
  for (const auto& c : channels) {
    if (c.kind == ChangeKind::needs_safe) return ChangeKind::needs_safe;
    if (c.kind == ChangeKind::gains) k = ChangeKind::gains;
  }
  return k;
}

std::string ReloadPlan::report() const {
  std::string out;
  if (rejected) {
    out = "reload rejected, the running configuration is kept:\n";
    for (const auto& e : errors) out += "  " + e + "\n";
    return out;
  }
  const ChangeKind k = kind();
  if (k == ChangeKind::none) return "reload: no change\n";
  if (k == ChangeKind::needs_safe) {
    out = "reload refused while running, the running configuration is kept:\n";
    for (const auto& r : reasons) out += "  " + r + "\n";
    for (const auto& c : channels) {
      for (const auto& r : c.reasons) out += "  " + r + "\n";
    }
    return out;
  }
  out = "reload: retuning bumplessly:";
  for (const auto& c : channels) {
    if (c.kind == ChangeKind::gains) out += " " + c.channel;
  }
  return out + "\n";
}

}  // namespace rig::app
