#pragma once
// The base's linear velocity as a linear Kalman filter on x = (v_W, b_B): the accelerometer's
// specific force f_B drives the prediction, v' = R (f_B - b_B) + g (b_B: its bias, body frame,
// a random walk), and a stance foot's kinematics measures v_W directly (the foot at rest: v_W =
// -(velocity of the foot relative to the base)). With R known from the IMU this is linear and
// time-varying; the bias is observable because R turns with the torso. Fixed-size: no heap.
//
// The odometry can be older than the accelerometer (differentiated, low-passed joint rates lag
// by about half a sample plus the filter's time constant): its innovation is then taken against
// the velocity the filter had that long ago, kept in a short history, and the correction applied
// now. Comparing it with the current velocity instead biases the estimate where the base
// accelerates, phase-locked to the gait.

#include <Eigen/Core>
#include <array>
#include <limits>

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
  // A velocity measurement (leg odometry), noise std sigma_mps per axis, describing the base
  // delay_s before the last prediction (0: now; at most kHistoryTicks predictions back).
  // Returns false (and changes nothing) when the measurement fails the gate: its squared
  // Mahalanobis distance above gate_chi2 (a slipping or not really loaded foot).
  bool Correct(const Eigen::Vector3d& velocity_W, double sigma_mps, double delay_s = 0.0,
               double gate_chi2 = std::numeric_limits<double>::infinity());
  // The filter's velocity delay_s before the last prediction, linear between predictions
  // (clamped to the oldest one kept).
  Eigen::Vector3d VelocityAgo(double delay_s) const;

  static constexpr int kHistoryTicks = 16;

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
  // Ring of (time, velocity) after each prediction; newest at history_head_.
  std::array<Eigen::Vector3d, kHistoryTicks> history_velocity_W_{};
  std::array<double, kHistoryTicks> history_time_s_{};
  int history_head_ = 0;
  int history_size_ = 0;
  double time_s_ = 0.0;

  void Record();
};

}  // namespace lipwalk::estimation
