#pragma once
// The controller interface. One controller instance drives one channel.
//
// configure-time work (parsing, sizing, allocation) happens in the constructor, which may throw.
// reset() and step() run on the RT thread: noexcept, allocation-free, lock-free.

#include <cstdint>
#include <span>
#include <string_view>

#include "rig/signals.hpp"
#include "rig/status.hpp"

namespace rig::control {

[[nodiscard]] constexpr std::uint32_t signal_bit(Signal s) noexcept {
  return std::uint32_t{1} << static_cast<unsigned>(s);
}
// The piston's hydraulic state, what the model-based laws (NLC, LSFI, TVCRC, the NN) read.
inline constexpr std::uint32_t kPistonStateSignals =
    signal_bit(Signal::position) | signal_bit(Signal::pressure_a) | signal_bit(Signal::pressure_b);

struct StepInput {
  const ChannelSample& y;     // measured (and estimated) signals of this channel
  const ChannelReference& r;  // desired trajectory of the controlled variable + far-end motion
  double t_s;                 // loop time
  double dt_s;                // nominal period (the step size the discrete laws use)
};

// Up to this many named internal signals per controller go into telemetry.
inline constexpr std::size_t kMaxInternals = 12;

class Controller {
 public:
  virtual ~Controller() = default;

  [[nodiscard]] virtual std::string_view type() const noexcept = 0;

  // RT. Called on arm: clears integrators, filters and adaptive states so the first step starts
  // from the measured state (bumpless start).
  virtual void reset(const ChannelSample& y) noexcept = 0;

  // RT. Computes the channel command (valve_V or drive_speed_radps) for this cycle. Returns
  // StepStatus::error if it cannot produce a meaningful command; the loop then faults the rig.
  // The loop itself checks the command for finiteness and saturates it.
  [[nodiscard]] virtual StepStatus step(const StepInput& in, ChannelCommand& out) noexcept = 0;

  // Names (with units, e.g. "p_term_V") of the internal signals, fixed at construction.
  [[nodiscard]] virtual std::span<const std::string_view> internal_names() const noexcept {
    return {};
  }
  // RT. Copies the current internal signals, in internal_names() order, into `out`.
  virtual void internals(std::span<double> out) const noexcept { (void)out; }

  // The measured signals (bit i = rig::Signal i, see signal_bit) the law reads besides the
  // channel's controlled variable. The supervisor refuses hydraulics while one is invalid and
  // interlocks when one goes invalid with the loop closed.
  [[nodiscard]] virtual std::uint32_t feedbacks() const noexcept { return 0; }

  // A condition the controller latched during the run that the operator must hear about even
  // though it is not a fault (e.g. a barrier-Lyapunov constraint reached); empty if none. Read
  // after the run; cleared by reset().
  [[nodiscard]] virtual std::string_view latched_warning() const noexcept { return {}; }

  // Bumpless gain change (a `rigctl reload` that only retunes). A replacement controller, built
  // off the RT thread from the edited file, takes over from the running one at the top of a
  // cycle; before its first step() the RT thread calls bumpless_from() on it with the command
  // the running controller last produced (after the loop's saturation) and this cycle's
  // measurement and reference. A controller that implements it seeds its filters from `y` and
  // sets its integrating state so that its first step() with the same y and ref returns
  // last_output (as far as its own integrator limits allow), so the swap puts no step into the
  // valve command. bumpless_capable() says whether it does; the reload planner refuses a live
  // gain change to a controller that returns false (the change then needs SAFE state). RT.
  [[nodiscard]] virtual bool bumpless_capable() const noexcept { return false; }
  virtual void bumpless_from(double last_output, const ChannelSample& y,
                             const ChannelReference& ref) noexcept {
    (void)last_output;
    (void)y;
    (void)ref;
  }
};

}  // namespace rig::control
