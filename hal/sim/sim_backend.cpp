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
static_assert(std::atomic<double>::is_always_lock_free);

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
  auto clamp_step = [&](double step) {
    const double s = config.step_s > 0.0 ? config.step_s : step;
    return period_s > 0.0 ? std::min(s, period_s) : s;
  };
  for (std::size_t i = 0; i < config.channels.size(); ++i) {
    auto& c = config.channels[i];
    std::vector<MeasuredSignal> signals;
    signals.reserve(kSignalCount);
    for (std::size_t s = 0; s < kSignalCount; ++s) {
      signals.emplace_back(c.signals[s], mix_seed(config.seed, i * kSignalCount + s));
    }
    Channel ch{c.kind,
               nullptr,
               nullptr,
               std::move(signals),
               c.valve_dac,
               0.0,
               c.kind == ChannelKind::eha ? Hpu(config.hpu, c.eha.reservoir_Pa, c.eha.reservoir_Pa)
                                          : Hpu(config.hpu, c.plant.supply_Pa, c.plant.return_Pa),
               nullptr,
               false};
    if (c.kind == ChannelKind::eha) {
      ch.eha = std::make_unique<EhaPlant>(c.eha, c.eha_initial);
      ch.eha->set_load(std::move(c.eha_load_N));
      ch.eha->reset(c.eha_initial);  // balanced pressures against the load at t = 0
      ch.step_s = clamp_step(suggested_step_s(c.eha));
    } else {
      ch.plant = std::make_unique<Plant>(c.plant, c.initial);
      ch.plant->set_disturbance(std::move(c.d1_N), std::move(c.d2_Paps));
      ch.plant->set_supply_Pa(c.plant.return_Pa);
      ch.step_s = clamp_step(suggested_step_s(c.plant));
    }
    channels_.push_back(std::move(ch));
  }
  live_ = std::min(channels_.size(), kMaxChannels);
  // read_sim_config has checked each pair (an EHA, loaded by one channel).
  for (std::size_t i = 0; i < live_; ++i) {
    const int k = config.channels[i].far_end_channel;
    if (k == kNoFarEndChannel || static_cast<std::size_t>(k) >= live_) continue;
    auto& load = channels_[i];
    auto& eha = channels_[static_cast<std::size_t>(k)];
    if (load.kind != ChannelKind::valve || eha.kind != ChannelKind::eha || eha.coupling) continue;
    couplings_.push_back(std::make_unique<SpecimenCoupling>(*load.plant, *eha.eha));
    // The EHA's balanced start pressures carry the specimen's initial force too.
    eha.eha->reset(config.channels[static_cast<std::size_t>(k)].eha_initial);
    load.coupling = eha.coupling = couplings_.back().get();
    load.steps_pair = true;
    load.step_s = eha.step_s = clamp_step(coupled_step_s(load.plant->params(), eha.eha->params()));
  }
  for (std::size_t i = 0; i < live_; ++i) {
    null_counts_[i] = hal::volts_to_counts(0.0, channels_[i].dac);
  }
  for (const auto& f : config.faults) inject(f);
  safe();
  for (std::size_t i = 0; i < live_; ++i) {
    if (channels_[i].plant) channels_[i].plant->set_spool_command(0.0);
    if (channels_[i].eha) channels_[i].eha->set_speed_command_radps(0.0);
  }
}

SetupResult SimBackend::open() {
  safe();
  // Opened again (rigd serve restarting its loop after a reload): the new loop's clock starts at
  // 0, the simulated rig's own time goes on from the last read.
  epoch_s_ = t_last_s_;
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
    drive_speed_[i].store(0.0, std::memory_order_release);
  }
  hydraulics_.store(Hydraulics::off, std::memory_order_release);
  hold_far_ends_.store(true, std::memory_order_release);
}

StepStatus SimBackend::read(Sample& sample) noexcept {
  const double t0 = t_last_s_;
  const double t = sample.t_s + epoch_s_;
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

  for (std::size_t i = 0; i < live_; ++i) apply_registers(i, hold, t0, t, time_ok, hydraulics);
  bool ok = time_ok;
  for (std::size_t i = 0; i < live_; ++i) {
    if (ok) ok = advance(i, t);
  }
  for (std::size_t i = 0; i < live_; ++i) measure(i, sample.ch[i]);
  if (time_ok) t_last_s_ = t;
  sample.inputs.estop_closed = !effects_.estop_open;
  return ok && !effects_.read_error ? StepStatus::ok : StepStatus::error;
}

