#pragma once
// The `world:` section of a walk configuration: what the simulated world has that the
// controller's model does not (the controller's model is always the unmodified scene). The
// defaults are the world as modelled (friction 1, flat ground, no payload, no actuation latency,
// no fault) seen through a Digit-like robot's sensors (noise, quantization, bias, drift, 1 ms
// latency). Keys are declared in Describe() (walk_config.cc).

#include <array>
#include <string>

#include "common/settings.h"

namespace lipwalk::config {

// The ground. flat: the scene as loaded. The others need models/scene_terrain.xml (a height field
// named "terrain", filled in code): flat for x < start_x_m, then
//   slope:       rises along +x by tan(slope_deg) (+ uphill, - downhill),
//   cross_slope: rises toward +y by tan(slope_deg) (height 0 at y = 0; at start_x_m the ground
//                steps from level to the slope's height, y tan(slope_deg)),
//   step:        one step of height_m (+ up, - down),
//   bumps:       square cells of cell_m, heights uniform in [0, height_m], seeded by sim.seed.
// A key the kind does not use is ignored (it keeps its value and round-trips, but has no effect).
enum class TerrainKind { kFlat, kSlope, kCrossSlope, kStep, kBumps };

inline const settings::Names<TerrainKind>& TerrainKindNames() {
  static const settings::Names<TerrainKind> names = {{"flat", TerrainKind::kFlat},
                                                     {"slope", TerrainKind::kSlope},
                                                     {"cross_slope", TerrainKind::kCrossSlope},
                                                     {"step", TerrainKind::kStep},
                                                     {"bumps", TerrainKind::kBumps}};
  return names;
}

struct Terrain {
  TerrainKind kind = TerrainKind::kFlat;
  double slope_deg = 0.0;  // slope, cross_slope
  double height_m = 0.02;  // step (signed), bumps (largest bump)
  double cell_m = 0.1;     // bumps
  double start_x_m = 1.0;  // where the flat start area ends

  template <class Fields>
  static void Describe(Fields& f);
};

// A payload rigidly fixed to the torso: its mass is added to the torso body, whose inertia is
// scaled with the mass (a payload spread like the torso), and the torso's centre of mass moves by
// com_offset_m (torso frame, +x forward) after the payload is added.
struct Payload {
  double mass_kg = 0.0;
  std::array<double, 3> com_offset_m{};

  bool any() const {
    return mass_kg != 0.0 || com_offset_m[0] != 0.0 || com_offset_m[1] != 0.0 ||
           com_offset_m[2] != 0.0;
  }
  template <class Fields>
  static void Describe(Fields& f);
};

// What the simulated robot's sensors report (the sensor models of src/sim/sensor_model.h), every
// random draw from a std::mt19937_64 seeded with sim.seed (same seed, same readings). The
// defaults are a Digit-like robot's sensors (docs/estimation.md): 18-bit absolute joint encoders,
// drive velocities differentiated from them, a tactical-grade MEMS IMU, 1 ms of latency.
enum class JointVelocitySource { kDifferentiated, kExact };

inline const settings::Names<JointVelocitySource>& JointVelocitySourceNames() {
  static const settings::Names<JointVelocitySource> names = {
      {"differentiated", JointVelocitySource::kDifferentiated},
      {"exact", JointVelocitySource::kExact}};
  return names;
}

// The stand-in for Agility's base estimate (used with `estimator: robot`): the true base
// velocity plus a constant bias (drawn once per axis, std velocity_bias_mps) and white noise;
// its position integrates the same error, so it drifts like an estimator's would.
struct RobotEstimateError {
  double velocity_noise_mps = 0.02;
  double velocity_bias_mps = 0.01;

  template <class Fields>
  static void Describe(Fields& f);
};

struct Sensors {
  double encoder_resolution_rad = 2.396844980841822e-05;  // 2 pi / 2^18; 0: not quantized
  double encoder_noise_rad = 0.0;                         // white, std, before quantization
  JointVelocitySource joint_velocity = JointVelocitySource::kDifferentiated;
  double joint_velocity_filter_s = 0.001;  // first-order low pass on the differences
  double joint_velocity_noise_radps = 0.0;
  double torque_noise_Nm = 0.5;       // on the drives' reported torque
  double imu_tilt_noise_rad = 0.001;  // roll / pitch of the IMU's orientation, white, std
  double imu_yaw_drift_radps = 5e-5;  // the IMU's heading drifts at this rate
  double gyro_noise_radps = 0.002;    // white, std, each axis
  double gyro_bias_walk_radps_per_sqrt_s = 2e-5;
  double accelerometer_noise_mps2 = 0.05;  // white, std, each axis
  double accelerometer_bias_mps2 = 0.05;   // constant per axis, drawn with this std
  int latency_ticks = 1;                   // every reading is this many control ticks old
  RobotEstimateError robot_estimate;

  // Exact, immediate readings (joint velocities from the simulator): what the tests of the
  // controller without sensors use.
  static Sensors Exact() {
    Sensors s;
    s.encoder_resolution_rad = 0.0;
    s.joint_velocity = JointVelocitySource::kExact;
    s.torque_noise_Nm = s.imu_tilt_noise_rad = s.imu_yaw_drift_radps = s.gyro_noise_radps = 0.0;
    s.gyro_bias_walk_radps_per_sqrt_s = s.accelerometer_noise_mps2 = 0.0;
    s.accelerometer_bias_mps2 = 0.0;
    s.latency_ticks = 0;
    s.robot_estimate.velocity_noise_mps = s.robot_estimate.velocity_bias_mps = 0.0;
    return s;
  }
  template <class Fields>
  static void Describe(Fields& f);
};

// Invalid measurements injected by the runner (a broken sensor or bus): from t_s on, for `ticks`
// control ticks, one measurement field per tick is NaN or +-Inf (cycling through the encoders,
// joint rates, IMU orientation, gyro and base estimate). ticks 0: none.
struct MeasurementFault {
  double t_s = 0.0;
  int ticks = 0;

  template <class Fields>
  static void Describe(Fields& f);
};

struct WorldConfig {
  double friction = 1.0;  // floor (and feet, terrain) sliding friction coefficient
  Terrain terrain;
  Payload payload;
  Sensors sensors;
  int actuation_delay_ticks = 0;  // torques reach the motors this many control ticks late
  MeasurementFault measurement_fault;

  template <class Fields>
  static void Describe(Fields& f);
};

std::string ToString(TerrainKind kind);

}  // namespace lipwalk::config
