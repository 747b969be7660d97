#pragma once
// The onboard state estimator's settings (YAML section `estimation:`) and which estimate the
// controller walks on (top-level key `estimator:`). The why of each default is in
// docs/estimation.md.

#include "common/settings.h"

namespace lipwalk::estimation {

using settings::Closed;

// truth: the simulator's state and contacts (an oracle, simulation only, for comparison);
// onboard: this folder's estimator (contact from leg load, IMU orientation, Kalman-filtered leg
// odometry and accelerometer); robot: the robot's own base estimate (Agility's, in the
// measurement) for position and velocity, the onboard contact and the IMU orientation.
enum class EstimatorKind { kTruth, kOnboard, kRobot };

inline const settings::Names<EstimatorKind>& EstimatorKindNames() {
  static const settings::Names<EstimatorKind> names = {{"truth", EstimatorKind::kTruth},
                                                       {"onboard", EstimatorKind::kOnboard},
                                                       {"robot", EstimatorKind::kRobot}};
  return names;
}

struct EstimatorSettings {
  // Contact from the leg's load (vertical ground force from the leg's joint torques), as a
  // fraction of the robot's weight, with hysteresis: on above `on`, off below `off`.
  double contact_on_load_fraction = 0.4;
  double contact_off_load_fraction = 0.2;
  // Low pass on the differentiated joint rates that give the joints' accelerations.
  double joint_acceleration_filter_s = 0.005;
  // Velocity Kalman filter: the accelerometer drives the prediction (white noise density and
  // bias random walk), the stance legs' kinematics measure the velocity.
  double accelerometer_noise_mps2_per_sqrt_hz = 0.02;
  double accelerometer_bias_walk_mps2_per_sqrt_s = 0.002;
  double accelerometer_bias_initial_mps2 = 0.2;  // prior std of each axis's bias
  // Per foot, the noise grows with the foot's tilting rate: a foot rolling onto its edge moves
  // its sole centre at that rate times half the foot's length.
  double leg_odometry_noise_mps = 0.05;
  double foot_half_length_m = 0.1;
  // The noise of the joint rates the estimator is given (std per joint, white): through the
  // leg's Jacobian it adds to each foot's odometry noise. Encoders differentiated at 1 kHz make
  // it large (1e-3 rad of encoder noise: 0.58 rad/s); 0 takes the rates as exact.
  double joint_rate_noise_radps = 0.0;
  // A foot's odometry is used once it has been in contact this long (the impact passes).
  double odometry_settle_s = 0.01;
  // How much older the odometry is than the accelerometer: joint rates differentiated from
  // encoders lag half a sample (0.5 ms at 1 kHz) plus their low pass (1 ms in the default
  // sensor model, world.sensors.joint_velocity_filter_s). 0 for rates read from the drives.
  double odometry_delay_s = 0.0015;
  // A foot's odometry is dropped when its squared Mahalanobis distance from the prediction is
  // above this (chi-square, 3 degrees of freedom; 16.3 is its 99.9 % point): a slipping foot,
  // or one the load estimate calls loaded while it is not.
  double odometry_gate_chi2 = 16.3;

  template <class Fields>
  static void Describe(Fields& f) {
    using S = EstimatorSettings;
    f.Number("contact_on_load_fraction", &S::contact_on_load_fraction, Closed(0.01, 1.0),
             "contact starts above this vertical leg load, x weight");
    f.Number("contact_off_load_fraction", &S::contact_off_load_fraction, Closed(0.0, 1.0),
             "contact ends below this vertical leg load, x weight");
    f.Number("joint_acceleration_filter_s", &S::joint_acceleration_filter_s, Closed(0.0, 0.1),
             "low pass on the differentiated joint rates (contact estimate)");
    f.Number("accelerometer_noise_mps2_per_sqrt_hz", &S::accelerometer_noise_mps2_per_sqrt_hz,
             Closed(1e-5, 10.0), "filter's process noise: accelerometer white noise density");
    f.Number("accelerometer_bias_walk_mps2_per_sqrt_s", &S::accelerometer_bias_walk_mps2_per_sqrt_s,
             Closed(0.0, 1.0), "filter's accelerometer bias random walk");
    f.Number("accelerometer_bias_initial_mps2", &S::accelerometer_bias_initial_mps2,
             Closed(0.0, 10.0), "filter's prior std of the accelerometer bias");
    f.Number("leg_odometry_noise_mps", &S::leg_odometry_noise_mps, Closed(1e-4, 10.0),
             "filter's leg odometry velocity noise, std");
    f.Number("foot_half_length_m", &S::foot_half_length_m, Closed(0.0, 0.5),
             "odometry noise += the foot's tilting rate x this");
    f.Number("joint_rate_noise_radps", &S::joint_rate_noise_radps, Closed(0.0, 10.0),
             "noise of the joint rates, std: odometry noise += it through the leg's Jacobian");
    f.Number("odometry_settle_s", &S::odometry_settle_s, Closed(0.0, 0.2),
             "a foot's odometry is used this long after its touchdown");
    f.Number("odometry_delay_s", &S::odometry_delay_s, Closed(0.0, 0.01),
             "how much older the joint rates (odometry) are than the accelerometer");
    f.Number("odometry_gate_chi2", &S::odometry_gate_chi2, Closed(0.1, 1e9),
             "a foot's odometry is dropped above this squared Mahalanobis distance");
    f.Invariant(
        "contact_off_load_fraction",
        [](const S& s) { return s.contact_off_load_fraction <= s.contact_on_load_fraction; },
        "contact_off_load_fraction must not exceed contact_on_load_fraction");
  }
};

}  // namespace lipwalk::estimation
