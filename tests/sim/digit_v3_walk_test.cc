// Digit v3 (closed chains, springs, toe-motor ankles) walked by the controller in closed loop, a
// short version with the default sensor models: stand, step in place, then 0.1 m/s. It must not
// fall, must hold its place stepping in place and walk the command within the 0.05 m/s,
// and its rods must stay closed (MuJoCo's soft equality rows; the goal: under 1 mm).

#include <gtest/gtest.h>

#include "config/walk_config.h"
#include "sim/walk_runner.h"

namespace lipwalk::sim {
namespace {

TEST(DigitV3WalkTest, StepsInPlaceThenWalksATenthWithTheLoopsClosed) {
  WalkConfig config = config::RobotDefaults(robot::RobotKind::kDigitV3);
  config.sim.duration_s = 12.0;
  config.command = {CommandSegment{0.0, 0.0, 0.0, 0.0}, CommandSegment{3.0, 0.1, 0.0, 0.0}};
  const WalkSummary summary = RunWalk(config, config, {});
  ASSERT_FALSE(summary.fell) << "fell at " << summary.fall_time_s << " s";
  ASSERT_EQ(summary.segments.size(), 2u);
  EXPECT_NEAR(summary.segments[0].mean_vx_mps, 0.0, 0.05);
  EXPECT_NEAR(summary.segments[1].mean_vx_mps, 0.1, 0.05);
  EXPECT_GT(summary.steps, 30);
  EXPECT_LT(summary.max_loop_closure_error_m, 1e-3);
  EXPECT_EQ(summary.counters.qp_failures, 0);
}

TEST(DigitV3WalkTest, WalksSidewaysATenthBothWays) {
  WalkConfig config = config::RobotDefaults(robot::RobotKind::kDigitV3);
  config.sim.duration_s = 14.0;
  config.command = {CommandSegment{0.0, 0.0, 0.1, 0.0}, CommandSegment{8.0, 0.0, -0.1, 0.0}};
  const WalkSummary summary = RunWalk(config, config, {});
  ASSERT_FALSE(summary.fell) << "fell at " << summary.fall_time_s << " s";
  ASSERT_EQ(summary.segments.size(), 2u);
  EXPECT_NEAR(summary.segments[0].mean_vy_mps, 0.1, 0.05);
  EXPECT_NEAR(summary.segments[1].mean_vy_mps, -0.1, 0.05);
  EXPECT_LT(summary.max_loop_closure_error_m, 1e-3);
}

}  // namespace
}  // namespace lipwalk::sim
