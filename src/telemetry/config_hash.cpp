#include "telemetry/config_hash.hpp"

#include "telemetry/sha256.hpp"

namespace rig::telemetry {

std::string config_hash(std::string_view file_bytes, const std::vector<std::string>& overrides) {
  std::string bytes(file_bytes);
  for (const auto& o : overrides) {
    bytes += '\0';
    bytes += o;
  }
  return sha256_hex(bytes);
}

}  // namespace rig::telemetry
