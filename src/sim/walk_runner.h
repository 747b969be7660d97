#pragma once
// Runs one walking scenario in closed loop (MuJoCo robot + walking controller): the command
// schedule, the pushes, fall detection and the fail-safe, the 100 Hz log and the summary.
// Outputs are written under temporary names and renamed at the end, so an interrupted run never
// leaves a log that looks complete.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "control/walking_controller.h"

namespace lipwalk::sim {

struct CommandSegment {
  double t_s = 0.0;
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double yaw_rate_radps = 0.0;
};

struct Disturbance {
  double t_s = 0.0;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  double duration_s = 0.1;
};

struct WalkScenario {
  double duration_s = 60.0;
  std::uint64_t seed = 1;            // the simulation's own draws (none yet: noise comes later)
  std::uint64_t regulator_seed = 7;  // the regulators' fixed input weights
  std::string model_path;  // empty: the shipped scene
  double log_rate_hz = 100.0;
  double friction = 1.0;
  double stop_at_end_s = 0.0;  // the last seconds: stop walking, step in place (0: walk on)
  std::vector<CommandSegment> command{CommandSegment{}};  // sorted by t_s
  std::vector<Disturbance> disturbances;
};

struct SegmentResult {
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  double cmd_vx_mps = 0.0;
  double cmd_vy_mps = 0.0;
  // Mean base velocity over the window [window_start_s, t_end_s]: the segment's last 10 s, or its
  // second half if it is shorter. Measured as displacement over time.
  double window_start_s = 0.0;
  double mean_vx_mps = 0.0;
  double mean_vy_mps = 0.0;
  double error_vx_mps = 0.0;
  double error_vy_mps = 0.0;
  bool complete = false;  // false when the run ended (fell) before the window did
};

struct WalkSummary {
  bool fell = false;
  bool stopped = false;  // a requested stop ended in stepping in place at zero command
  double fall_time_s = -1.0;  // < 0: no fall
  double duration_s = 0.0;    // simulated time actually run
  int steps = 0;
  std::vector<SegmentResult> segments;
  Eigen::Vector2d start_xy_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d end_xy_m = Eigen::Vector2d::Zero();
  double max_horizontal_drift_m = 0.0;  // largest distance from the start position
  double mean_lateral_error = 0.0;      // mean ||e|| of the frontal plane over steps after 10 s
  double wall_time_s = 0.0;
  double realtime_factor = 0.0;
  double controller_share = 0.0;
  control::ControllerTelemetry counters;  // the safety counters at the end
};

struct RunOptions {
  std::string out_dir;  // empty: no files (tests)
  bool progress = false;
  // Called after every control tick (1 kHz) with the simulated state and the controller's
  // telemetry, e.g. to render a video. Empty: not called (no cost).
  std::function<void(const mjData&, const control::ControllerTelemetry&)> on_tick;
};

// The fall criterion of the runner: torso below 0.55 m or tilted more than 50 deg.
bool TorsoFallen(const mjData& d);

WalkSummary RunWalk(const WalkScenario& scenario, const control::WalkingSettings& settings,
                    const RunOptions& options);

// The summary as written to summary.json.
std::string SummaryJson(const WalkSummary& summary);

}  // namespace lipwalk::sim
