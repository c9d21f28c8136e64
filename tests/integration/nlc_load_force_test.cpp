// Paper 004's load-force NLC variant (eqs. 19-21) closes on the load cell through the specimen;
// on the paper 004 rig it must track a 5 Hz sine stably, about as well as the pressure-force NLC
// whose target differs from the load cell by friction and inertia.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/run.hpp"

namespace rig {
namespace {

const std::string kModel =
    "type: nlc, k0: 750, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, "
    "leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, "
    "rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8";

app::RunResult run(const std::string& controller, const char* out) {
  app::RigSetup setup = app::load_rig(
      RIG_SOURCE_DIR "/config/paper004.yaml",
      {"channels.0.controller={" + controller + "}",
       "channels.0.reference={type: sine, amplitude: 1500, offset: 2500, frequency_Hz: 5, "
       "soft_start: true}",
       "metrics.window={from_s: 1}", "run.duration_s=3",
       "run.out_dir=" + (std::filesystem::temp_directory_path() / out).string()});
  EXPECT_TRUE(setup.ok()) << (setup.errors.empty() ? "" : setup.errors.front().str());
  return app::run_rig(setup);
}

TEST(NlcLoadForce, TracksTheLoadCellStablyOnThePaper004Rig) {
  const auto pressure = run(kModel, "rigd_nlc_pressure");
  const auto load = run(kModel +
                            ", variant: load_force, mass_kg: 5.7, specimen_stiffness_N_per_m: 5e6, "
                            "friction: {viscous_Ns_per_m: 300, coulomb_N: 30, "
                            "smoothing_velocity_mps: 1e-3}",
                        "rigd_nlc_load");
  ASSERT_EQ(pressure.exit_code, 0) << pressure.error;
  ASSERT_EQ(load.exit_code, 0) << load.error;
  const double rmse_load = load.channels[0].metrics.rmse;
  EXPECT_LT(rmse_load, 0.1 * 1500.0);  // stable, and well inside the sine's amplitude
  EXPECT_LT(rmse_load, 1.5 * pressure.channels[0].metrics.rmse);
}

}  // namespace
}  // namespace rig
