#pragma once
// What one walk is asked to do: the world, the command schedule, the pushes, the sensor
// imperfections and faults. Plain data; the walk session (walk_session.h) runs it.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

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
  int actuation_delay_ticks = 0;  // torques reach the motors this many control ticks late
  Terrain terrain;
  MeasurementFault fault;
};

}  // namespace lipwalk::sim
