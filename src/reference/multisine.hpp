#pragma once
// Sum of sines sum_i A_i sin(2 pi f_i tau + phi_i); offset, delay and soft start from Shaped.

#include <memory>
#include <vector>

#include "rig/config.hpp"
#include "rig/trajectory.hpp"

namespace rig::reference {

struct SineComponent {
  double amplitude = 0.0;
  double frequency_Hz = 1.0;
  double phase_rad = 0.0;
};

class Multisine final : public Trajectory {
 public:
  explicit Multisine(std::vector<SineComponent> components);
  [[nodiscard]] Derivatives at(double t_s) const noexcept override;
  [[nodiscard]] double period_s() const noexcept override { return period_s_; }

 private:
  std::vector<SineComponent> components_;
  double period_s_;
};

// The period of the common fundamental F (every f_i an integer multiple of F), or 0 when the
// frequencies are not commensurate: each ratio f_i / f_min must equal p/q with q <= 1000 to a
// relative 1e-9 (continued fractions), and the period 1/F must not exceed 1e6 s.
double common_period_s(const std::vector<SineComponent>& components);

// Keys: components: [{amplitude, frequency_Hz (> 0), phase_rad = 0}, ...] (1..64 entries), plus
// read_shaping's (offset, start_s, soft_start).
std::unique_ptr<Trajectory> make_multisine(config::Reader& r);

}  // namespace rig::reference
