// The command stage: the envelope clamps (and counts), the rate limit, the start-up hold, and the
// heading as the integral of the applied yaw rate.

#include "control/command_shaper.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace lipwalk::control {
namespace {

constexpr double kPeriod_s = 0.001;

TEST(CommandShaperTest, CommandsBeyondTheEnvelopeAreClampedAndCounted) {
  const CommandEnvelope envelope;
  CommandShaper shaper(envelope);
  const WalkCommand beyond{envelope.max_forward_mps + 0.3, -envelope.max_lateral_mps - 0.1,
                           envelope.max_yaw_rate_radps + 1.0};
  for (int tick = 0; tick < 5000; ++tick) shaper.Update(beyond, true, true, kPeriod_s);
  EXPECT_EQ(shaper.clamps(), 5000);
  EXPECT_DOUBLE_EQ(shaper.applied().vx_mps, envelope.max_forward_mps);
  EXPECT_DOUBLE_EQ(shaper.applied().vy_mps, -envelope.max_lateral_mps);
  EXPECT_DOUBLE_EQ(shaper.applied().yaw_rate_radps, envelope.max_yaw_rate_radps);
  // Inside the envelope nothing more is counted.
  shaper.Update({0.1, 0.0, 0.0}, true, true, kPeriod_s);
  EXPECT_EQ(shaper.clamps(), 5000);
}

TEST(CommandShaperTest, ANonFiniteCommandIsTakenAsZero) {
  CommandShaper shaper(CommandEnvelope{});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int tick = 0; tick < 100; ++tick) shaper.Update({0.2, 0.0, 0.0}, true, true, kPeriod_s);
  const double before = shaper.applied().vx_mps;
  shaper.Update({nan, std::numeric_limits<double>::infinity(), nan}, true, true, kPeriod_s);
  EXPECT_EQ(shaper.clamps(), 1);
  EXPECT_TRUE(std::isfinite(shaper.applied().vx_mps));
  EXPECT_LT(shaper.applied().vx_mps, before);  // ramping toward 0
  EXPECT_EQ(shaper.applied().vy_mps, 0.0);
}

TEST(CommandShaperTest, ChangesAreRateLimited) {
  CommandEnvelope envelope;
  envelope.acceleration_mps2 = 0.5;
  CommandShaper shaper(envelope);
  const double step_mps = envelope.acceleration_mps2 * kPeriod_s;
  double previous = 0.0;
  int ticks_to_reach = 0;
  while (shaper.applied().vx_mps < 0.8 && ticks_to_reach < 10000) {
    shaper.Update({0.8, 0.0, 0.0}, true, false, kPeriod_s);
    EXPECT_LE(shaper.applied().vx_mps - previous, step_mps * (1 + 1e-12));
    previous = shaper.applied().vx_mps;
    ++ticks_to_reach;
  }
  // 0.8 m/s at 0.5 m/s^2 takes 1.6 s.
  EXPECT_NEAR(ticks_to_reach * kPeriod_s, 0.8 / envelope.acceleration_mps2, 2 * kPeriod_s);
}

TEST(CommandShaperTest, HoldsZeroUntilItMayFollow) {
  CommandShaper shaper(CommandEnvelope{});
  for (int tick = 0; tick < 500; ++tick) shaper.Update({0.3, 0.2, 0.5}, false, true, kPeriod_s);
  EXPECT_EQ(shaper.applied().vx_mps, 0.0);
  EXPECT_EQ(shaper.applied().vy_mps, 0.0);
  EXPECT_EQ(shaper.applied().yaw_rate_radps, 0.0);
  EXPECT_EQ(shaper.requested().vx_mps, 0.3);
}

TEST(CommandShaperTest, HeadingIsTheIntegralOfTheAppliedYawRateWhileStepping) {
  CommandShaper shaper(CommandEnvelope{});
  double integral_rad = 0.0;
  for (int tick = 0; tick < 3000; ++tick) {
    shaper.Update({0.0, 0.0, 0.4}, true, tick >= 1000, kPeriod_s);
    if (tick >= 1000) integral_rad += shaper.applied().yaw_rate_radps * kPeriod_s;
  }
  EXPECT_NEAR(shaper.heading_rad(), integral_rad, 1e-12);
  EXPECT_GT(shaper.heading_rad(), 0.7);  // 2 s at 0.4 rad/s, less the first 0.4 s of ramp
  EXPECT_NEAR(shaper.HeadingAhead_rad(0.5), shaper.heading_rad() + 0.4 * 0.5, 1e-12);
}

}  // namespace
}  // namespace lipwalk::control
