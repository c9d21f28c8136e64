#include "app/telemetry_signals.hpp"

#include <array>
#include <string_view>
#include <utility>

namespace rig::app {

namespace {

constexpr std::array<std::pair<std::string_view, SignalKind>, 12> kSignals{{
    {"force", SignalKind::force},
    {"position", SignalKind::position},
    {"velocity", SignalKind::velocity},
    {"pressure_a", SignalKind::pressure_a},
    {"pressure_b", SignalKind::pressure_b},
    {"supply", SignalKind::supply},
    {"return", SignalKind::return_line},
    {"far_end_position", SignalKind::far_end_position},
    {"reference", SignalKind::reference},
    {"error", SignalKind::error},
    {"valve", SignalKind::valve},
    {"drive_speed", SignalKind::drive_speed},
}};

}  // namespace

std::optional<SignalRef> resolve_signal(const std::string& name,
                                        const std::vector<std::string>& channels,
                                        std::string& err) {
  std::size_t channel = 0;
  std::string_view signal = name;
  if (const auto dot = name.find('.'); dot != std::string::npos) {
    const std::string prefix = name.substr(0, dot);
    bool found = false;
    for (std::size_t i = 0; i < channels.size(); ++i) {
      if (channels[i] == prefix) {
        channel = i;
        found = true;
      }
    }
    if (!found) {
      err = "no channel named '" + prefix + "' (in '" + name + "')";
      return std::nullopt;
    }
    signal = std::string_view(name).substr(dot + 1);
  }
  for (const auto& [key, kind] : kSignals) {
    if (key == signal) return SignalRef{name, channel, kind};
  }
  std::string known;
  for (const auto& [key, kind] : kSignals) known += (known.empty() ? "" : ", ") + std::string(key);
  err = "unknown signal '" + name + "' (" + known + ", optionally as <channel>.<signal>)";
  return std::nullopt;
}

double signal_value(const telemetry::Record& r, const SignalRef& s) noexcept {
  const telemetry::ChannelRecord& c = r.ch[s.channel];
  switch (s.kind) {
    case SignalKind::force:
      return c.y.force_N;
    case SignalKind::position:
      return c.y.position_m;
    case SignalKind::velocity:
      return c.y.velocity_mps;
    case SignalKind::pressure_a:
      return c.y.pressure_a_Pa;
    case SignalKind::pressure_b:
      return c.y.pressure_b_Pa;
    case SignalKind::supply:
      return c.y.supply_Pa;
    case SignalKind::return_line:
      return c.y.return_Pa;
    case SignalKind::far_end_position:
      return c.y.far_end_position_m;
    case SignalKind::reference:
      return c.reference;
    case SignalKind::error:
      return c.error;
    case SignalKind::valve:
      return c.u.valve_V;
    case SignalKind::drive_speed:
      return c.u.drive_speed_radps;
  }
  return 0.0;
}

}  // namespace rig::app
