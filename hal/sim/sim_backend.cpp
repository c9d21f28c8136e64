#include "sim/sim_backend.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace rig::sim {
namespace {

// safe() must be async-signal-safe: only lock-free atomics qualify.
static_assert(std::atomic<std::uint32_t>::is_always_lock_free);
static_assert(std::atomic<Hydraulics>::is_always_lock_free);
static_assert(std::atomic<bool>::is_always_lock_free);

// slow_read: burn real time on the calling thread, as a stalled driver call would.
void busy_wait(double seconds) noexcept {
  const auto until =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(std::min(seconds, 1.0));
  while (std::chrono::steady_clock::now() < until) {
  }
}

}  // namespace

SimBackend::SimBackend(SimConfig config, double period_s)
    : relay_(config.watchdog_timeout_s), injector_(config.seed) {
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
                                period_s > 0.0 ? std::min(step, period_s) : step,
                                Hpu(config.hpu, c.plant.supply_Pa, c.plant.return_Pa)});
    channels_.back().plant.set_disturbance(std::move(c.d1_N), std::move(c.d2_Paps));
    channels_.back().plant.set_supply_Pa(c.plant.return_Pa);
  }
  live_ = std::min(channels_.size(), kMaxChannels);
  for (std::size_t i = 0; i < live_; ++i) {
    null_counts_[i] = hal::volts_to_counts(0.0, channels_[i].dac);
  }
  for (const auto& f : config.faults) inject(f);
  safe();
  for (std::size_t i = 0; i < live_; ++i) channels_[i].plant.set_spool_command(0.0);
}

SetupResult SimBackend::open() {
  safe();
  return SetupResult::success();
}

void SimBackend::close() noexcept {
  safe();
}

void SimBackend::inject(const Injection& injection) {
  auto r = resolve(injection, channels_.size());
  if (!r.error.empty())
    throw std::invalid_argument(std::string(sim::name(injection.kind)) + ": " + r.error);
  injector_.arm(r.injection);
}

double SimBackend::valve_V(std::size_t i) const noexcept {
  return hal::counts_to_volts(valve_counts(i), channels_[i].dac);
}

void SimBackend::safe() noexcept {
  for (std::size_t i = 0; i < live_; ++i) {
    dac_counts_[i].store(null_counts_[i], std::memory_order_release);
  }
  hydraulics_.store(Hydraulics::off, std::memory_order_release);
  hold_far_ends_.store(true, std::memory_order_release);
}

StepStatus SimBackend::read(Sample& sample) noexcept {
  const double t0 = t_last_s_;
  const double t = sample.t_s;
  const bool time_ok = std::isfinite(t) && t >= t0 - 1e-12;
  injector_.evaluate(t0, time_ok ? t : t0, effects_);
  if (effects_.slow_read_s > 0.0) busy_wait(effects_.slow_read_s);

  // The registers as they stand now: whatever write() or safe() stored last.
  const bool hold = hold_far_ends_.exchange(false, std::memory_order_acq_rel);
  relay_.observe(watchdog_toggle_.load(std::memory_order_acquire), t0);
  relay_energised_ = relay_.energised(t0);
  const Hydraulics hydraulics = relay_energised_ && !effects_.supply_loss
                                    ? hydraulics_.load(std::memory_order_acquire)
                                    : Hydraulics::off;

  bool ok = time_ok;
  for (std::size_t i = 0; i < live_; ++i) {
    auto& ch = channels_[i];
    auto& plant = ch.plant;
    const auto& fx = effects_.ch[i];
    if (hold) plant.set_far_end({plant.far_end_position_m(), 0.0, 0.0, 0.0});
    const double volts =
        hal::counts_to_volts(dac_counts_[i].load(std::memory_order_acquire), ch.dac);
    plant.set_spool_command(volts / plant.params().valve.rated_V);
    plant.set_valve_null_shift(fx.null_shift);
    plant.set_spool_frozen(fx.stuck_spool);
    plant.set_specimen_scale(fx.specimen_scale);
    if (time_ok) plant.set_supply_Pa(ch.hpu.advance(t - t0, ch.hpu.target_Pa(hydraulics)));
    if (ok) ok = plant.advance_to(t, ch.step_s);

    const auto& st = plant.state();
    peak_force_N_[i] = std::max(peak_force_N_[i], std::abs(plant.force_N()));
    const std::array<double, kSignalCount> truth{
        plant.force_N(),           st.position_m,      st.pressure_a_Pa,
        st.pressure_b_Pa,          ch.hpu.supply_Pa(), plant.params().return_Pa,
        plant.far_end_position_m()};
    auto& y = sample.ch[i];
    const std::array<double*, kSignalCount> out{
        &y.force_N,   &y.position_m, &y.pressure_a_Pa,     &y.pressure_b_Pa,
        &y.supply_Pa, &y.return_Pa,  &y.far_end_position_m};
    for (std::size_t s = 0; s < kSignalCount; ++s) {
      const auto r = ch.signals[s].measure(truth[s], fx.signal[s]);
      *out[s] = r.si;
      y.fault[s] = r.fault;
    }
  }
  if (time_ok) t_last_s_ = t;
  sample.inputs.estop_closed = !effects_.estop_open;
  return ok && !effects_.read_error ? StepStatus::ok : StepStatus::error;
}

StepStatus SimBackend::write(const CommandSet& command) noexcept {
  if (injector_.write_error(t_last_s_)) return StepStatus::error;
  bool ok = true;
  for (std::size_t i = 0; i < live_; ++i) {
    auto& ch = channels_[i];
    const auto& c = command.ch[i];
    const bool finite = std::isfinite(c.valve_V);
    ok = ok && finite;
    const auto counts = finite ? hal::volts_to_counts(c.valve_V, ch.dac) : null_counts_[i];
    dac_counts_[i].store(counts, std::memory_order_release);
    // The plant belongs to this thread; read() reloads the register (it may have been nulled).
    ch.plant.set_spool_command(hal::counts_to_volts(counts, ch.dac) /
                               ch.plant.params().valve.rated_V);
    const auto& f = c.far_end;
    if (std::isfinite(f.value) && std::isfinite(f.d1) && std::isfinite(f.d2)) {
      ch.plant.set_far_end(f);
    } else {
      ok = false;
    }
  }
  const auto h = command.station.hydraulics;
  const bool known = h == Hydraulics::off || h == Hydraulics::low || h == Hydraulics::high;
  ok = ok && known;
  hydraulics_.store(known ? h : Hydraulics::off, std::memory_order_release);
  watchdog_toggle_.store(command.station.watchdog_toggle, std::memory_order_release);
  return ok ? StepStatus::ok : StepStatus::error;
}

std::unique_ptr<hal::Backend> make_backend(config::Reader& sim, std::size_t channels,
                                           double period_s) {
  return std::make_unique<SimBackend>(read_sim_config(sim, channels), period_s);
}

}  // namespace rig::sim
