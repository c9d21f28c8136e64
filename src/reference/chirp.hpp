#pragma once
// Swept sine A sin(theta(tau) + phi), tau = t - start_s, sweeping f0 -> f1 over duration_s:
//   linear: f(tau) = f0 + (f1 - f0) tau / D,  theta = 2 pi (f0 tau + (f1 - f0) tau^2 / (2 D))
//   log:    f(tau) = f0 k^(tau/D), k = f1/f0, theta = 2 pi f0 D (k^(tau/D) - 1) / ln k
// After the sweep the sine goes on at f1 with continuous phase (value and d1 continuous; d2
// and d3 step there, as theta'' does). Offset, delay and soft start come from Shaped.

#include <memory>

#include "rig/config.hpp"
#include "rig/trajectory.hpp"

namespace rig::reference {

enum class Sweep { linear, log };

class Chirp final : public Trajectory {
 public:
  Chirp(double amplitude, double f0_Hz, double f1_Hz, double duration_s, Sweep sweep,
        double phase_rad);
  [[nodiscard]] Derivatives at(double t_s) const noexcept override;
  // Instantaneous frequency theta'(tau) / (2 pi), Hz.
  [[nodiscard]] double frequency_Hz(double t_s) const noexcept { return phase(t_s).d1 / kTwoPi; }

 private:
  static constexpr double kTwoPi = 6.283185307179586;
  [[nodiscard]] Derivatives phase(double t_s) const noexcept;
  [[nodiscard]] Derivatives sweep_phase(double tau) const noexcept;
  double amplitude_, f0_, f1_, duration_, phase_rad_;
  Sweep sweep_;
};

// Keys: amplitude, f0_Hz, f1_Hz (> 0), duration_s (> 0), sweep: linear|log (default linear),
// phase_rad = 0, plus read_shaping's (offset, start_s, soft_start).
std::unique_ptr<Trajectory> make_chirp(config::Reader& r);

}  // namespace rig::reference
