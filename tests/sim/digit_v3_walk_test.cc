// Digit v3 (closed chains, springs, toe-motor ankles) walked by the controller in closed loop, a
// short version with the default sensor models: stand, step in place, then 0.1 m/s (and 0.5). It
// must not fall, must hold its place stepping in place and walk the command within the 0.05
// m/s, and its rods must stay closed (MuJoCo's soft equality rows; the goal: under 1 mm).

#include <gtest/gtest.h>

#include "config/walk_config.h"
#include "sim/walk_runner.h"

namespace lipwalk::sim {
namespace {

// Digit v3 with its defaults, walking two commands for duration_s, into *summary; the walk must
// not fall and has both segments (fatal: call it in ASSERT_NO_FATAL_FAILURE).
void WalkDigitV3(double duration_s, const CommandSegment& first, const CommandSegment& second,
                 WalkSummary* summary, int actuation_delay_ticks = 0) {
  WalkConfig config = config::RobotDefaults(robot::RobotKind::kDigitV3);
  config.sim.duration_s = duration_s;
  config.world.actuation_delay_ticks = actuation_delay_ticks;
  config.command = {first, second};
  *summary = RunWalk(config, config, {});
  ASSERT_FALSE(summary->fell) << "fell at " << summary->fall_time_s << " s";
  ASSERT_EQ(summary->segments.size(), 2u);
}

TEST(DigitV3WalkTest, StepsInPlaceThenWalksATenthWithTheLoopsClosed) {
  WalkSummary summary;
  ASSERT_NO_FATAL_FAILURE(WalkDigitV3(12.0, {0.0, 0.0, 0.0, 0.0}, {3.0, 0.1, 0.0, 0.0}, &summary));
  EXPECT_NEAR(summary.segments[0].mean_vx_mps, 0.0, 0.05);
  EXPECT_NEAR(summary.segments[1].mean_vx_mps, 0.1, 0.05);
  EXPECT_GT(summary.steps, 30);
  EXPECT_LT(summary.max_loop_closure_error_m, 1e-3);
  EXPECT_EQ(summary.counters.qp_failures, 0);
}

// The heading hold's speed, shortened (scripts/acceptance.sh walks it five minutes): the bounce of
// the body on the shin springs ended these walks within 4-20 s on most seeds before the stance
// knee's Kd was scaled (docs/digit_v3.md).
TEST(DigitV3WalkTest, WalksHalfAMetrePerSecond) {
  WalkSummary summary;
  ASSERT_NO_FATAL_FAILURE(WalkDigitV3(15.0, {0.0, 0.0, 0.0, 0.0}, {3.0, 0.5, 0.0, 0.0}, &summary));
  EXPECT_NEAR(summary.segments[1].mean_vx_mps, 0.5, 0.05);
  EXPECT_NEAR(summary.segments[1].mean_vy_mps, 0.0, 0.05);
  EXPECT_LT(summary.max_loop_closure_error_m, 1e-3);
}

// Digit's torques reach its motors about 3 ms late. With the Kd terms in the controller it fell
// standing at 0.8 s (both feet off the ground, every leg joint between its torque limits); with
// them in the drives, on the drives' own encoders, it stands and walks.
TEST(DigitV3WalkTest, StandsAndWalksWithThreeMillisecondsOfActuationLatency) {
  WalkSummary summary;
  ASSERT_NO_FATAL_FAILURE(
      WalkDigitV3(10.0, {0.0, 0.0, 0.0, 0.0}, {3.0, 0.3, 0.0, 0.0}, &summary, 3));
  EXPECT_NEAR(summary.segments[0].mean_vx_mps, 0.0, 0.05);
  EXPECT_NEAR(summary.segments[1].mean_vx_mps, 0.3, 0.05);
  EXPECT_LT(summary.max_loop_closure_error_m, 1e-3);
}

TEST(DigitV3WalkTest, WalksSidewaysATenthBothWays) {
  WalkSummary summary;
  ASSERT_NO_FATAL_FAILURE(WalkDigitV3(14.0, {0.0, 0.0, 0.1, 0.0}, {8.0, 0.0, -0.1, 0.0}, &summary));
  EXPECT_NEAR(summary.segments[0].mean_vy_mps, 0.1, 0.05);
  EXPECT_NEAR(summary.segments[1].mean_vy_mps, -0.1, 0.05);
  EXPECT_LT(summary.max_loop_closure_error_m, 1e-3);
}

}  // namespace
}  // namespace lipwalk::sim
