#pragma once
// The simulated robot's sensors: from the simulator's exact readings at a tick to what the robot
// reports (world.sensors, config::Sensors). Per tick, in this order:
//   encoders      q + noise, quantized to encoder_resolution_rad
//   joint rates   (q_k - q_k-1) / dt of the quantized positions, first-order low pass
//                 (or the simulator's exact rates), + noise
//   torques       + noise
//   IMU           orientation: a tilt noise rotation and a heading that drifts at a fixed rate;
//                 gyro + a random-walk bias + noise; accelerometer + a constant bias + noise
//   base estimate the robot's own (Agility's stand-in): truth + a constant velocity bias + noise,
//                 its position integrating the same error
//   latency       the controller gets the reading of latency_ticks ticks ago (time stamps too)
// Every draw comes from one std::mt19937_64 seeded at construction. Buffers are allocated at
// construction: Sample() does not allocate.

#include <cstdint>
#include <random>
#include <vector>

#include "config/world_config.h"
#include "control/robot_io.h"

namespace lipwalk::sim {

class SensorModel {
 public:
  SensorModel(const config::Sensors& sensors, double control_dt_s, std::uint64_t seed);

  // `exact`: the simulator's readings now (joint rates exact, base estimate = true base state).
  const control::Measurement& Sample(const control::Measurement& exact);

  const config::Sensors& settings() const { return sensors_; }

 private:
  double Normal(double std) { return std > 0.0 ? std * normal_(rng_) : 0.0; }
  void Corrupt(const control::Measurement& exact, control::Measurement* out);

  config::Sensors sensors_;
  double dt_s_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  bool first_ = true;
  control::JointVector previous_position_rad_ = control::JointVector::Zero();
  control::JointVector velocity_filtered_radps_ = control::JointVector::Zero();
  Eigen::Vector3d gyro_bias_radps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accelerometer_bias_mps2_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d robot_velocity_bias_mps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d robot_position_error_m_ = Eigen::Vector3d::Zero();
  double yaw_error_rad_ = 0.0;
  std::vector<control::Measurement> delay_line_;  // latency_ticks + 1 readings, a ring
  std::size_t head_ = 0;
};

}  // namespace lipwalk::sim
