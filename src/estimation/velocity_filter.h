#pragma once
// The base's linear velocity as a linear Kalman filter on x = (v_W, b_B): the accelerometer's
// specific force f_B drives the prediction, v' = R (f_B - b_B) + g (b_B: its bias, body frame,
// a random walk), and a stance foot's kinematics measures v_W directly (the foot at rest: v_W =
// -(velocity of the foot relative to the base)). With R known from the IMU this is linear and
// time-varying; the bias is observable because R turns with the torso. Fixed-size: no heap.

#include <Eigen/Core>

#include "estimation/estimator_settings.h"

namespace lipwalk::estimation {

class VelocityFilter {
 public:
  using State = Eigen::Matrix<double, 6, 1>;
  using Covariance = Eigen::Matrix<double, 6, 6>;

  VelocityFilter(const EstimatorSettings& settings, const Eigen::Vector3d& gravity_W);

  void Reset(const Eigen::Vector3d& velocity_W);
  // One prediction over dt_s with the specific force measured in the body frame.
  void Predict(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& specific_force_B, double dt_s);
  // A velocity measurement (leg odometry), noise std sigma_mps per axis.
  void Correct(const Eigen::Vector3d& velocity_W, double sigma_mps);

  Eigen::Vector3d velocity_W() const { return x_.head<3>(); }
  Eigen::Vector3d accelerometer_bias_B() const { return x_.tail<3>(); }
  // The base's acceleration in W from a specific force, with the bias estimate removed.
  Eigen::Vector3d AccelerationW(const Eigen::Matrix3d& R_WB,
                                const Eigen::Vector3d& specific_force_B) const {
    return R_WB * (specific_force_B - x_.tail<3>()) + gravity_W_;
  }
  const Covariance& covariance() const { return P_; }

 private:
  EstimatorSettings settings_;
  Eigen::Vector3d gravity_W_;
  State x_ = State::Zero();
  Covariance P_ = Covariance::Identity();
};

}  // namespace lipwalk::estimation
