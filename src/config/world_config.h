#pragma once
// The `world:` section of a walk configuration: what the simulated world has that the
// controller's model does not (the controller's model is always the unmodified scene). The
// defaults are the world as modelled: friction 1, flat ground, no payload, exact sensors, no
// latency, no fault. Keys are declared in Describe() (walk_config.cc).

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

// Gaussian white noise on what the controller measures, drawn every tick from a std::mt19937_64
// seeded with sim.seed (same seed, same noise). Standard deviations.
struct SensorNoise {
  double encoder_rad = 0.0;             // joint positions
  double encoder_velocity_radps = 0.0;  // joint velocities
  double imu_tilt_rad = 0.0;            // roll and pitch of the IMU orientation (a small rotation)
  double gyro_radps = 0.0;              // IMU angular rate, each axis

  bool any() const {
    return encoder_rad > 0.0 || encoder_velocity_radps > 0.0 || imu_tilt_rad > 0.0 ||
           gyro_radps > 0.0;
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
  SensorNoise sensor_noise;
  int actuation_delay_ticks = 0;  // torques reach the motors this many control ticks late
  MeasurementFault measurement_fault;

  template <class Fields>
  static void Describe(Fields& f);
};

std::string ToString(TerrainKind kind);

}  // namespace lipwalk::config
