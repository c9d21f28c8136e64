#pragma once
// Band-limited uniform noise (paper 000, simulation case 3: "d1 is a uniform random number with
// amplitude from -200 to 200 and a bandpass filter from 4 Hz to 20 Hz"). Built once at
// construction (non-RT): n = round(duration_s sample_rate_Hz) samples uniform in [-A, A], then
// band-passed, then stored as a periodic cubic B-spline; at() is a table lookup and a cubic.
//
// Random numbers: std::mt19937_64 (its output sequence is fixed by the C++ standard) mapped to
// [0, 1) by its top 53 bits, so a seed gives the same table on every platform and library
// (std::uniform_real_distribution's algorithm is implementation-defined, so it is not used).
//
// Filter: 4th-order Butterworth high-pass at f_lo in cascade with a 4th-order Butterworth low-pass
// at f_hi, each two biquads from the bilinear transform with the cut-off prewarped, run forward
// and then backward over the table. Forward-backward cancels the phase and squares the gain:
//   G(f) = [1 / (1 + (T(f_lo)/T(f))^8)]^2 [1 / (1 + (T(f)/T(f_hi))^8)]^2,  T(f) = tan(pi f / fs),
// i.e. -6 dB at each band edge and 48 dB/octave skirts. Both passes run circularly (the table is
// treated as one period of a periodic signal, and each pass first runs over the end of the table
// until its start-up transient has decayed below 1e-16), so the table is exactly the periodic
// steady state: no edge transient, and the loop joins smoothly.
//
// Amplitude: as in the paper, the +-A uniform signal (variance A^2 / 3, white up to fs / 2) is
// filtered, so the result is much smaller than A: RMS = A sqrt(2 B / (3 fs)) with the noise
// bandwidth B = integral_0^{fs/2} G(f) df. For fs = 1 kHz: 4..20 Hz gives B = 13.3 Hz and
// RMS = 0.094 A (A = 200 N -> 18.9 N RMS); 2..20 Hz gives B = 15.7 Hz, RMS = 0.102 A. The
// peak is a few RMS (Gaussian-like after filtering), well inside +-A. Note the RMS scales with
// 1/sqrt(sample_rate_Hz): the same A at a higher rate spreads the same variance wider.
//
// Interpolation: uniform cubic B-spline whose coefficients c are chosen so that it passes through
// every sample (y_i = (c_{i-1} + 4 c_i + c_{i+1}) / 6, solved circularly by the recursive filter
// 6 / (z + 4 + z^-1) = -6 z1 / ((1 - z1 z^-1)(1 - z1 z)), z1 = sqrt(3) - 2, run forward and
// backward like the band-pass). It is C2 everywhere including the wrap; d3 is piecewise constant.
//
// Looping: the value at t is the value at t mod duration_s (also for t < 0); period_s() reports
// duration_s.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "rig/config.hpp"
#include "rig/trajectory.hpp"

namespace rig::reference {

// n samples uniform in [-amplitude, amplitude) from mt19937_64(seed).
std::vector<double> uniform_noise(std::uint64_t seed, std::size_t n, double amplitude);

// The zero-phase circular band-pass above, in place. 0 < f_lo < f_hi < fs / 2.
void zero_phase_band_pass(std::vector<double>& x, double f_lo_Hz, double f_hi_Hz,
                          double sample_rate_Hz);

// A periodic table of samples at t_i = i / sample_rate_Hz, interpolated by the periodic cubic
// B-spline above, plus an offset. samples.size() >= 3.
class LoopedSamples final : public Trajectory {
 public:
  LoopedSamples(const std::vector<double>& samples, double sample_rate_Hz, double offset);
  [[nodiscard]] Derivatives at(double t_s) const noexcept override;
  [[nodiscard]] double period_s() const noexcept override { return period_; }

 private:
  std::vector<double> coefficients_;
  double rate_;
  double period_;
  double offset_;
};

// Keys: amplitude (>= 0), f_lo_Hz, f_hi_Hz (0 < f_lo < f_hi < sample_rate_Hz / 2), seed = 1,
// duration_s = 60 (with sample_rate_Hz: 3..1e7 samples), sample_rate_Hz = 1000, offset = 0.
std::unique_ptr<Trajectory> make_random(config::Reader& r);

}  // namespace rig::reference
