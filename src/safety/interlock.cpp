#include "safety/interlock.hpp"

namespace rig::safety {

std::string_view describe(FaultCode code) noexcept {
  switch (code) {
    case FaultCode::none:
      return "none";
    case FaultCode::force_limit:
      return "force limit";
    case FaultCode::position_limit:
      return "position limit";
    case FaultCode::invalid_feedback:
      return "invalid feedback of the controlled variable";
    case FaultCode::non_finite_command:
      return "non-finite controller output";
    case FaultCode::controller_error:
      return "controller step failed";
    case FaultCode::overruns:
      return "consecutive deadline overruns";
    case FaultCode::hal_read:
      return "HAL read failed";
    case FaultCode::hal_write:
      return "HAL write failed";
    case FaultCode::operator_abort:
      return "aborted by the operator";
  }
  return "unknown";
}

std::string_view code_name(FaultCode code) noexcept {
  switch (code) {
    case FaultCode::none:
      return "none";
    case FaultCode::force_limit:
      return "force_limit";
    case FaultCode::position_limit:
      return "position_limit";
    case FaultCode::invalid_feedback:
      return "invalid_feedback";
    case FaultCode::non_finite_command:
      return "non_finite_command";
    case FaultCode::controller_error:
      return "controller_error";
    case FaultCode::overruns:
      return "overruns";
    case FaultCode::hal_read:
      return "hal_read";
    case FaultCode::hal_write:
      return "hal_write";
    case FaultCode::operator_abort:
      return "operator_abort";
  }
  return "unknown";
}

void Interlock::check_limits(std::uint8_t channel, const ChannelSample& y,
                             const ChannelLimits& limits, double t_s) noexcept {
  const auto check = [&](FaultCode code, double value, const Limit& limit) {
    if (limit.inside(value)) return;
    trip({code, channel, t_s, value, value > limit.upper ? limit.upper : limit.lower});
  };
  if (y.valid(Signal::force)) check(FaultCode::force_limit, y.force_N, limits.force_N);
  if (y.valid(Signal::position)) check(FaultCode::position_limit, y.position_m, limits.position_m);
}

namespace {
Limit read_limit(config::Reader& parent, std::string_view key) {
  Limit limit;
  auto r = parent.optional_child(key);
  if (!r) return limit;
  limit.lower = r->number("lower", config::Range::any(), limit.lower);
  limit.upper = r->number("upper", config::Range::any(), limit.upper);
  if (limit.lower >= limit.upper) r->error("upper", "must be greater than lower");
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
