#pragma once
// What the oscillating generators (sine, chirp, multisine) share: a start delay, paper 001's
// soft-start envelope and an offset, wrapped around a zero-mean waveform of local time
// tau = t - start_s.

#include <memory>

#include "rig/config.hpp"
#include "rig/trajectory.hpp"

namespace rig::reference {

// Paper 001 (Section IV, e.g. T_d = 5000 sin(0.314 t)[1 - exp(-0.5 t^3)] N) starts every
// periodic command and motion with e(tau) = 1 - exp(-tau^3 / 2), tau in s: e(0) = e'(0) = e''(0)
// = 0, e'''(0+) = 3, and e -> 1 (97 % at tau = 1.9 s, 1 - 1e-6 at 3 s). For tau <= 0 the
// envelope is 0 (the formula itself would diverge to -inf). RT-safe.
Derivatives soft_start_envelope(double tau_s) noexcept;

struct Shaping {
  double offset = 0.0;
  double start_s = 0.0;
  bool soft_start = false;
};

// Keys: offset (default 0), start_s (default 0), soft_start (default false).
Shaping read_shaping(config::Reader& r);

// y(t) = offset + e(tau) w(tau) with soft start, offset + w(tau) without. Before start_s the
// value holds at y(start_s) with zero derivatives (so without soft start the derivatives jump
// at start_s, as any switched-on sine's do).
class Shaped final : public Trajectory {
 public:
  Shaped(std::unique_ptr<Trajectory> waveform, Shaping shaping);
  [[nodiscard]] Derivatives at(double t_s) const noexcept override;
  [[nodiscard]] double period_s() const noexcept override { return waveform_->period_s(); }

 private:
  std::unique_ptr<Trajectory> waveform_;
  Shaping shaping_;
};

}  // namespace rig::reference
