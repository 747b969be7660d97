// The onboard estimator against the simulator's truth on a short walk (the default sensors, the
// controller on the onboard estimate): the filter beats its own raw leg odometry, every true
// touchdown is detected within the controller's touchdown window, the position drifts less than
// it walks, and the summary gives it all.

#include "sim/estimation_score.h"

#include <gtest/gtest.h>

#include "sim/walk_runner.h"
#include "sim/walk_summary.h"

namespace lipwalk::sim {
namespace {

TEST(EstimationScoreTest, OnAShortWalkTheOnboardEstimateTracksTheTruth) {
  WalkConfig scenario;
  scenario.sim.duration_s = 7.0;
  scenario.command = {CommandSegment{0.0, 0.0, 0.0, 0.0}, CommandSegment{3.0, 0.3, 0.0, 0.0}};
  control::WalkingSettings settings;
  settings.estimator = estimation::EstimatorKind::kOnboard;
  const WalkSummary summary = RunWalk(scenario, settings, {});
  ASSERT_FALSE(summary.fell);
  const EstimationResult& e = summary.estimation;
  EXPECT_GT(e.samples, 6900);
  EXPECT_LT(e.velocity_rmse_mps, e.odometry_velocity_rmse_mps) << "the filter helps";
  // Each true touchdown found, late or early by less than the window the gait waits for it:
  // contact ends a step from touchdown_min_phase T on.
  const double window_ms =
      1e3 * (1.0 - settings.gait.touchdown_min_phase) * settings.gait.step_time_s;
  EXPECT_GE(e.touchdown.events, summary.steps - 1);  // one touchdown a step
  EXPECT_EQ(e.touchdown.matched, e.touchdown.events);
  EXPECT_LT(e.touchdown.worst_abs_error_ms, window_ms);
  EXPECT_EQ(e.liftoff.matched, e.liftoff.events);
  EXPECT_GT(e.distance_walked_m, 0.5);
  EXPECT_LT(e.max_position_drift_m, 0.1 * e.distance_walked_m);
  const std::string json = SummaryJson(summary);
  for (const char* key : {"\"estimation\"", "\"velocity_rmse_mps\"", "\"touchdown\"",
                          "\"worst_abs_error_ms\"", "\"position_drift_m\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
}

}  // namespace
}  // namespace lipwalk::sim
