#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rig/config.hpp"
#include "rig/estimate.hpp"

namespace {

using rig::ChannelSample;
using rig::Fault;
using rig::Signal;
using rig::estimate::ChannelEstimator;

constexpr double kDt = 1e-3;

TEST(ChannelEstimator, FillsPistonAndFarEndVelocitiesFromTheirPositions) {
  ChannelEstimator est;
  est.configure({30.0, 1.0}, kDt);
  ChannelSample y;
  est.reset(y);
  for (int k = 1; k <= 500; ++k) {
    y.position_m = 0.01 * k * kDt;
    y.far_end_position_m = -0.03 * k * kDt;
    est.update(y);
  }
  EXPECT_NEAR(y.velocity_mps, 0.01, 1e-8);
  EXPECT_NEAR(y.far_end_velocity_mps, -0.03, 1e-8);
}

TEST(ChannelEstimator, HoldsTheEstimateWhilePositionIsInvalidOrNonFinite) {
  ChannelEstimator est;
  est.configure({30.0, 1.0}, kDt);
  ChannelSample y;
  est.reset(y);
  for (int k = 1; k <= 500; ++k) {
    y.position_m = 0.01 * k * kDt;
    est.update(y);
  }
  const double before = y.velocity_mps;
  y.position_m = 1e3;  // garbage from a broken wire
  y.mark(Signal::position, Fault::below_range);
  est.update(y);
  EXPECT_DOUBLE_EQ(y.velocity_mps, before);
  y.mark(Signal::position, Fault::none);
  y.position_m = std::numeric_limits<double>::quiet_NaN();
  est.update(y);
  EXPECT_DOUBLE_EQ(y.velocity_mps, before);
  EXPECT_TRUE(std::isfinite(y.far_end_velocity_mps));
}

TEST(ReadFilterConfig, DefaultsToPaper004ThirtyHertzCriticallyDamped) {
  auto doc = rig::config::load_text("estimate: {}\n", "test.yaml", {});
  auto r = doc.root->child("estimate");
  const auto cfg = rig::estimate::read_filter_config(r);
  EXPECT_TRUE(doc.context->errors.empty()) << rig::config::report(*doc.context);
  EXPECT_DOUBLE_EQ(cfg.cutoff_Hz, 30.0);
  EXPECT_DOUBLE_EQ(cfg.damping, 1.0);
}

TEST(ReadFilterConfig, ReportsBadDampingAndUnknownKeysWithTheirPosition) {
  auto doc = rig::config::load_text("estimate:\n  cutoff_Hz: 50\n  damping: 0\n  cutof_Hz: 3\n",
                                    "test.yaml", {});
  auto r = doc.root->child("estimate");
  const auto cfg = rig::estimate::read_filter_config(r);
  EXPECT_DOUBLE_EQ(cfg.cutoff_Hz, 50.0);
  ASSERT_EQ(doc.context->errors.size(), 2u) << rig::config::report(*doc.context);
  EXPECT_EQ(doc.context->errors[0].where, "test.yaml:3:12");
  EXPECT_EQ(doc.context->errors[0].key, "estimate.damping");
  EXPECT_EQ(doc.context->errors[1].where, "test.yaml:4:3");
  EXPECT_EQ(doc.context->errors[1].key, "estimate.cutof_Hz");
}

}  // namespace
