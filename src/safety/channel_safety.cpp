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

void read_validity_map(config::Reader& validity, ChannelSafety& out) {
  using config::Range;
  for (std::size_t s = 0; s < kSignalCount; ++s) {
    if (auto r = validity.optional_child(limit_key(static_cast<Quantity>(s)))) {
      out.validity[s] = read_validity(*r);
    }
  }
  if (auto r = validity.optional_child("force_vs_pressure")) {
    ForceCrossCheck& c = out.force_cross_check;
    c.enabled = true;
    c.area_a_m2 = r->number("area_a_m2", Range::positive());
    c.area_b_m2 = r->number("area_b_m2", Range::non_negative());
    c.tolerance_N = r->number("tolerance_N", Range::positive());
    c.persistence = static_cast<std::uint32_t>(r->integer("persistence", 1, 1000000, 1));
    r->done();
  }
  validity.done();
}

}  // namespace rig::safety
