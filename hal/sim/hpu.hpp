#pragma once
// The hydraulic power unit as the valves see it: the pressure at a channel's P port follows
// the station's hydraulics command (off -> return pressure, low -> a set-up pressure, high ->
// the plant's nominal supply_Pa) through a first-order lag, the pump's run-up / the unloading
// valve's decay into the accumulator.
//
// One HPU feeds the station; each channel keeps its own Hpu state because each plant file
// names its own nominal supply and return pressures (the pressure at that channel's valve).

#include <limits>

#include "rig/config.hpp"
#include "rig/signals.hpp"

namespace rig::sim {

struct HpuParams {
  // Absolute pressure of Hydraulics::low; NaN = 20 % of each channel's nominal supply_Pa
  // (a typical set-up / specimen-installation pressure).
  double low_Pa = std::numeric_limits<double>::quiet_NaN();
  // First-order lag of the supply pressure, s: 50 ms is the order of a pump run-up into a
  // small accumulator through the HSM's soft-start orifice.
  double time_constant_s = 0.05;
};

class Hpu {
 public:
  // Starts off: the supply sits at return pressure.
  Hpu(const HpuParams& params, double nominal_Pa, double return_Pa) noexcept;

  // RT. The pressure the lag settles at for a command.
  [[nodiscard]] double target_Pa(Hydraulics command) const noexcept;
  // RT. Advances the lag by dt seconds towards target_Pa (exact exponential solution) and
  // returns the mean pressure over that interval, the value a zero-order-hold step of the
  // plant should see: T + (p0 - T) tau / dt (1 - e^{-dt/tau}).
  double advance(double dt_s, double target_Pa) noexcept;
  [[nodiscard]] double supply_Pa() const noexcept { return supply_Pa_; }
  [[nodiscard]] double return_Pa() const noexcept { return return_Pa_; }
  [[nodiscard]] double time_constant_s() const noexcept { return tau_; }

 private:
  double tau_;
  double low_Pa_;
  double nominal_Pa_;
  double return_Pa_;
  double supply_Pa_;
};

// Keys of hal.sim.hpu: low_Pa, time_constant_s (see HpuParams). Calls r.done().
HpuParams read_hpu(config::Reader& r);

}  // namespace rig::sim
