#include "sim/sim_backend.hpp"

#include <algorithm>
#include <cmath>

namespace rig::sim {
namespace {

// SplitMix64: independent, reproducible seeds for each sensor from one configured seed.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

SimBackend::SimBackend(SimConfig config, double period_s) {
  channels_.reserve(config.channels.size());
  for (std::size_t i = 0; i < config.channels.size(); ++i) {
    auto& c = config.channels[i];
    std::vector<MeasuredSignal> signals;
    signals.reserve(kSignalCount);
    for (std::size_t s = 0; s < kSignalCount; ++s) {
      signals.emplace_back(c.signals[s], mix_seed(config.seed, i * kSignalCount + s));
    }
    const double step = config.step_s > 0.0 ? config.step_s : suggested_step_s(c.plant);
    channels_.push_back(Channel{Plant(c.plant, c.initial), std::move(signals), c.valve_dac,
                                period_s > 0.0 ? std::min(step, period_s) : step, 0, 0.0});
    channels_.back().plant.set_disturbance(std::move(c.d1_N), std::move(c.d2_Paps));
  }
  safe();
}

SetupResult SimBackend::open() {
  safe();
  return SetupResult::success();
}

void SimBackend::close() noexcept {
  safe();
}

void SimBackend::drive_valve(Channel& ch, double volts) noexcept {
  ch.dac_counts = hal::volts_to_counts(volts, ch.dac);
  ch.dac_V = hal::counts_to_volts(ch.dac_counts, ch.dac);
  ch.plant.set_spool_command(ch.dac_V / ch.plant.params().valve.rated_V);
}

void SimBackend::safe() noexcept {
  for (auto& ch : channels_) {
    drive_valve(ch, 0.0);
    ch.plant.set_far_end({ch.plant.far_end_position_m(), 0.0, 0.0, 0.0});
  }
}

StepStatus SimBackend::read(Sample& sample) noexcept {
  bool ok = std::isfinite(sample.t_s);
  const std::size_t n = std::min(channels_.size(), kMaxChannels);
  for (std::size_t i = 0; i < n; ++i) {
    auto& ch = channels_[i];
    auto& plant = ch.plant;
    if (ok) ok = plant.advance_to(sample.t_s, ch.step_s);
    const auto& st = plant.state();
    const auto& p = plant.params();
    const std::array<double, kSignalCount> truth{
        plant.force_N(), st.position_m, st.pressure_a_Pa,          st.pressure_b_Pa,
        p.supply_Pa,     p.return_Pa,   plant.far_end_position_m()};
    std::array<double*, kSignalCount> out{
        &sample.ch[i].force_N,           &sample.ch[i].position_m, &sample.ch[i].pressure_a_Pa,
        &sample.ch[i].pressure_b_Pa,     &sample.ch[i].supply_Pa,  &sample.ch[i].return_Pa,
        &sample.ch[i].far_end_position_m};
    for (std::size_t s = 0; s < kSignalCount; ++s) {
      const auto r = ch.signals[s].measure(truth[s]);
      *out[s] = r.si;
      sample.ch[i].fault[s] = r.fault;
    }
  }
  return ok ? StepStatus::ok : StepStatus::error;
}

StepStatus SimBackend::write(const CommandSet& command) noexcept {
  bool ok = true;
  const std::size_t n = std::min(channels_.size(), kMaxChannels);
  for (std::size_t i = 0; i < n; ++i) {
    auto& ch = channels_[i];
    const auto& c = command.ch[i];
    if (std::isfinite(c.valve_V)) {
      drive_valve(ch, c.valve_V);
    } else {
      drive_valve(ch, 0.0);
      ok = false;
    }
    const auto& f = c.far_end;
    if (std::isfinite(f.value) && std::isfinite(f.d1) && std::isfinite(f.d2)) {
      ch.plant.set_far_end(f);
    } else {
      ok = false;
    }
  }
  return ok ? StepStatus::ok : StepStatus::error;
}

std::unique_ptr<hal::Backend> make_backend(config::Reader& sim, std::size_t channels,
                                           double period_s) {
  return std::make_unique<SimBackend>(read_sim_config(sim, channels), period_s);
}

}  // namespace rig::sim