void SimBackend::apply_registers(std::size_t i, bool hold, double t0, double t, bool time_ok,
                                 Hydraulics hydraulics) noexcept {
  auto& ch = channels_[i];
  const auto& fx = effects_.ch[i];
  if (ch.eha) {
    ch.eha->set_speed_command_radps(drive_speed_[i].load(std::memory_order_acquire));
    return;
  }
  auto& plant = *ch.plant;
  if (hold && !ch.coupling) plant.set_far_end({plant.far_end_position_m(), 0.0, 0.0, 0.0});
  const double volts = hal::counts_to_volts(dac_counts_[i].load(std::memory_order_acquire), ch.dac);
  plant.set_spool_command(volts / plant.params().valve.rated_V);
  plant.set_valve_null_shift(fx.null_shift);
  plant.set_spool_frozen(fx.stuck_spool);
  plant.set_specimen_scale(fx.specimen_scale);
  if (ch.coupling) ch.coupling->set_specimen_scale(fx.specimen_scale);
  if (time_ok) plant.set_supply_Pa(ch.hpu.advance(t - t0, ch.hpu.target_Pa(hydraulics)));
}

bool SimBackend::advance(std::size_t i, double t) noexcept {
  auto& ch = channels_[i];
  if (ch.coupling) return ch.steps_pair ? ch.coupling->advance_to(t, ch.step_s) : true;
  return ch.eha ? ch.eha->advance_to(t, ch.step_s) : ch.plant->advance_to(t, ch.step_s);
}

void SimBackend::measure(std::size_t i, ChannelSample& y) noexcept {
  auto& ch = channels_[i];
  const auto& fx = effects_.ch[i];
  std::array<double, kSignalCount> truth{};
  if (ch.eha) {
    // The load cell sits between the rod and the load: it reads the external load F (positive
    // = the EHA pushes). No supply line; the return line is the reservoir.
    const auto& e = *ch.eha;
    const auto& st = e.state();
    const double res = e.params().reservoir_Pa;
    truth = {
        e.load_force_N(), st.position_m, st.pressure_head_Pa, st.pressure_rod_Pa, res, res, 0.0};
  } else {
    const auto& plant = *ch.plant;
    const auto& st = plant.state();
    truth = {plant.force_N(),           st.position_m,      st.pressure_a_Pa,
             st.pressure_b_Pa,          ch.hpu.supply_Pa(), plant.params().return_Pa,
             plant.far_end_position_m()};
  }
  peak_force_N_[i] = std::max(peak_force_N_[i], std::abs(truth[0]));
  const std::array<double*, kSignalCount> out{&y.force_N,           &y.position_m, &y.pressure_a_Pa,
                                              &y.pressure_b_Pa,     &y.supply_Pa,  &y.return_Pa,
                                              &y.far_end_position_m};
  for (std::size_t s = 0; s < kSignalCount; ++s) {
    const auto r = ch.signals[s].measure(truth[s], fx.signal[s]);
    *out[s] = r.si;
    y.fault[s] = r.fault;
  }
}

StepStatus SimBackend::write(const CommandSet& command) noexcept {
  if (injector_.write_error(t_last_s_)) return StepStatus::error;
  bool ok = true;
  for (std::size_t i = 0; i < live_; ++i) {
    auto& ch = channels_[i];
    const auto& c = command.ch[i];
    if (ch.eha) {
      const bool finite = std::isfinite(c.drive_speed_radps);
      ok = ok && finite;
      const double omega = finite ? c.drive_speed_radps : 0.0;
      drive_speed_[i].store(omega, std::memory_order_release);
      ch.eha->set_speed_command_radps(omega);
      continue;
    }
    const bool finite = std::isfinite(c.valve_V);
    ok = ok && finite;
    const auto counts = finite ? hal::volts_to_counts(c.valve_V, ch.dac) : null_counts_[i];
    dac_counts_[i].store(counts, std::memory_order_release);
    // The plant belongs to this thread; read() reloads the register (it may have been nulled).
    ch.plant->set_spool_command(hal::counts_to_volts(counts, ch.dac) /
                                ch.plant->params().valve.rated_V);
    if (ch.coupling) continue;  // its far end is the EHA, not a commanded motion
    const auto& f = c.far_end;
    if (std::isfinite(f.value) && std::isfinite(f.d1) && std::isfinite(f.d2)) {
      ch.plant->set_far_end(f);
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
