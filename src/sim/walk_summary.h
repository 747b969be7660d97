#pragma once
// What a walk did: the judge's verdict (falls, fault stop, drift, per-segment mean velocities),
// the loop's timing and the controller's safety counters, and its summary.json form.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "control/walking_controller.h"
#include "sim/estimation_score.h"

namespace lipwalk::sim {

struct SegmentResult {
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  double cmd_vx_mps = 0.0;
  double cmd_vy_mps = 0.0;
  double cmd_yaw_rate_radps = 0.0;
  // Mean base velocity over the window [window_start_s, t_end_s]: the segment's last 10 s, or its
  // second half if it is shorter. Measured as displacement over time, in the heading frame (the
  // base's displacement every 10 ms rotated by the controller's heading then; with no turning
  // that is the world frame), and the mean yaw rate of the base (its unwrapped yaw's change).
  double window_start_s = 0.0;
  double mean_vx_mps = 0.0;
  double mean_vy_mps = 0.0;
  double mean_yaw_rate_radps = 0.0;
  double error_vx_mps = 0.0;
  double error_vy_mps = 0.0;
  double error_yaw_rate_radps = 0.0;
  bool complete = false;  // false when the run ended (fell) before the window did
};

struct WalkSummary {
  bool fell = false;
  bool stopped = false;       // a requested stop ended in stepping in place at zero command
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
  double controller_share = 0.0;          // wall time in the controller's Step() / wall time
  double physics_share = 0.0;             // wall time in the physics (MuJoCo's steps) / wall time
  double max_loop_closure_error_m = 0.0;  // simulated robot's largest rod-closure error (Digit v3)
  // Control ticks whose controller Step() took longer than the control period (wall clock,
  // std::chrono::steady_clock). In simulation the physics waits, so an overrun changes nothing
  // but is counted; on hardware the motors would keep the previous torques for that tick.
  int tick_overruns = 0;
  double max_tick_s = 0.0;
  // The controller went to damping mode for a fault (kMaxConsecutiveInvalidMeasurements invalid
  // measurements in a row), not a fall; the run stops 0.5 s later like after a fall.
  bool fault_stop = false;
  double fault_time_s = -1.0;
  control::ControllerTelemetry counters;  // the safety counters at the end
  std::string estimator;                  // what the controller walked on (truth, onboard, robot)
  EstimationResult estimation;            // the onboard estimator against the truth
};

// The summary as written to summary.json.
std::string SummaryJson(const WalkSummary& summary);

}  // namespace lipwalk::sim
