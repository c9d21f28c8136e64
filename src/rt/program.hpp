#pragma once
// The test program: what each channel's reference is in each station state. While the hydraulics
// come on the loop holds a setpoint (the controlled value measured when they came on, so
// pressurising moves nothing); start blends from it into the test trajectory; hold freezes the
// reference at its current value; resume blends back into the trajectory where it was frozen;
// stop ramps to each channel's stop target at its configured rate (or over run.fade_s,
// whichever is longer). All transitions use rt/blend.hpp: the weight of the trajectory and the
// constant both move along raised cosines from where they are, so r is continuous across every
// transition and r' across every transition that starts from a settled state (one that
// interrupts another mid-way may step r', never r).
//
// Program time tau (what the trajectories are evaluated at, and what the telemetry's t_s shows)
// starts at 0 with the start command and stands still while the reference is held on a constant.
//
// A start may name a test profile (rt/test_profile.hpp): its trajectories replace the channels'
// own for that test (channel by channel; a channel the profile leaves out keeps its own). The
// choice is a pointer swap at the start, where the trajectory's weight is 0 (the station accepts
// start only from HYDRAULICS_HIGH, reached when the last stop ramp has settled), so r stays
// continuous.

#include <array>
#include <cstdint>
#include <vector>

#include "rig/signals.hpp"
#include "rt/blend.hpp"
#include "rt/channel.hpp"
#include "rt/test_profile.hpp"

namespace rig::rt {

class Program {
 public:
  // Non-RT. `channels` must outlive the program. `blend_s` is run.fade_s.
  Program(std::vector<Channel>& channels, double blend_s) noexcept;

  // RT. Transitions, applied when the station accepts the matching command.
  void hold_at_measured(const Sample& y) noexcept;  // hydraulics on from SAFE
  // `profile` (null = the channels' own trajectories) must outlive the test.
  void start(const TestProfile* profile = nullptr) noexcept;
  void hold() noexcept;
  void resume() noexcept;
  void stop() noexcept;

  // RT. This cycle's references, then advances the program by dt_s.
  void evaluate(double dt_s, ReferenceSet& out) noexcept;

  // Program time of the last evaluate(), s.
  [[nodiscard]] double time_s() const noexcept { return tau_eval_; }
  // The last transition's blend is complete.
  [[nodiscard]] bool settled() const noexcept { return s_ >= T_; }
  // The reference is entirely on the trajectory or entirely on the constants.
  [[nodiscard]] bool on_trajectory() const noexcept { return settled() && w_b_ == 1.0; }

 private:
  void begin(double w_target, double length_s) noexcept;
  // The constant of channel i now (the value of its ramp), and its derivatives.
  [[nodiscard]] Derivatives constant(const std::array<double, kMaxChannels>& from,
                                     const std::array<double, kMaxChannels>& to,
                                     std::size_t i) const noexcept;
  // At a transition, each channel's constant ramps from where it is to its new value (the new
  // targets, or the reference's current value when null); the far end's to zero or to where it
  // is.
  void restart_constants(bool far_end_to_zero, const double* new_targets) noexcept;

  // The trajectories being followed: the channels' own, or the started profile's.
  void select(const TestProfile* profile) noexcept;

  std::vector<Channel>& channels_;
  double blend_s_;
  std::array<const Trajectory*, kMaxChannels> reference_{};
  std::array<const Trajectory*, kMaxChannels> far_end_{};  // null = no prescribed far end
  double tau_ = 0.0;                                       // program time of the next evaluate()
  double tau_eval_ = 0.0;                                  // program time of the last one
  std::uint64_t tau_steps_ = 0;
  double w_a_ = 0.0, w_b_ = 0.0, s_ = 0.0, T_ = 0.0;
  std::uint64_t s_steps_ = 0;
  // Each channel's constant C ramps from *_from_ to *_to_ over the transition.
  std::array<double, kMaxChannels> target_from_{}, target_to_{};
  std::array<double, kMaxChannels> far_from_{}, far_to_{};
  ReferenceSet last_{};
};

}  // namespace rig::rt
