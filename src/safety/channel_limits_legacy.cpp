#include "rig/config.hpp"
#include "safety/interlock.hpp"

namespace rig::safety {
ChannelLimits read_channel_limits(config::Reader& r);
namespace {
Limit read_limit(config::Reader& parent, std::string_view key) {
  Limit limit;
  auto r = parent.optional_child(key);
  if (!r) return limit;
  limit.lower = r->number("lower", config::Range::any(), limit.lower);
  limit.upper = r->number("upper", config::Range::any(), limit.upper);
  r->done();
  return limit;
}
}  // namespace
ChannelLimits read_channel_limits(config::Reader& r) {
  ChannelLimits limits;
  limits.force_N = read_limit(r, "force_N");
  limits.position_m = read_limit(r, "position_m");
  r.done();
  return limits;
}
}  // namespace rig::safety
