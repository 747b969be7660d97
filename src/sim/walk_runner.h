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
#include "robot/robot_model.h"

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

// What the simulated world has that the controller's model does not (the controller's model is
// always the unmodified scene). All zero: the world is the model.
struct WorldMismatch {
  // A payload rigidly fixed to the torso: its mass is added to the torso body, whose inertia is
  // scaled with the mass (a payload spread like the torso), and the torso's centre of mass moves
  // by `torso_com_offset_m` (torso frame, +x forward) after the payload is added.
  double torso_payload_kg = 0.0;
  Eigen::Vector3d torso_com_offset_m = Eigen::Vector3d::Zero();
};

// Gaussian white noise on what the controller measures, drawn every tick from a
// std::mt19937_64 seeded with WalkScenario::seed (same seed, same noise). Standard deviations.
struct SensorNoise {
  double encoder_rad = 0.0;             // joint positions
  double encoder_velocity_radps = 0.0;  // joint velocities
  double imu_tilt_rad = 0.0;            // roll and pitch of the IMU orientation (a small rotation)
  double gyro_radps = 0.0;              // IMU angular rate, each axis
  bool any() const {
    return encoder_rad > 0.0 || encoder_velocity_radps > 0.0 || imu_tilt_rad > 0.0 ||
           gyro_radps > 0.0;
  }
};

// The ground. kFlat: the scene as loaded. The others need models/scene_terrain.xml (a height
// field named "terrain", filled in code): flat for x < start_x_m, then a slope (uphill > 0)
// or seeded random bumps (square cells of bump_cell_m, heights uniform in [0, bump_height_m]).
enum class TerrainKind { kFlat, kSlope, kRough };
struct Terrain {
  TerrainKind kind = TerrainKind::kFlat;
  double slope_deg = 0.0;       // kSlope: + uphill along +x, - downhill
  double bump_height_m = 0.02;  // kRough
  double bump_cell_m = 0.1;     // kRough
  double start_x_m = 1.0;       // where the flat start area ends
};

// Invalid measurements injected by the runner (a broken sensor or bus): from t_s on, for `ticks`
// control ticks, one measurement field per tick is NaN or +-Inf (cycling through the encoders,
// joint rates, IMU orientation, gyro and base estimate). ticks 0: none.
struct MeasurementFault {
  double t_s = 0.0;
  int ticks = 0;
};

struct WalkScenario {
  double duration_s = 60.0;
  std::uint64_t seed = 1;            // the simulation's own draws (sensor noise, rough terrain)
  std::uint64_t regulator_seed = 7;  // the regulators' fixed input weights
  std::string model_path;  // empty: the shipped scene
  double log_rate_hz = 100.0;
  double friction = 1.0;
  double stop_at_end_s = 0.0;  // the last seconds: stop walking, step in place (0: walk on)
  std::vector<CommandSegment> command{CommandSegment{}};  // sorted by t_s
  std::vector<Disturbance> disturbances;
  WorldMismatch mismatch;
  SensorNoise noise;
  int actuation_delay_ticks = 0;  // torques reach the motors this many 1 ms ticks late
  Terrain terrain;
  MeasurementFault fault;
};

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
  // Control ticks whose controller Step() took longer than the 1 ms period (wall clock,
  // std::chrono::steady_clock). In simulation the physics waits, so an overrun changes nothing
  // but is counted; on hardware the motors would keep the previous torques for that tick.
  int tick_overruns = 0;
  double max_tick_s = 0.0;
  // The controller went to damping mode for a fault (kMaxConsecutiveInvalidMeasurements invalid
  // measurements in a row), not a fall; the run stops 0.5 s later like after a fall.
  bool fault_stop = false;
  double fault_time_s = -1.0;
  control::ControllerTelemetry counters;  // the safety counters at the end
};

struct RunOptions {
  std::string out_dir;  // empty: no files (tests)
  bool progress = false;
  // Called after every control tick (1 kHz) with the simulated state and the controller's
  // telemetry, e.g. to render a video. Empty: not called (no cost).
  std::function<void(const mjData&, const control::ControllerTelemetry&)> on_tick;
};

// Applies scenario.mismatch and scenario.terrain (with scenario.seed for rough ground) and the
// friction to a loaded world model. Throws InputError if the terrain needs a height field the
// model lacks. RunWalk calls it on the world model only.
void ApplyWorld(const WalkScenario& scenario, robot::RobotModel* world);

// The fall criterion of the runner: torso below 0.55 m or tilted more than 50 deg.
bool TorsoFallen(const mjData& d);

WalkSummary RunWalk(const WalkScenario& scenario, const control::WalkingSettings& settings,
                    const RunOptions& options);

// The summary as written to summary.json.
std::string SummaryJson(const WalkSummary& summary);

}  // namespace lipwalk::sim
