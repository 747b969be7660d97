#include "sim/sensor_model.h"

#include <Eigen/Geometry>
#include <cmath>

#include "common/error.h"

namespace lipwalk::sim {

SensorModel::SensorModel(const config::Sensors& sensors, double control_dt_s, std::uint64_t seed)
    : sensors_(sensors), dt_s_(control_dt_s), rng_(seed) {
  if (sensors.latency_ticks < 0) {
    throw InputError("world.sensors.latency_ticks: " + std::to_string(sensors.latency_ticks) +
                     " < 0");
  }
  // The constant biases are drawn first, once.
  for (int i = 0; i < 3; ++i) accelerometer_bias_mps2_(i) = Normal(sensors.accelerometer_bias_mps2);
  for (int i = 0; i < 3; ++i) {
    robot_velocity_bias_mps_(i) = Normal(sensors.robot_estimate.velocity_bias_mps);
  }
  delay_line_.resize(static_cast<std::size_t>(sensors.latency_ticks) + 1);
}

void SensorModel::Corrupt(const control::Measurement& exact, control::Measurement* out) {
  const config::Sensors& s = sensors_;
  *out = exact;
  for (int a = 0; a < control::kActuatorCount; ++a) {
    double q = exact.joint_position_rad(a) + Normal(s.encoder_noise_rad);
    if (s.encoder_resolution_rad > 0.0) {
      q = s.encoder_resolution_rad * std::round(q / s.encoder_resolution_rad);
    }
    out->joint_position_rad(a) = q;
  }
  if (s.joint_velocity == config::JointVelocitySource::kDifferentiated) {
    if (first_) previous_position_rad_ = out->joint_position_rad;
    const double alpha = dt_s_ / (dt_s_ + s.joint_velocity_filter_s);
    velocity_filtered_radps_ +=
        alpha *
        ((out->joint_position_rad - previous_position_rad_) / dt_s_ - velocity_filtered_radps_);
    previous_position_rad_ = out->joint_position_rad;
    out->joint_velocity_radps = velocity_filtered_radps_;
  }
  for (int a = 0; a < control::kActuatorCount; ++a) {
    out->joint_velocity_radps(a) += Normal(s.joint_velocity_noise_radps);
    out->joint_torque_Nm(a) += Normal(s.torque_noise_Nm);
  }

  // The IMU's orientation: heading drift about the world's vertical, tilt noise about a
  // horizontal axis.
  if (!first_) yaw_error_rad_ += s.imu_yaw_drift_radps * dt_s_;
  const Eigen::Vector3d tilt(Normal(s.imu_tilt_noise_rad), Normal(s.imu_tilt_noise_rad), 0.0);
  Eigen::Quaterniond error(Eigen::AngleAxisd(yaw_error_rad_, Eigen::Vector3d::UnitZ()));
  if (tilt.norm() > 0.0) {
    error = Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.normalized())) * error;
  }
  out->imu_orientation_W = error * exact.imu_orientation_W;
  const double walk = s.gyro_bias_walk_radps_per_sqrt_s * std::sqrt(dt_s_);
  for (int i = 0; i < 3; ++i) {
    if (!first_) gyro_bias_radps_(i) += Normal(walk);
    out->imu_angular_velocity_B(i) += gyro_bias_radps_(i) + Normal(s.gyro_noise_radps);
  }
  for (int i = 0; i < 3; ++i) {
    out->imu_linear_acceleration_B(i) +=
        accelerometer_bias_mps2_(i) + Normal(s.accelerometer_noise_mps2);
  }

  // The robot's base estimate: an error velocity, integrated into its position.
  Eigen::Vector3d velocity_error_mps = robot_velocity_bias_mps_;
  for (int i = 0; i < 3; ++i) velocity_error_mps(i) += Normal(s.robot_estimate.velocity_noise_mps);
  if (!first_) robot_position_error_m_ += velocity_error_mps * dt_s_;
  out->base_linear_velocity_W = exact.base_linear_velocity_W + velocity_error_mps;
  out->base_position_W = exact.base_position_W + robot_position_error_m_;
  out->base_estimate_valid = exact.base_estimate_valid;
}

const control::Measurement& SensorModel::Sample(const control::Measurement& exact) {
  // The slot written now is read latency_ticks samples later (the oldest slot of the ring).
  control::Measurement& slot = delay_line_[head_];
  Corrupt(exact, &slot);
  if (first_) {
    // Before the first reading has aged, the robot reports it as if it had been there before,
    // one tick apart: the clock the controller sees still advances every tick.
    const std::size_t n = delay_line_.size();
    for (std::size_t j = 1; j < n; ++j) {
      control::Measurement& m = delay_line_[(head_ + j) % n];
      m = slot;
      m.time_s = slot.time_s - static_cast<double>(n - j) * dt_s_;
    }
    first_ = false;
  }
  head_ = (head_ + 1) % delay_line_.size();
  return delay_line_[head_];
}

}  // namespace lipwalk::sim
