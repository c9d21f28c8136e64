#pragma once
// The configuration hash shown in telemetry headers, metrics.json and `rigd serve`'s status.
//
// Definition: SHA-256 (lower-case hex) of the exact bytes of the rig file as read from disk
// (or of the embedded default's text), followed, for each override in the order it was applied,
// by one NUL byte and the override's text ("controller.kp=0.002" for a --set; a scenario
// variant's subtree as "path=<YAML dump>"). With no overrides it is `sha256sum FILE`.
//
// Why the source bytes and not the applied YAML tree: the bytes are what an operator can hash
// again with standard tools and find in version control, and a YAML re-emission is not stable
// across yaml-cpp versions. Files the rig file names (`plant: rigs/x.yaml`) are not hashed:
// their path is in the hashed text, their contents are not. Non-RT.

#include <string>
#include <string_view>
#include <vector>

namespace rig::telemetry {

[[nodiscard]] std::string config_hash(std::string_view file_bytes,
                                      const std::vector<std::string>& overrides);

}  // namespace rig::telemetry
