#pragma once
// `type: fuzzy_pid` — a fuzzy self-tuning PID (paper 002's second baseline, sec. IV-B: "the
// structure of fuzzy PID is developed as shown in [20]"; [20] is not in the extraction, so this
// is the standard Mamdani design, fuzzy_pid_rules.hpp). Force or position, valve or drive.
//
//   controller:
//     type: fuzzy_pid
//     kp: 0.25               # base gains: command unit per unit of the controlled variable
//     ki: 0.05               #   (V or rad/s per N or m), per (unit s), per (unit/s)
//     kd: 0.01
//     e_scale: 30            # 1/unit: E = e_scale e, label units (3 = PB)
//     de_scale: 10           # 1/(unit/s): EC = de_scale de/dt
//     dkp_scale: 0.05        # command/unit per label: Kp = max(kp + dkp_scale dKp, 0)
//     dki_scale: 0.01        #   dKp, dKi, dKd in [-3, 3] from the rule tables
//     dkd_scale: 0.002
//     derivative_filter_Hz: 20   # de/dt and the D term's dy/dt, first order
//     anti_windup_gain: 1000     # Kt, 1/s, Kt * period_s <= 1; default 1/period_s
//     output_limit_V: 10     # or output_limit_radps on a drive channel; default the channel's
//
// Law, one step with T = dt (backward Euler as in pid.hpp):
//   e = r - y;  ec = de/dt, filtered;  (dKp, dKi, dKd) = infer(E, EC);  Kx = max(kx + dkx_scale
//   dKx, 0), so each gain stays in [max(kx - 3 dkx_scale, 0), kx + 3 dkx_scale];
//   I_k = I' + Ki e T;  u = Kp e + I_k - Kd dy/dt;  command = clamp(u, +/- limit);
//   I' = I_k + min(Kt T, 1) (command - u)   (back-calculation anti-windup, Astrom & Murray 10.4).
// The integral accumulates Ki e T with the gain of the moment (the scheduled gain scales the
// increment, not the stored integral: a gain change then causes no output jump). The D term
// acts on the measurement (no derivative kick); ec, the fuzzy input, is the filtered rate of e.
// The defaults above (no defaults in code for the gains or scales) are only an illustration.
//
// Tuning. Start from a working PID as the base gains: the tables are ZO at e = 0, so near the
// set point the loop is that PID. e_scale = 3 / e_big, e_big the error that should get the full
// schedule; de_scale = 3 / ec_big likewise for the rate. On a tracked sine the peak error comes
// with ec ~ 0, where (PB, ZO) gives dKp = PM, dKi = NM, dKd = NB: there Kp = kp + ~2 dkp_scale,
// Ki = ki - ~2 dki_scale, Kd = kd - ~8/3 dkd_scale (the clipped outer label's centroid);
// dkd_scale = kd / 3 keeps Kd >= kd - 3 dkd_scale = 0 and lowers it to kd / 9 there. Paper 002's
// three scenarios (config/scenarios/paper002-case*.yaml) document one such tuning on the simulated
// EHA.

#include <array>
#include <memory>
#include <span>
#include <string_view>

#include "control/first_order.hpp"
#include "rig/config.hpp"
#include "rig/control/controller.hpp"
#include "rig/control/factory.hpp"

namespace rig::control {

struct FuzzyPidGains {
  double kp = 0.0, ki = 0.0, kd = 0.0;
  double e_scale = 1.0, de_scale = 1.0;
  double dkp_scale = 0.0, dki_scale = 0.0, dkd_scale = 0.0;
  double derivative_filter_Hz = 20.0;
  double anti_windup_gain = 1000.0;
  double output_limit = 10.0;
};

// Non-RT; calls r.done().
FuzzyPidGains read_fuzzy_pid_gains(config::Reader& r, const ChannelContext& channel);

class FuzzyPid final : public Controller {
 public:
  FuzzyPid(const FuzzyPidGains& gains, ControlledVariable controlled, Actuator actuator);

  [[nodiscard]] std::string_view type() const noexcept override { return "fuzzy_pid"; }
  void reset(const ChannelSample& y) noexcept override;
  // Returns error, leaving every state untouched, when the controlled signal is invalid or
  // non-finite, the reference is non-finite or dt <= 0.
  [[nodiscard]] StepStatus step(const StepInput& in, ChannelCommand& out) noexcept override;
  [[nodiscard]] std::span<const std::string_view> internal_names() const noexcept override;
  void internals(std::span<double> out) const noexcept override;
  // Bumpless takeover (controller.hpp), as Pid's: the filters restart at this cycle's values and
  // the first step sets its integral to last_output - (Kp e - Kd dy/dt) with that step's
  // scheduled gains, so its unsaturated command equals last_output.
  [[nodiscard]] bool bumpless_capable() const noexcept override { return true; }
  void bumpless_from(double last_output, const ChannelSample& y,
                     const ChannelReference& ref) noexcept override;

 private:
  enum Internal : std::size_t { kKp, kKi, kKd, kI, kUnsaturated, kCount };

  FuzzyPidGains g_;
  ControlledVariable controlled_;
  Actuator actuator_;
  FilteredDerivative error_rate_;
  FilteredDerivative measurement_rate_;
  double integrator_ = 0.0;
  bool primed_ = false;
  bool bumpless_pending_ = false;
  double bumpless_output_ = 0.0;
  std::array<double, kCount> internals_{};
};

std::unique_ptr<Controller> make_fuzzy_pid(config::Reader& r, const ChannelContext& channel);

}  // namespace rig::control
