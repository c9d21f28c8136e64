#include "sim/fault_injector.hpp"

#include <cmath>

namespace rig::sim {
namespace {

// Noise-burst streams come after the sensors' streams (channel * kSignalCount + signal).
constexpr std::uint64_t kBurstStreamBase = 1u << 20;

// Loop times are k * period in floating point, an ulp or so off the decimal a scenario names
// (0.3 - 0.1 < 0.2); 1 ns of slack puts an onset or end on the grid point it names.
constexpr double kTimeSlack_s = 1.0e-9;

bool active(const Injection& in, double t) noexcept {
  return t >= in.at_s - kTimeSlack_s && t - in.at_s < in.duration_s - kTimeSlack_s;
}

}  // namespace

void FaultInjector::arm(const Injection& resolved) {
  armed_.push_back({resolved, Gaussian(mix_seed(seed_, kBurstStreamBase + armed_.size())), false});
}

void FaultInjector::evaluate(double t_start_s, double t_end_s, Effects& out) noexcept {
  out = Effects{};
  for (auto& a : armed_) {
    const auto& in = a.in;
    const bool plant_on = active(in, t_start_s);
    const bool sample_on = active(in, t_end_s);
    auto& ch = out.ch[in.channel < kMaxChannels ? in.channel : 0];
    auto& sig = ch.signal[static_cast<std::size_t>(in.signal) % kSignalCount];
    switch (in.kind) {
      case InjectionKind::open_circuit:
        if (sample_on) sig.forced_loop_mA = in.magnitude;
        break;
      case InjectionKind::stuck:
        sig.hold_counts = sig.hold_counts || sample_on;
        break;
      case InjectionKind::spike:
        if (!a.fired && t_end_s >= in.at_s - kTimeSlack_s) {
          a.fired = true;
          sig.add_si += in.magnitude;
        }
        break;
      case InjectionKind::noise_burst:
        if (sample_on) sig.add_si += in.magnitude * a.noise.draw();
        break;
      case InjectionKind::offset_drift:
        if (sample_on) sig.add_si += in.magnitude * (t_end_s - in.at_s);
        break;
      case InjectionKind::nan:
        sig.deliver_nan = sig.deliver_nan || sample_on;
        break;
      case InjectionKind::valve_null_shift:
        if (plant_on) ch.null_shift += in.magnitude;
        break;
      case InjectionKind::stuck_spool:
        ch.stuck_spool = ch.stuck_spool || plant_on;
        break;
      case InjectionKind::specimen_failure:
        if (plant_on) ch.specimen_scale *= in.magnitude;
        break;
      case InjectionKind::supply_loss:
        out.supply_loss = out.supply_loss || plant_on;
        break;
      case InjectionKind::hal_read_error:
        out.read_error = out.read_error || sample_on;
        break;
      case InjectionKind::estop_open:
        out.estop_open = out.estop_open || sample_on;
        break;
      case InjectionKind::slow_read:
        if (sample_on) out.slow_read_s += in.magnitude;
        break;
      case InjectionKind::hal_write_error:
      case InjectionKind::count:
        break;
    }
  }
}

bool FaultInjector::write_error(double t_s) const noexcept {
  for (const auto& a : armed_) {
    if (a.in.kind == InjectionKind::hal_write_error && active(a.in, t_s)) return true;
  }
  return false;
}

}  // namespace rig::sim
