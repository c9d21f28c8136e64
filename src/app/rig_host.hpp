#pragma once
// What `rigd serve` runs between the control socket and the loop: the served rig, and the two
// ways an operator changes its configuration (non-RT; the socket thread calls everything here):
//
//   reload  - re-reads the rig file as it is now on disk (a `set` made earlier is dropped: the
//             file is the configuration), SIGHUP does the same;
//   set     - the configuration it runs now plus `key.path=value`, validated by the same
//             strict reader as the file (an unknown key or a value out of range is refused with
//             its location).
//
// Either way the candidate is loaded and validated in full first (a file with errors is
// rejected, every error listed, nothing changes), then planned against the running one
// (reload_plan.hpp):
//  - only gains: the loop swaps the controllers in bumplessly, in any state;
//  - needs SAFE state: applied when the station is SAFE, by stopping the loop, closing the HAL
//    and starting the new configuration's (if its HAL fails to open, the previous configuration
//    is started again and the reply says why); refused in every other state, with each reason.
// Each applied change starts a new telemetry file in the session folder (telemetry.csv, then
// telemetry-2.csv, ...), so every file's header names the one configuration (and hash) its rows
// were made with.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/control_protocol.hpp"
#include "app/served_rig.hpp"

namespace rig::app {

struct ConfigChange {
  bool ok = false;
  protocol::ErrorCode code = protocol::ErrorCode::refused;  // when not ok
  std::string applied;                                      // "none", "gains" or "restart" when ok
  std::string message;  // for the operator: what changed, or every error or reason
};

class RigHost {
 public:
  RigHost(ServeBridge& bridge, std::filesystem::path session_dir);
  ~RigHost();

  // Opens and runs the first configuration. `warnings`: the real-time set-up's.
  SetupResult start(ConfigSource source, RigSetup setup, std::vector<std::string>& warnings);
  ConfigChange reload();
  ConfigChange set(const std::string& key, const std::string& value);
  // Stops the loop (ask the bridge to finish first) and closes the HAL.
  void stop();

  [[nodiscard]] const ServedRig& rig() const noexcept { return *rig_; }
  // Counts configurations applied (starts at 1): the socket's static status follows it.
  [[nodiscard]] std::uint64_t generation() const noexcept { return generation_; }

 private:
  ConfigChange apply(ConfigSource source);
  ConfigChange restart(ConfigSource source, RigSetup candidate, RigNodes nodes,
                       const ReloadPlan& plan);
  std::filesystem::path next_csv();

  ServeBridge& bridge_;
  std::filesystem::path dir_;
  std::unique_ptr<ServedRig> rig_;
  std::uint64_t generation_ = 0;
  unsigned files_ = 0;
};

// The rig file's text, read once: what serve starts from and a reload re-reads. Empty when the
// file cannot be read.
std::optional<ConfigSource> read_config_source(const std::string& file);

// `set`'s key as an override path of the rig file: "channels.<name>." becomes the channel's
// index, and a key outside every top-level section ("controller.kp") means the only channel's
// (an error naming the channels when there are several). Exposed for tests.
struct SetPath {
  std::string path;
  std::string error;  // non-empty when the key cannot be resolved
};
SetPath resolve_set_key(const std::string& key, const std::vector<std::string>& channel_names);

}  // namespace rig::app
