#pragma once
// Plans a `rigctl reload` (or SIGHUP): compares the running rig file with its edited version and
// says, per channel, whether the edit can be applied while running or needs SAFE state. Non-RT;
// nothing here touches the running setup, which stays as it is whatever the plan says.
//
// What may change while running: only a channel's controller gains, and only for a controller
// that can take over bumplessly (Controller::bumpless_capable(): pid, fuzzy_pid). Everything
// else needs SAFE state, each with its reason:
//  - loop (the period above all), hal (the backend and its devices), the channel list (count,
//    names, order), a channel's controlled variable or actuator, the controller's type;
//  - a channel's limits, validity, stop, velocity_filter, valve_limit_V: they configure the
//    interlocks and the loop's own saturation, armed with the channel; changing a trip
//    threshold with hydraulics on is a safety decision for SAFE state, not a live edit;
//  - a channel's reference or far_end: a new trajectory starts from its own t = 0 and would
//    put a step into the reference, hence the command (no bumpless trajectory switch exists);
//  - run, telemetry, metrics, watchdog, flight_recorder, serve, tests (the named test
//    profiles, whose trajectories are built with the rig): read once at start.
// The `rig:` description is free text and ignored.
//
// Sections are compared as YAML trees after overrides (scalars as numbers when both parse as
// numbers, so 1e-3 equals 0.001). A file a section names (a HAL plant file) is compared by name
// only: an edit inside it is not seen.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "app/rig_setup.hpp"

namespace rig::app {

enum class ChangeKind : unsigned char { none, gains, needs_safe };

struct ChannelChange {
  std::string channel;  // the running channel's name
  ChangeKind kind = ChangeKind::none;
  std::vector<std::string> reasons;  // why it needs SAFE state (empty unless needs_safe)
};

struct ReloadPlan {
  bool rejected = false;
  std::vector<std::string> errors;      // every error of the edited file, "file:line:column: ..."
  std::vector<std::string> reasons;     // rig-wide changes that need SAFE state
  std::vector<ChannelChange> channels;  // one per running channel when the channel lists match

  // needs_safe if anything does, gains if some channel retunes, else none (rejected: none).
  [[nodiscard]] ChangeKind kind() const noexcept;
  // For the operator: the errors, or every reason, or what will be retuned.
  [[nodiscard]] std::string report() const;
};

// The top-level sections of a rig file after overrides, as a reload compares them.
struct RigNodes {
  std::map<std::string, YAML::Node> sections;  // absent sections are absent
};
RigNodes load_rig_nodes(const std::string& file, const std::vector<std::string>& overrides);
RigNodes load_rig_nodes_text(const std::string& text, const std::string& name,
                             const std::vector<std::string>& overrides = {});

// `candidate` is load_rig() of the edited file, `*_nodes` the matching load_rig_nodes().
ReloadPlan plan_reload(const RigSetup& running, const RigNodes& running_nodes,
                       const RigSetup& candidate, const RigNodes& candidate_nodes);

// True for the top-level keys of a rig file (loop, hal, channels, ...).
bool is_rig_section(std::string_view key) noexcept;

// Structural YAML equality as the planner uses it (exposed for tests).
bool same_yaml(const YAML::Node& a, const YAML::Node& b);

}  // namespace rig::app
