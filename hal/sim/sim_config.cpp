#include "sim/sim_config.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rig/reference.hpp"
#include "sim/watchdog_relay.hpp"

namespace rig::sim {
namespace {

InitialState read_initial(config::Reader& r) {
  using config::Range;
  InitialState s;
  s.position_m = r.number("position_m", Range::any(), 0.0);
  s.velocity_mps = r.number("velocity_mps", Range::any(), 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.pressure_a_Pa = r.has("pressure_a_Pa") ? r.number("pressure_a_Pa", Range::non_negative()) : nan;
  s.pressure_b_Pa = r.has("pressure_b_Pa") ? r.number("pressure_b_Pa", Range::non_negative()) : nan;
  // By default the specimen starts unloaded: the far end sits where the piston is.
  s.far_end_position_m = r.number("far_end_position_m", Range::any(), s.position_m);
  r.done();
  return s;
}

void read_signals(config::Reader& r, std::array<SignalConfig, kSignalCount>& signals) {
  if (auto sig = r.optional_child("signals")) {
    for (std::size_t i = 0; i < kSignalCount; ++i) {
      if (auto s = sig->optional_child(kSignalKeys[i])) signals[i] = read_signal(*s, signals[i]);
    }
    sig->done();
  }
}

// An EHA channel: plant (read_eha), initial {position_m, velocity_mps, pressure_a_Pa = head,
// pressure_b_Pa = rod}, load (external force trajectory, N, opposing extension), signals.
void read_eha_channel(config::Reader& r, ChannelConfig& ch) {
  using config::Range;
  auto plant = r.child_or_file("plant");
  ch.eha = read_eha(plant);
  if (auto init = r.optional_child("initial")) {
    auto& s = ch.eha_initial;
    s.position_m = init->number("position_m", Range::any(), 0.0);
    s.velocity_mps = init->number("velocity_mps", Range::any(), 0.0);
    if (init->has("pressure_a_Pa"))
      s.pressure_head_Pa = init->number("pressure_a_Pa", Range::non_negative());
    if (init->has("pressure_b_Pa"))
      s.pressure_rod_Pa = init->number("pressure_b_Pa", Range::non_negative());
    init->done();
  }
  if (std::abs(ch.eha_initial.position_m) > 0.5 * ch.eha.cylinder.stroke_m) {
    r.error("initial", "position_m lies outside the stroke");
  }
  if (auto load = r.optional_child("load")) ch.eha_load_N = reference::make(*load);
  ch.signals = default_signals(ch.eha);
  read_signals(r, ch.signals);
}

void read_valve_channel(config::Reader& r, ChannelConfig& ch) {
  auto plant = r.child_or_file("plant");
  ch.plant = read_plant(plant);
  if (auto init = r.optional_child("initial")) {
    ch.initial = read_initial(*init);
  } else {
    ch.initial = InitialState{};
  }
  if (std::abs(ch.initial.position_m) > 0.5 * ch.plant.cylinder.stroke_m) {
    r.error("initial", "position_m lies outside the stroke");
  }
  if (auto dist = r.optional_child("disturbance")) {
    if (auto d1 = dist->optional_child("d1")) ch.d1_N = reference::make(*d1);
    if (auto d2 = dist->optional_child("d2")) ch.d2_Paps = reference::make(*d2);
    dist->done();
  }
  ch.signals = default_signals(ch.plant);
  read_signals(r, ch.signals);
  if (auto dac = r.optional_child("valve_dac"))
    ch.valve_dac = hal::read_converter(*dac, ch.valve_dac);
  if (auto far = r.optional_child("far_end")) {
    ch.far_end_channel =
        static_cast<int>(far->integer("channel", 0, static_cast<std::int64_t>(kMaxChannels) - 1));
    far->done();
  }
}

ChannelConfig read_channel(config::Reader& r) {
  ChannelConfig ch;
  ch.kind = r.choice<ChannelKind>(
      "kind", {{"valve", ChannelKind::valve}, {"eha", ChannelKind::eha}}, ChannelKind::valve);
  if (ch.kind == ChannelKind::eha) {
    read_eha_channel(r, ch);
  } else {
    read_valve_channel(r, ch);
  }
  r.done();
  return ch;
}

// `far_end: {channel: k}`: k must be another channel, an EHA, loaded by nobody else.
void check_couplings(config::Reader& sim, const std::vector<ChannelConfig>& channels) {
  std::array<int, kMaxChannels> loaded_by{};
  loaded_by.fill(kNoFarEndChannel);
  for (std::size_t i = 0; i < channels.size() && i < kMaxChannels; ++i) {
    const int k = channels[i].far_end_channel;
    if (k == kNoFarEndChannel) continue;
    const auto where = "channel " + std::to_string(i) + "'s far_end.channel " + std::to_string(k);
    const auto ku = static_cast<std::size_t>(k);
    if (ku >= channels.size()) {
      sim.error("channels", where + " does not exist");
    } else if (ku == i) {
      sim.error("channels", where + " is the channel itself");
    } else if (channels[ku].kind != ChannelKind::eha) {
      sim.error("channels", where + " must be an EHA (kind: eha)");
    } else if (loaded_by[ku] != kNoFarEndChannel) {
      sim.error("channels",
                where + " is already the far end of channel " + std::to_string(loaded_by[ku]));
    } else {
      loaded_by[ku] = static_cast<int>(i);
    }
  }
}

// 4-20 mA transmitters spanning +/-force_N, +/-position_m and 0..pressure_Pa on every signal.
std::array<SignalConfig, kSignalCount> current_loop_signals(double force_N, double position_m,
                                                            double pressure_Pa) {
  std::array<SignalConfig, kSignalCount> s{};
  const auto set = [&s](Signal k, double lo, double hi) {
    s[static_cast<std::size_t>(k)] = current_loop_signal(lo, hi);
  };
  set(Signal::force, -force_N, force_N);
  set(Signal::position, -position_m, position_m);
  set(Signal::pressure_a, 0.0, pressure_Pa);
  set(Signal::pressure_b, 0.0, pressure_Pa);
  set(Signal::supply, 0.0, pressure_Pa);
  set(Signal::return_line, 0.0, pressure_Pa);
  set(Signal::far_end_position, -position_m, position_m);
  return s;
}

}  // namespace

std::array<SignalConfig, kSignalCount> default_signals(const PlantParams& p) {
  const auto& c = p.cylinder;
  return current_loop_signals(1.25 * p.supply_Pa * std::max(c.area_a_m2, c.area_b_m2),
                              0.6 * c.stroke_m, 1.25 * c.relief.cracking_Pa);
}

std::array<SignalConfig, kSignalCount> default_signals(const EhaParams& p) {
  const auto& c = p.cylinder;
  const double pmax = 1.25 * c.relief.cracking_Pa;
  auto s = current_loop_signals(pmax * std::max(c.area_a_m2, c.area_b_m2), 0.6 * c.stroke_m, pmax);
  // A pump-controlled EHA has no supply line, and its far end is the load, not a second piston.
  s[static_cast<std::size_t>(Signal::supply)].wired = false;
  s[static_cast<std::size_t>(Signal::far_end_position)].wired = false;
  return s;
}

SimConfig read_sim_config(config::Reader& sim, std::size_t channels) {
  SimConfig cfg;
  cfg.seed = static_cast<std::uint64_t>(
      sim.integer("seed", 0, std::numeric_limits<std::int64_t>::max(), 1));
  cfg.step_s = sim.number("step_s", config::Range::closed(1.0e-8, 1.0e-3), 0.0);
  for (auto& ch : sim.list("channels", channels, channels))
    cfg.channels.push_back(read_channel(ch));
  if (auto hpu = sim.optional_child("hpu")) cfg.hpu = read_hpu(*hpu);
  if (auto relay = sim.optional_child("watchdog_relay"))
    cfg.watchdog_timeout_s = read_watchdog_relay_timeout_s(*relay);
  for (auto& f : sim.list("faults", 0, 256)) {
    if (auto in = read_injection(f, cfg.channels.size())) cfg.faults.push_back(*in);
  }
  sim.done();
  check_couplings(sim, cfg.channels);
  for (std::size_t i = 0; i < cfg.channels.size(); ++i) {
    if (cfg.channels[i].kind != ChannelKind::valve) continue;
    const auto& p = cfg.channels[i].plant;
    const double low = cfg.hpu.low_Pa;
    if (!std::isnan(low) && (low <= p.return_Pa || low > p.supply_Pa)) {
      sim.error("hpu", "low_Pa must lie above channel " + std::to_string(i) +
                           "'s return_Pa and at most its supply_Pa");
    }
  }
  // A given step must keep RK4 stable on every channel's fastest mode; the suggested step has a
  // margin of about 5 against RK4's stability limit (2.8 rad on the real axis and ~2.8 on the
  // imaginary one, versus 0.5 and 0.05 there).
  for (std::size_t i = 0; i < cfg.channels.size(); ++i) {
    const auto& ch = cfg.channels[i];
    const double limit =
        5.0 * (ch.kind == ChannelKind::eha ? suggested_step_s(ch.eha) : suggested_step_s(ch.plant));
    if (cfg.step_s > limit) {
      sim.error("step_s", "too long for channel " + std::to_string(i) +
                              "'s fastest mode (at most " + std::to_string(limit) + " s)");
    }
  }
  return cfg;
}

}  // namespace rig::sim
