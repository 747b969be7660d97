// Closed-loop walking in MuJoCo: short versions of the acceptance runs (a few simulated seconds
// each, so CI stays fast). The long ones run with scripts/acceptance.sh. Every check reads what
// the simulation did (base motion, falls), never what the controller says about itself.

#include "sim/walk_runner.h"
#include "sim_testing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

namespace lipwalk::sim {
namespace {

using testing::ReadFile;
using testing::ReadLogColumns;
using testing::TempDir;
using testing::Unwrapped;

WalkConfig Scenario(double duration_s, double vx_mps, double vy_mps) {
  WalkConfig scenario;
  scenario.sim.duration_s = duration_s;
  // The controller stands 1 s and steps in place 2 s before the command applies.
  scenario.command = {CommandSegment{0.0, 0.0, 0.0, 0.0}, CommandSegment{3.0, vx_mps, vy_mps, 0.0}};
  return scenario;
}

// A walk with its outputs written to `dir`.
WalkSummary RunWritingTo(const WalkConfig& scenario, const std::filesystem::path& dir) {
  RunOptions options;
  options.out_dir = dir.string();
  return RunWalk(scenario, {}, options);
}

TEST(WalkRunnerTest, StepsInPlaceWithoutFallingOrDrifting) {
  const WalkSummary summary = RunWalk(Scenario(12.0, 0.0, 0.0), {}, {});
  EXPECT_FALSE(summary.fell) << "fell at " << summary.fall_time_s;
  EXPECT_GT(summary.steps, 30);  // it really steps: about one step per 0.3 s after t = 1 s
  EXPECT_LT(summary.max_horizontal_drift_m, 0.3);
}

// Walks the scenario without a fall, its last segment's mean velocity within 0.05 m/s of the
// command.
void ExpectWalksTheCommand(const WalkConfig& scenario,
                           const control::WalkingSettings& settings = {}) {
  const WalkSummary summary = RunWalk(scenario, settings, {});
  ASSERT_FALSE(summary.fell) << "fell at " << summary.fall_time_s;
  const SegmentResult& walking = summary.segments.back();
  ASSERT_TRUE(walking.complete);
  EXPECT_NEAR(walking.mean_vx_mps, walking.cmd_vx_mps, 0.05);
  EXPECT_NEAR(walking.mean_vy_mps, walking.cmd_vy_mps, 0.05);
}

TEST(WalkRunnerTest, WalksForwardAtTheCommandedSpeed) {
  ExpectWalksTheCommand(Scenario(15.0, 0.2, 0.0));
}

TEST(WalkRunnerTest, WalksSideways) { ExpectWalksTheCommand(Scenario(15.0, 0.0, 0.1)); }

TEST(WalkRunnerTest, SameSeedGivesTheSameLogBitForBit) {
  const std::filesystem::path a = TempDir("det_a");
  const std::filesystem::path b = TempDir("det_b");
  RunOptions options;
  options.out_dir = a.string();
  RunWalk(Scenario(4.0, 0.1, 0.0), {}, options);
  options.out_dir = b.string();
  RunWalk(Scenario(4.0, 0.1, 0.0), {}, options);
  const std::string log_a = ReadFile(a / "log.csv");
  ASSERT_GT(log_a.size(), 1000u);
  EXPECT_EQ(log_a, ReadFile(b / "log.csv"));
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

TEST(WalkRunnerTest, WritesCompleteOutputsWithTheRequiredColumns) {
  const std::filesystem::path dir = TempDir("outputs");
  const WalkSummary summary = RunWritingTo(Scenario(2.0, 0.0, 0.0), dir);
  ASSERT_TRUE(std::filesystem::exists(dir / "log.csv"));
  ASSERT_TRUE(std::filesystem::exists(dir / "summary.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "log.csv.partial"));
  std::ifstream log(dir / "log.csv");
  std::string header;
  std::getline(log, header);
  for (const char* column : {"t", "base_x", "base_y", "base_z", "base_yaw", "com_x", "com_y",
                             "com_z", "cmd_vx", "cmd_vy", "stance", "lateral_error"}) {
    EXPECT_NE(("," + header + ",").find("," + std::string(column) + ","), std::string::npos)
        << column;
  }
  // At least 100 Hz: 2 s give at least 200 rows after the header.
  int rows = 0;
  for (std::string line; std::getline(log, line);) ++rows;
  EXPECT_GE(rows, 199);
  EXPECT_NEAR(summary.duration_s, 2.0, 1e-6);
  std::filesystem::remove_all(dir);
}

TEST(WalkRunnerTest, AFallIsDetectedAndTheRunStopsInDampingMode) {
  WalkConfig scenario = Scenario(10.0, 0.0, 0.0);
  // A 1 s shove of 600 N sideways: no controller catches that.
  scenario.disturbances.push_back(Disturbance{2.0, {0.0, 600.0, 0.0}, 1.0});
  const WalkSummary summary = RunWalk(scenario, {}, {});
  ASSERT_TRUE(summary.fell);
  EXPECT_GT(summary.fall_time_s, 2.0);
  EXPECT_LT(summary.fall_time_s, 4.0);
  // The run ends shortly after the fall (0.5 s of damping), not at the configured duration.
  EXPECT_LT(summary.duration_s, summary.fall_time_s + 0.6);
  EXPECT_FALSE(summary.segments.back().complete);
}

TEST(WalkRunnerTest, ACleanStopEndsSteppingInPlace) {
  WalkConfig scenario = Scenario(14.0, 0.2, 0.0);
  scenario.sim.stop_at_end_s = 5.0;  // walk 6 s at 0.2 m/s, then stop
  const std::filesystem::path dir = TempDir("stop");
  const WalkSummary summary = RunWritingTo(scenario, dir);
  ASSERT_FALSE(summary.fell) << "fell at " << summary.fall_time_s;
  EXPECT_TRUE(summary.stopped);
  // Stepping in place over the last two seconds: the base stays within 10 cm.
  const auto log = ReadLogColumns(dir / "log.csv", {"t", "base_x", "base_y"});
  const std::vector<double>& t = log.at("t");
  const std::size_t first =
      std::lower_bound(t.begin(), t.end(), scenario.sim.duration_s - 2.0) - t.begin();
  ASSERT_GT(t.size() - first, 50u);
  const std::size_t last = t.size() - 1;
  EXPECT_LT(std::hypot(log.at("base_x")[last] - log.at("base_x")[first],
                       log.at("base_y")[last] - log.at("base_y")[first]),
            0.10);
  std::filesystem::remove_all(dir);
}

// Issue acceptance, shortened: 0.3 rad/s at 0.3 m/s turns the heading by the integral of the
// command (within 10 %), without a fall.
TEST(WalkRunnerTest, TurnsAtTheCommandedYawRate) {
  WalkConfig scenario = Scenario(13.0, 0.3, 0.0);
  scenario.command.back().yaw_rate_radps = 0.3;
  const std::filesystem::path dir = TempDir("turn");
  const WalkSummary summary = RunWritingTo(scenario, dir);
  ASSERT_FALSE(summary.fell) << "fell at " << summary.fall_time_s;
  // Unwrapped base yaw from the log, between the command's start and the end.
  const auto log = ReadLogColumns(dir / "log.csv", {"t", "base_yaw"});
  const std::vector<double>& t = log.at("t");
  const std::vector<double> yaw = Unwrapped(log.at("base_yaw"));
  const std::size_t start = std::lower_bound(t.begin(), t.end(), 3.0) - t.begin();
  ASSERT_LT(start, t.size());
  const double commanded = 0.3 * (scenario.sim.duration_s - 3.0);
  EXPECT_NEAR(yaw.back() - yaw[start], commanded, 0.1 * commanded);
  std::filesystem::remove_all(dir);
}

// Issue acceptance, shortened (scripts/acceptance.sh holds 0.5 m/s for 5 minutes): with no yaw
// command the base keeps the commanded heading. The torso yaws back and forth every step, so the
// heading is the mean over whole strides (5 s windows, about 8 strides).
TEST(WalkRunnerTest, HoldsItsHeadingWalkingAtHalfAMetrePerSecond) {
  const std::filesystem::path dir = TempDir("heading");
  const WalkSummary summary = RunWritingTo(Scenario(35.0, 0.5, 0.0), dir);
  ASSERT_FALSE(summary.fell) << "fell at " << summary.fall_time_s;
  const auto log = ReadLogColumns(dir / "log.csv", {"t", "base_yaw", "heading"});
  const std::vector<double>& t = log.at("t");
  const std::vector<double> yaw = Unwrapped(log.at("base_yaw"));
  double worst_rad = 0.0;
  std::size_t windows = 0;
  for (double window_start_s = 5.0; window_start_s + 5.0 <= 35.0; window_start_s += 5.0) {
    double sum = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] < window_start_s || t[i] >= window_start_s + 5.0) continue;
      sum += yaw[i] - log.at("heading")[i];
      ++count;
    }
    ASSERT_GT(count, 0);
    worst_rad = std::max(worst_rad, std::abs(sum / count));
    ++windows;
  }
  EXPECT_EQ(windows, 6u);
  EXPECT_LT(worst_rad, 0.05);
  std::filesystem::remove_all(dir);
}

// Issue acceptance, shortened (the full paper profile: scripts/acceptance.sh and the note of
// issue 7): the LQR footstep gain on both planes walks at the commanded speed like deadbeat.
TEST(WalkRunnerTest, LqrFootstepGainWalksTheCommandedSpeed) {
  control::WalkingSettings settings;
  settings.footstep.sagittal_gain = lip::StepGainKind::kLqr;
  settings.footstep.frontal_gain = lip::StepGainKind::kLqr;
  ExpectWalksTheCommand(Scenario(20.0, 0.3, 0.0), settings);
}

// The template undershoots the commanded speed on the robot (a model mismatch the deadbeat law
// turns into a persistent error); the sagittal neural regulator removes most of it. Measured over
// the full paper profile: 0.095 / 0.168 / 0.205 m/s without it for 0.15 / 0.25 / 0.3, with it
// 0.154 / 0.260 / 0.313.
TEST(WalkRunnerTest, SagittalAdaptationReducesTheSteadySpeedError) {
  // The speed trim off in both: it removes the template's undershoot too (its own test is
  // tests/control/velocity_trim_test.cc).
  control::WalkingSettings with;
  with.footstep.velocity_trim.gain_per_s = {0.0, 0.0};
  control::WalkingSettings without = with;
  without.footstep.sagittal.adapt = false;
  const WalkSummary adapted = RunWalk(Scenario(20.0, 0.3, 0.0), with, {});
  const WalkSummary template_only = RunWalk(Scenario(20.0, 0.3, 0.0), without, {});
  ASSERT_FALSE(adapted.fell) << "fell at " << adapted.fall_time_s;
  ASSERT_FALSE(template_only.fell) << "fell at " << template_only.fall_time_s;
  const double error_adapted = std::abs(adapted.segments.back().error_vx_mps);
  const double error_template = std::abs(template_only.segments.back().error_vx_mps);
  EXPECT_LT(error_adapted, 0.5 * error_template)
      << "adapted " << error_adapted << " m/s, template only " << error_template << " m/s";
}

// The envelope (issue acceptance, shortened: scripts/acceptance.sh walks configs/
// envelope-ramp.yaml): each command reached at the controller's rate limit from stepping in
// place, then walked; the mean velocity over the last 6 s (the runner's, in the heading frame)
// within 0.05 m/s of the command, and the yaw rate within 10 %. On the onboard estimator (the
// default) except 1.0 m/s forward, on the true state: straight from stepping in place to 1.0 m/s
// the onboard walk falls at 7.6 s (the acceptance's ramp, 20 s at 0.5 m/s first, walks it;
// docs/estimation.md, "Limits"). At 1.0 m/s the heading wobbles slowly (0.1-0.28 rad, a period
// of about 16 s, on both step-time schedules: docs/step_timing.md), so a 6 s mean of its rate is
// held to 0.05 rad/s there. Turning while walking is 0.5 rad/s: at 0.6 rad/s this start (stepping
// in place straight into the turn) falls on 3 of sim.seed 1-8, at 0.5 on none.
struct EnvelopeCase {
  const char* name;
  double vx_mps;
  double vy_mps;
  double yaw_rate_radps;
  estimation::EstimatorKind estimator = estimation::EstimatorKind::kOnboard;
  double yaw_rate_tolerance_radps = 0.02;
};

class EnvelopeTest : public ::testing::TestWithParam<EnvelopeCase> {};

TEST_P(EnvelopeTest, WalksTheCommand) {
  const EnvelopeCase& c = GetParam();
  WalkConfig scenario = Scenario(17.0, c.vx_mps, c.vy_mps);
  scenario.command.back().yaw_rate_radps = c.yaw_rate_radps;
  control::WalkingSettings settings;
  settings.estimator = c.estimator;
  const WalkSummary summary = RunWalk(scenario, settings, {});
  ASSERT_FALSE(summary.fell) << "fell at " << summary.fall_time_s;
  const SegmentResult& walking = summary.segments.back();
  ASSERT_TRUE(walking.complete);
  ASSERT_EQ(walking.window_start_s, 10.0);  // the command is reached by 3 + 1.0 / 0.5 = 5 s
  EXPECT_NEAR(walking.mean_vx_mps, c.vx_mps, 0.05);
  EXPECT_NEAR(walking.mean_vy_mps, c.vy_mps, 0.05);
  EXPECT_NEAR(walking.mean_yaw_rate_radps, c.yaw_rate_radps,
              std::max(c.yaw_rate_tolerance_radps, 0.1 * std::abs(c.yaw_rate_radps)));
  EXPECT_EQ(summary.counters.command_clamps, 0);
}

INSTANTIATE_TEST_SUITE_P(Commands, EnvelopeTest,
                         ::testing::Values(EnvelopeCase{"Forward1mps", 1.0, 0.0, 0.0,
                                                        estimation::EstimatorKind::kTruth, 0.05},
                                           EnvelopeCase{"BackwardHalf", -0.5, 0.0, 0.0},
                                           EnvelopeCase{"Left0p3", 0.0, 0.3, 0.0},
                                           EnvelopeCase{"Right0p3", 0.0, -0.3, 0.0},
                                           EnvelopeCase{"TurnInPlace", 0.0, 0.0, -0.8},
                                           EnvelopeCase{"TurnWhileWalking", 0.5, 0.0, 0.5}),
                         [](const ::testing::TestParamInfo<EnvelopeCase>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace lipwalk::sim
