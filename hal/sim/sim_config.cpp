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

ChannelConfig read_channel(config::Reader& r) {
  ChannelConfig ch;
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
  if (auto sig = r.optional_child("signals")) {
    for (std::size_t i = 0; i < kSignalCount; ++i) {
      if (auto s = sig->optional_child(kSignalKeys[i]))
        ch.signals[i] = read_signal(*s, ch.signals[i]);
    }
    sig->done();
  }
  if (auto dac = r.optional_child("valve_dac"))
    ch.valve_dac = hal::read_converter(*dac, ch.valve_dac);
  r.done();
  return ch;
}

}  // namespace

std::array<SignalConfig, kSignalCount> default_signals(const PlantParams& p) {
  const auto& c = p.cylinder;
  const double f = 1.25 * p.supply_Pa * std::max(c.area_a_m2, c.area_b_m2);
  const double x = 0.6 * c.stroke_m;
  const double pmax = 1.25 * c.relief.cracking_Pa;
  std::array<SignalConfig, kSignalCount> s{};
  s[static_cast<std::size_t>(Signal::force)] = current_loop_signal(-f, f);
  s[static_cast<std::size_t>(Signal::position)] = current_loop_signal(-x, x);
  s[static_cast<std::size_t>(Signal::pressure_a)] = current_loop_signal(0.0, pmax);
  s[static_cast<std::size_t>(Signal::pressure_b)] = current_loop_signal(0.0, pmax);
  s[static_cast<std::size_t>(Signal::supply)] = current_loop_signal(0.0, pmax);
  s[static_cast<std::size_t>(Signal::return_line)] = current_loop_signal(0.0, pmax);
  s[static_cast<std::size_t>(Signal::far_end_position)] = current_loop_signal(-x, x);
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
  for (std::size_t i = 0; i < cfg.channels.size(); ++i) {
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
    const double limit = 5.0 * suggested_step_s(cfg.channels[i].plant);
    if (cfg.step_s > limit) {
      sim.error("step_s", "too long for channel " + std::to_string(i) +
                              "'s fastest mode (at most " + std::to_string(limit) + " s)");
    }
  }
  return cfg;
}

}  // namespace rig::sim
