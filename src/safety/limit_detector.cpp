#include "safety/limit_detector.hpp"

namespace rig::safety {

LimitDetector::Outcome LimitDetector::update(double value) noexcept {
  Outcome out;
  const bool above = value > spec_.upper;
  const bool outside = above || value < spec_.lower;
  if (latched_) {
    const bool rearm =
        value >= spec_.lower + spec_.hysteresis && value <= spec_.upper - spec_.hysteresis;
    if (rearm) {
      latched_ = false;
      count_ = 0;
      out.rearmed = true;
    }
    return out;
  }
  count_ = outside ? count_ + 1 : 0;
  if (count_ >= spec_.persistence) {
    latched_ = true;
    out.tripped = true;
    out.limit = above ? spec_.upper : spec_.lower;
  }
  return out;
}

ActiveWhen default_when(Quantity q) noexcept {
  return q == Quantity::supply || q == Quantity::tracking_error ? ActiveWhen::running
                                                                : ActiveWhen::always;
}

namespace {

LimitSpec read_one(config::Reader& r, Quantity q) {
  using config::Range;
  LimitSpec s;
  s.quantity = q;
  s.lower = r.number("lower", Range::any(), s.lower);
  s.upper = r.number("upper", Range::any(), s.upper);
  s.persistence = static_cast<std::uint32_t>(r.integer("persistence", 1, 1000000, 1));
  s.hysteresis = r.number("hysteresis", Range::non_negative(), 0.0);
  s.action = r.choice<Action>("action",
                              {{"indicate", Action::indicate},
                               {"hold", Action::hold},
                               {"stop", Action::stop},
                               {"interlock", Action::interlock},
                               {"power_off", Action::power_off}},
                              Action::interlock);
  s.when = r.choice<ActiveWhen>("when",
                                {{"always", ActiveWhen::always},
                                 {"hydraulics_on", ActiveWhen::hydraulics_on},
                                 {"running", ActiveWhen::running}},
                                default_when(q));
  if (!(s.lower < s.upper)) r.error("upper", "must be greater than lower");
  if (s.lower + s.hysteresis > s.upper - s.hysteresis) {
    r.error("hysteresis", "must leave a re-arm band: lower + hysteresis <= upper - hysteresis");
  }
  if (s.lower == -std::numeric_limits<double>::infinity() &&
      s.upper == std::numeric_limits<double>::infinity()) {
    r.error("upper", "a limit needs a lower or an upper value");
  }
  r.done();
  return s;
}

}  // namespace

void read_limits(config::Reader& limits, Quantity q, std::vector<LimitSpec>& out) {
  const std::string_view key = limit_key(q);
  if (!limits.has(key)) return;
  if (limits.is_map(key)) {
    auto one = limits.child(key);
    out.push_back(read_one(one, q));
    return;
  }
  for (auto& level : limits.list(key, 1, 8)) out.push_back(read_one(level, q));
}

}  // namespace rig::safety
