// Closed-loop walking in MuJoCo: short versions of the acceptance runs (a few simulated seconds
// each, so CI stays fast). The long ones run with scripts/acceptance.sh. Every check reads what
// the simulation did (base motion, falls), never what the controller says about itself.

#include "sim_testing.h"
#include "sim/walk_runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace lipwalk::sim {
namespace {

using testing::ReadFile;
using testing::TempDir;

WalkScenario Scenario(double duration_s, double vx_mps, double vy_mps) {
  WalkScenario scenario;
  scenario.duration_s = duration_s;
  // The controller stands 1 s and steps in place 2 s before the command applies.
  scenario.command = {CommandSegment{0.0, 0.0, 0.0, 0.0},
                      CommandSegment{3.0, vx_mps, vy_mps, 0.0}};
  return scenario;
}

TEST(WalkRunnerTest, StepsInPlaceWithoutFallingOrDrifting) {
  const WalkSummary summary = RunWalk(Scenario(12.0, 0.0, 0.0), {}, {});
  EXPECT_FALSE(summary.fell) << "fell at " << summary.fall_time_s;
  EXPECT_GT(summary.steps, 30);  // it really steps: about one step per 0.3 s after t = 1 s
  EXPECT_LT(summary.max_horizontal_drift_m, 0.3);
}

TEST(WalkRunnerTest, WalksForwardAtTheCommandedSpeed) {
  const WalkSummary summary = RunWalk(Scenario(15.0, 0.2, 0.0), {}, {});
  ASSERT_FALSE(summary.fell) << "fell at " << summary.fall_time_s;
  const SegmentResult& walking = summary.segments.back();
  ASSERT_TRUE(walking.complete);
  EXPECT_NEAR(walking.mean_vx_mps, 0.2, 0.05);
  EXPECT_NEAR(walking.mean_vy_mps, 0.0, 0.05);
}

TEST(WalkRunnerTest, WalksSideways) {
  const WalkSummary summary = RunWalk(Scenario(15.0, 0.0, 0.1), {}, {});
  ASSERT_FALSE(summary.fell) << "fell at " << summary.fall_time_s;
  const SegmentResult& walking = summary.segments.back();
  ASSERT_TRUE(walking.complete);
  EXPECT_NEAR(walking.mean_vy_mps, 0.1, 0.05);
}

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
  RunOptions options;
  options.out_dir = dir.string();
  const WalkSummary summary = RunWalk(Scenario(2.0, 0.0, 0.0), {}, options);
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
  WalkScenario scenario = Scenario(10.0, 0.0, 0.0);
  // A 1 s shove of 600 N sideways: no controller catches that.
  scenario.disturbances.push_back(Disturbance{2.0, Eigen::Vector3d(0.0, 600.0, 0.0), 1.0});
  const WalkSummary summary = RunWalk(scenario, {}, {});
  ASSERT_TRUE(summary.fell);
  EXPECT_GT(summary.fall_time_s, 2.0);
  EXPECT_LT(summary.fall_time_s, 4.0);
  // The run ends shortly after the fall (0.5 s of damping), not at the configured duration.
  EXPECT_LT(summary.duration_s, summary.fall_time_s + 0.6);
  EXPECT_FALSE(summary.segments.back().complete);
}

}  // namespace
}  // namespace lipwalk::sim

namespace lipwalk::sim {
namespace {

TEST(WalkRunnerTest, ACleanStopEndsSteppingInPlace) {
  WalkScenario scenario = Scenario(14.0, 0.2, 0.0);
  scenario.stop_at_end_s = 5.0;  // walk 6 s at 0.2 m/s, then stop
  const std::filesystem::path dir = TempDir("stop");
  RunOptions options;
  options.out_dir = dir.string();
  const WalkSummary summary = RunWalk(scenario, {}, options);
  ASSERT_FALSE(summary.fell) << "fell at " << summary.fall_time_s;
  EXPECT_TRUE(summary.stopped);
  // Stepping in place over the last two seconds: the base stays within 10 cm.
  std::ifstream log(dir / "log.csv");
  std::string line;
  std::getline(log, line);
  std::vector<std::pair<double, double>> xy_last_second;
  while (std::getline(log, line)) {
    std::stringstream row(line);
    std::string t, x, y;
    std::getline(row, t, ',');
    std::getline(row, x, ',');
    std::getline(row, y, ',');
    if (std::stod(t) >= scenario.duration_s - 2.0) {
      xy_last_second.emplace_back(std::stod(x), std::stod(y));
    }
  }
  ASSERT_GT(xy_last_second.size(), 50u);
  EXPECT_LT(std::hypot(xy_last_second.back().first - xy_last_second.front().first,
                       xy_last_second.back().second - xy_last_second.front().second),
            0.10);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lipwalk::sim

namespace lipwalk::sim {
namespace {

// Issue acceptance, shortened: 0.3 rad/s at 0.3 m/s turns the heading by the integral of the
// command (within 10 %), without a fall.
TEST(WalkRunnerTest, TurnsAtTheCommandedYawRate) {
  WalkScenario scenario = Scenario(13.0, 0.3, 0.0);
  scenario.command.back().yaw_rate_radps = 0.3;
  const std::filesystem::path dir = TempDir("turn");
  RunOptions options;
  options.out_dir = dir.string();
  const WalkSummary summary = RunWalk(scenario, {}, options);
  ASSERT_FALSE(summary.fell) << "fell at " << summary.fall_time_s;
  // Unwrapped base yaw from the log, between the command's start and the end.
  std::ifstream log(dir / "log.csv");
  std::string line;
  std::getline(log, line);
  int yaw_column = 0;
  {
    std::stringstream header(line);
    for (std::string name; std::getline(header, name, ','); ++yaw_column) {
      if (name == "base_yaw") break;
    }
  }
  double unwrapped = 0.0;
  double previous = 0.0;
  double at_start = 0.0;
  bool started = false;
  while (std::getline(log, line)) {
    std::stringstream row(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    const double t = std::stod(cells[0]);
    const double yaw = std::stod(cells[yaw_column]);
    unwrapped += std::remainder(yaw - previous, 2.0 * M_PI);
    previous = yaw;
    if (!started && t >= 3.0) {
      at_start = unwrapped;
      started = true;
    }
  }
  const double commanded = 0.3 * (scenario.duration_s - 3.0);
  EXPECT_NEAR(unwrapped - at_start, commanded, 0.1 * commanded);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lipwalk::sim
