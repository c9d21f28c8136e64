#include "control/output_limit.hpp"

#include <sstream>

namespace rig::control {

std::string command_key(std::string_view stem, const ChannelContext& channel) {
  return std::string(stem) + (channel.actuator == Actuator::valve ? "_V" : "_radps");
}

double read_output_limit(config::Reader& r, const ChannelContext& channel) {
  const std::string key = command_key("output_limit", channel);
  const double max = channel.command_limit();
  const double limit = r.number(key, config::Range::positive(), max);
  if (limit > max) {
    std::ostringstream s;
    s << "must not exceed the channel's "
      << (channel.actuator == Actuator::valve ? "valve limit of " : "drive speed limit of ") << max
      << (channel.actuator == Actuator::valve ? " V" : " rad/s");
    r.error(key, s.str());
    return max;
  }
  return limit;
}

}  // namespace rig::control
