#include "control/output_limit.hpp"

#include <sstream>

namespace rig::control {

double read_output_limit(config::Reader& r, const ChannelContext& channel) {
  const double limit = r.number("output_limit_V", config::Range::positive(), channel.valve_limit_V);
  if (limit > channel.valve_limit_V) {
    std::ostringstream s;
    s << "must not exceed the channel's valve limit of " << channel.valve_limit_V << " V";
    r.error("output_limit_V", s.str());
    return channel.valve_limit_V;
  }
  return limit;
}

}  // namespace rig::control
