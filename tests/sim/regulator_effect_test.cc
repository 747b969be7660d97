// The frontal neural regulator on the robot (the paper's claim): walking at 0.1 m/s, the lateral
// pre-impact error ||e|| after the first 10 s is clearly smaller with the regulator than without
// it. Measured at 25 s: 0.046 on, 0.135 off; the paper reports 0.06 against 0.10.

#include <gtest/gtest.h>

#include "sim/walk_runner.h"

namespace lipwalk::sim {
namespace {

WalkSummary WalkAtATenth(bool frontal_adapt) {
  WalkConfig config;
  config.sim.duration_s = 25.0;
  config.command = {CommandSegment{0.0, 0.0, 0.0, 0.0}, CommandSegment{3.0, 0.1, 0.0, 0.0}};
  config.footstep.frontal.adapt = frontal_adapt;
  return RunWalk(config, config, {});
}

TEST(RegulatorEffectTest, TheFrontalRegulatorReducesTheLateralError) {
  const WalkSummary with = WalkAtATenth(true);
  const WalkSummary without = WalkAtATenth(false);
  ASSERT_FALSE(with.fell);
  ASSERT_FALSE(without.fell);
  EXPECT_LT(with.mean_lateral_error, 0.6 * without.mean_lateral_error)
      << "on " << with.mean_lateral_error << ", off " << without.mean_lateral_error;
}

}  // namespace
}  // namespace lipwalk::sim
