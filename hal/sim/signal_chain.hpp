#pragma once
// The measurement path of one simulated sensor, as the hardware sees it: true value + Gaussian
// noise -> transmitter (4-20 mA or linear volts) -> A/D counts (quantised, clamped at the range
// ends) -> the same rig::hal::to_si the hardware backends use -> SI value + Fault.

#include <cstdint>
#include <limits>

#include "rig/config.hpp"
#include "rig/hal/scaling.hpp"
#include "sim/gaussian.hpp"

namespace rig::sim {

struct SignalConfig {
  bool wired = true;       // false: the signal reads Fault::missing
  double noise_std = 0.0;  // standard deviation in the signal's SI unit
  hal::InputScaling scaling;
  hal::Converter adc{0.0, 10.0, 65535};  // PCI-1716, 0..10 V, 16 bit
};

// What fault injections do to one conversion (sim/fault_injector.hpp fills it per read).
struct SignalTamper {
  double add_si = 0.0;       // added to the analog value before conversion (spike, drift, noise)
  bool hold_counts = false;  // the A/D repeats the counts latched when the hold began
  // Transmitter loop current forced to this (mA), NaN = not forced. On a linear (voltage) input
  // an open circuit reads 0 V: nothing in the value can tell it from a real 0 V.
  double forced_loop_mA = std::numeric_limits<double>::quiet_NaN();
  bool deliver_nan = false;  // the SI value delivered is NaN, its fault left as converted
};

class MeasuredSignal {
 public:
  MeasuredSignal(const SignalConfig& config, std::uint64_t seed) : config_(config), noise_(seed) {}

  // RT. One conversion of `true_si`, corrupted as `tamper` says. The noise stream advances by
  // one draw per call whatever the tamper, so a run with a fault matches its fault-free twin
  // sample for sample outside the fault.
  hal::Reading measure(double true_si, const SignalTamper& tamper = {}) noexcept;

  [[nodiscard]] std::uint32_t last_counts() const noexcept { return counts_; }
  [[nodiscard]] const SignalConfig& config() const noexcept { return config_; }

 private:
  SignalConfig config_;
  Gaussian noise_;
  std::uint32_t counts_ = 0;
  bool holding_ = false;
};

// Keys: wired (default true), noise (std in SI, default 0), scaling {...} (read_input_scaling),
// adc {min_V, max_V, bits}. `fallback` supplies the defaults. Calls r.done().
SignalConfig read_signal(config::Reader& r, const SignalConfig& fallback);

// A 4-20 mA transmitter over [lo, hi] on a 500 ohm shunt into the PCI-1716's 0..10 V range,
// as on paper 000's rig.
SignalConfig current_loop_signal(double lo, double hi);

}  // namespace rig::sim
