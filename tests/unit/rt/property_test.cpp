// Seeded randomised property (ruckig/LinuxCNC style): whatever the controller and whatever the
// HAL delivers — random references, random measurements, NaN dropouts, invalid flags — every
// command that reaches the HAL is finite and inside the valve limit, and a cycle that saw a
// non-finite controlled feedback never writes a command. Case count from RIG_PROPERTY_CASES.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

#include "fakes.hpp"
#include "rig/config.hpp"
#include "rig/control/factory.hpp"
#include "rt/cycle.hpp"

namespace rig::rt {
namespace {

int cases() {
  const char* env = std::getenv("RIG_PROPERTY_CASES");
  return env != nullptr ? std::atoi(env) : 40;
}

const char* kControllers[] = {
    "{type: pid, kp: 0.0012, ki: 0.03, kd: 1e-5, kff: 6e-5, velocity_ff: 31, delta_p_gain: 1e-7}",
    "{type: tvcrc, model: {area_m2: 1.88e-3, total_volume_m3: 0.38e-3, bulk_modulus_Pa: 6.9e8, "
    "leakage_m3_per_s_Pa: 4.6e-17, mass_kg: 500, viscous_Ns_per_m: 7500, "
    "sensor_stiffness_N_per_m: 5.0e5}, valve: {rated_flow_L_per_min: 38, rated_drop_Pa: 7.0e6, "
    "supply_Pa: 8.0e6, return_Pa: 1.0e5}}",
    "{type: nlc, k0: 750, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, "
    "leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, "
    "rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8}",
};

class RandomTrajectory final : public Trajectory {
 public:
  explicit RandomTrajectory(std::uint64_t seed) : rng_(seed) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (auto& c : c_) c = u(rng_);
  }
  Derivatives at(double t) const noexcept override {
    const double w = 2.0 * 3.14159 * (1.0 + 20.0 * std::abs(c_[1]));
    return {5000.0 * c_[0] * std::sin(w * t), 5000.0 * c_[0] * w * std::cos(w * t),
            -5000.0 * c_[0] * w * w * std::sin(w * t),
            -5000.0 * c_[0] * w * w * w * std::cos(w * t)};
  }

 private:
  std::mt19937_64 rng_;
  std::array<double, 2> c_{};
};

TEST(CycleProperty, CommandsReachingTheHalAreAlwaysFiniteAndLimited) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> p01(0.0, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int n = 0; n < cases(); ++n) {
    const char* yaml = kControllers[n % 3];
    auto doc = config::load_text(std::string("c: ") + yaml, "property.yaml", {});
    auto r = doc.root->child("c");
    Channel ch;
    ch.name = "force";
    ch.valve_limit_V = 1.0 + 9.0 * p01(rng);
    ch.controller = control::make(r, {ControlledVariable::force, 1e-3, ch.valve_limit_V});
    ASSERT_NE(ch.controller, nullptr) << config::report(*doc.context);
    ch.safety.used_signals = ch.controller->feedbacks() | control::signal_bit(Signal::force);
    ch.reference = std::make_unique<RandomTrajectory>(rng());
    std::vector<Channel> channels;
    channels.push_back(std::move(ch));

    testing::ScriptedBackend hal;
    const double dropout = 0.02 * p01(rng);
    bool saw_bad_feedback = false;
    hal.script = [&](Sample& s) {
      auto& y = s.ch[0];
      y = ChannelSample{};
      y.force_N = 8000.0 * u(rng);
      y.position_m = 0.01 * u(rng);
      y.pressure_a_Pa = 4e6 + 4e6 * u(rng);
      y.pressure_b_Pa = 4e6 + 4e6 * u(rng);
      y.supply_Pa = 8e6;
      y.return_Pa = 1e5;
      if (p01(rng) < dropout) y.force_N = nan;
      if (p01(rng) < dropout) y.pressure_a_Pa = nan;
      if (p01(rng) < dropout) y.mark(Signal::force, Fault::below_range);
      saw_bad_feedback = !std::isfinite(y.force_N) || !y.valid(Signal::force);
    };
    RunPlan plan;
    plan.duration_s = 0.5;
    plan.fade_s = 0.0;
    plan.low_s = 0.0;
    plan.high_s = 0.0;
    RunSequence sequence({0.0, 0.0, plan.duration_s, plan.post_fault_s, 1.0});
    CycleIo io;
    io.sequence = &sequence;
    Cycle cycle(hal, channels, io, plan, {});
    cycle.arm(0.0);
    for (int k = 0; k < 500 && !sequence.done(); ++k) {
      const int writes = hal.writes;
      (void)cycle.step(k * 1e-3, static_cast<std::uint64_t>(k), 0, 0.0);
      if (hal.writes > writes) {
        const double v = hal.written.ch[0].valve_V;
        ASSERT_TRUE(std::isfinite(v)) << yaml << " case " << n << " cycle " << k;
        ASSERT_LE(std::abs(v), channels[0].valve_limit_V) << yaml;
        // A controller command (not the safe null) never goes out on a bad feedback.
        if (v != 0.0) {
          ASSERT_FALSE(saw_bad_feedback) << "command on bad feedback: " << yaml;
        }
      }
    }
  }
}

}  // namespace
}  // namespace rig::rt
