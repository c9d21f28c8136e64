#include "sim/injection.hpp"

#include <cmath>
#include <sstream>

#include "sim/sim_config.hpp"

namespace rig::sim {
namespace {

constexpr std::array<std::string_view, kInjectionKindCount> kNames{
    "open_circuit",     "stuck",          "spike",
    "noise_burst",      "offset_drift",   "nan",
    "valve_null_shift", "stuck_spool",    "specimen_failure",
    "supply_loss",      "hal_read_error", "hal_write_error",
    "estop_open",       "slow_read"};

// The magnitude's admissible interval per kind (closed unless lo_open).
struct MagnitudeRange {
  double lo;
  double hi;
  bool lo_open;
  const char* unit;
};

MagnitudeRange magnitude_range(InjectionKind k) noexcept {
  constexpr double kAny = 1e300;
  switch (k) {
    case InjectionKind::open_circuit:
      return {0.0, 30.0, false, "mA"};
    case InjectionKind::noise_burst:
      return {0.0, kAny, true, "SI units (standard deviation)"};
    case InjectionKind::spike:
      return {-kAny, kAny, false, "SI units"};
    case InjectionKind::offset_drift:
      return {-kAny, kAny, false, "SI units per second"};
    case InjectionKind::valve_null_shift:
      return {-1.0, 1.0, false, "fraction of rated stroke"};
    case InjectionKind::specimen_failure:
      return {0.0, 1.0, false, "(stiffness multiplier)"};
    case InjectionKind::slow_read:
      return {0.0, 1.0, true, "s of real time per read"};
    default:
      return {0.0, 0.0, false, ""};
  }
}

std::string describe(const MagnitudeRange& m) {
  std::ostringstream s;
  if (m.hi >= 1e299) {
    s << (m.lo <= -1e299 ? "finite" : (m.lo_open ? "> " : ">= ") + std::to_string(m.lo));
  } else {
    s << "in " << (m.lo_open ? "(" : "[") << m.lo << ", " << m.hi << "]";
  }
  s << " " << m.unit;
  return s.str();
}

}  // namespace

std::string_view name(InjectionKind kind) noexcept {
  const auto i = static_cast<std::size_t>(kind);
  return i < kNames.size() ? kNames[i] : std::string_view("unknown");
}

std::optional<InjectionKind> injection_kind(std::string_view text) noexcept {
  for (auto k : kInjectionKinds) {
    if (name(k) == text) return k;
  }
  return std::nullopt;
}

InjectionTarget target(InjectionKind kind) noexcept {
  switch (kind) {
    case InjectionKind::open_circuit:
    case InjectionKind::stuck:
    case InjectionKind::spike:
    case InjectionKind::noise_burst:
    case InjectionKind::offset_drift:
    case InjectionKind::nan:
      return InjectionTarget::signal;
    case InjectionKind::valve_null_shift:
    case InjectionKind::stuck_spool:
    case InjectionKind::specimen_failure:
      return InjectionTarget::channel;
    default:
      return InjectionTarget::station;
  }
}

bool uses_magnitude(InjectionKind kind) noexcept {
  return *magnitude_range(kind).unit != '\0';
}

double default_magnitude(InjectionKind kind) noexcept {
  // 2 mA sits clearly below NE 43's 3.6 mA failure-low limit: what a broken loop with a little
  // leakage current reads.
  return kind == InjectionKind::open_circuit ? 2.0 : std::numeric_limits<double>::quiet_NaN();
}

Resolved resolve(Injection in, std::size_t channels) {
  Resolved out{in, {}};
  auto& r = out.injection;
  if (static_cast<std::size_t>(r.kind) >= kInjectionKindCount) {
    out.error = "unknown injection kind";
    return out;
  }
  const auto tgt = target(r.kind);
  if (tgt != InjectionTarget::station && r.channel >= channels) {
    out.error = "channel " + std::to_string(r.channel) + " does not exist (the rig has " +
                std::to_string(channels) + ")";
  } else if (tgt == InjectionTarget::signal && static_cast<std::size_t>(r.signal) >= kSignalCount) {
    out.error = "unknown signal";
  } else if (!std::isfinite(r.at_s) || r.at_s < 0.0) {
    out.error = "at_s must be finite and >= 0";
  } else if (std::isnan(r.duration_s) || !(r.duration_s > 0.0)) {
    out.error = "duration_s must be > 0 (.inf = permanent)";
  }
  if (!out.error.empty()) return out;
  if (!uses_magnitude(r.kind)) {
    r.magnitude = 0.0;
    return out;
  }
  if (std::isnan(r.magnitude)) r.magnitude = default_magnitude(r.kind);
  const auto m = magnitude_range(r.kind);
  const bool above = m.lo_open ? r.magnitude > m.lo : r.magnitude >= m.lo;
  if (std::isnan(r.magnitude)) {
    out.error = std::string(name(r.kind)) + " needs a magnitude, " + describe(m);
  } else if (!std::isfinite(r.magnitude) || !above || r.magnitude > m.hi) {
    out.error = "magnitude of " + std::string(name(r.kind)) + " must be " + describe(m);
  }
  return out;
}

std::optional<Injection> read_injection(config::Reader& r, std::size_t channels) {
  using config::Range;
  Injection in;
  const auto errors_before = r.context()->errors.size();
  const auto kind_text = r.text("kind");
  const auto kind = injection_kind(kind_text);
  if (!kind) {
    std::string all;
    for (auto k : kInjectionKinds) all += (all.empty() ? "" : ", ") + std::string(name(k));
    r.error("kind", "unknown injection kind '" + kind_text + "' (one of: " + all + ")");
    r.done();
    return std::nullopt;
  }
  in.kind = *kind;
  const auto tgt = target(in.kind);
  if (tgt != InjectionTarget::station) {
    const auto hi = static_cast<std::int64_t>(channels > 0 ? channels - 1 : 0);
    in.channel = static_cast<std::size_t>(r.integer("channel", 0, hi, 0));
  }
  if (tgt == InjectionTarget::signal) {
    const auto sig = r.text("signal");
    bool found = false;
    for (std::size_t s = 0; s < kSignalCount; ++s) {
      if (sig == kSignalKeys[s]) {
        in.signal = static_cast<Signal>(s);
        found = true;
      }
    }
    if (!found) r.error("signal", "unknown signal '" + sig + "'");
  }
  in.at_s = r.number("at_s", Range::non_negative(), 0.0);
  // .inf is the natural spelling of "permanent", which Range (finite values only) cannot take.
  if (auto d = r.raw("duration_s")) {
    double v = 0.0;
    if (!d->IsScalar() || !YAML::convert<double>::decode(*d, v) || std::isnan(v) || !(v > 0.0)) {
      r.error("duration_s", "must be a number > 0 or .inf");
    } else {
      in.duration_s = v;
    }
  }
  if (uses_magnitude(in.kind)) {
    if (r.has("magnitude")) in.magnitude = r.number("magnitude", Range::any());
  }
  r.done();  // reports channel/signal/magnitude given to a kind that does not read them
  if (r.context()->errors.size() != errors_before) return std::nullopt;
  auto resolved = resolve(in, channels);
  if (!resolved.error.empty()) {
    r.error(uses_magnitude(in.kind) ? "magnitude" : "kind", resolved.error);
    return std::nullopt;
  }
  return resolved.injection;
}

}  // namespace rig::sim
