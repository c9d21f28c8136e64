#include "safety/channel_safety.hpp"

namespace rig::safety {

std::vector<LimitSpec> read_limit_map(config::Reader& limits) {
  std::vector<LimitSpec> out;
  for (std::size_t q = 0; q < kQuantityCount; ++q) {
    read_limits(limits, static_cast<Quantity>(q), out);
  }
  limits.done();
  return out;
}

std::array<ValiditySpec, kSignalCount> read_validity_map(config::Reader& validity) {
  std::array<ValiditySpec, kSignalCount> out{};
  for (std::size_t s = 0; s < kSignalCount; ++s) {
    if (auto r = validity.optional_child(limit_key(static_cast<Quantity>(s)))) {
      out[s] = read_validity(*r);
    }
  }
  validity.done();
  return out;
}

}  // namespace rig::safety
