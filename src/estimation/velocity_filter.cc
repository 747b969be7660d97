#include "estimation/velocity_filter.h"

#include <Eigen/Cholesky>
#include <algorithm>

namespace lipwalk::estimation {

VelocityFilter::VelocityFilter(const EstimatorSettings& settings, const Eigen::Vector3d& gravity_W)
    : settings_(settings), gravity_W_(gravity_W) {
  Reset(Eigen::Vector3d::Zero());
}

void VelocityFilter::Reset(const Eigen::Vector3d& velocity_W) {
  x_.setZero();
  x_.head<3>() = velocity_W;
  P_.setZero();
  P_.topLeftCorner<3, 3>().diagonal().setConstant(1e-4);
  const double b = settings_.accelerometer_bias_initial_mps2;
  P_.bottomRightCorner<3, 3>().diagonal().setConstant(b * b);
  time_s_ = 0.0;
  history_size_ = 0;
  history_head_ = 0;
  Record();
}

void VelocityFilter::Record() {
  history_head_ = (history_head_ + 1) % kHistoryTicks;
  history_velocity_W_[history_head_] = x_.head<3>();
  history_time_s_[history_head_] = time_s_;
  history_size_ = std::min(history_size_ + 1, kHistoryTicks);
}

Eigen::Vector3d VelocityFilter::VelocityAgo(double delay_s) const {
  const double t = time_s_ - delay_s;
  int newer = history_head_;
  for (int k = 1; k < history_size_; ++k) {
    const int older = (history_head_ - k + kHistoryTicks) % kHistoryTicks;
    if (history_time_s_[older] <= t) {
      const double span = history_time_s_[newer] - history_time_s_[older];
      const double w = span > 0.0 ? (t - history_time_s_[older]) / span : 1.0;
      return (1.0 - w) * history_velocity_W_[older] + w * history_velocity_W_[newer];
    }
    newer = older;
  }
  return history_velocity_W_[newer];  // the oldest kept (or the only one)
}

void VelocityFilter::Predict(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& specific_force_B,
                             double dt_s) {
  x_.head<3>() += AccelerationW(R_WB, specific_force_B) * dt_s;
  Covariance F = Covariance::Identity();
  F.topRightCorner<3, 3>() = -R_WB * dt_s;
  P_ = F * P_ * F.transpose();
  const double qa = settings_.accelerometer_noise_mps2_per_sqrt_hz;
  const double qb = settings_.accelerometer_bias_walk_mps2_per_sqrt_s;
  P_.topLeftCorner<3, 3>().diagonal().array() += qa * qa * dt_s;
  P_.bottomRightCorner<3, 3>().diagonal().array() += qb * qb * dt_s;
  time_s_ += dt_s;
  Record();
}

bool VelocityFilter::Correct(const Eigen::Vector3d& velocity_W, double sigma_mps, double delay_s,
                             double gate_chi2) {
  // H = [I 0]: the innovation covariance is P's velocity block plus the measurement noise.
  Eigen::Matrix3d S = P_.topLeftCorner<3, 3>();
  S.diagonal().array() += sigma_mps * sigma_mps;
  const Eigen::Matrix<double, 6, 3> PHt = P_.leftCols<3>();
  // The innovation against the velocity of the measurement's time; the correction is applied to
  // the present state (the prediction since then is linear and near identity in v).
  const Eigen::Vector3d innovation =
      velocity_W - (delay_s > 0.0 ? VelocityAgo(delay_s) : Eigen::Vector3d(x_.head<3>()));
  const Eigen::LDLT<Eigen::Matrix3d> S_ldlt(S);
  if (innovation.dot(S_ldlt.solve(innovation)) > gate_chi2) return false;
  const Eigen::Matrix<double, 6, 3> K = S_ldlt.solve(PHt.transpose()).transpose();
  const State correction = K * innovation;
  x_ += correction;
  // The kept velocities take the same correction: the next delayed innovation must not see this
  // one's error again.
  for (int k = 0; k < history_size_; ++k) {
    history_velocity_W_[(history_head_ - k + kHistoryTicks) % kHistoryTicks] +=
        correction.head<3>();
  }
  // Joseph form keeps P symmetric and positive.
  Covariance IKH = Covariance::Identity();
  IKH.leftCols<3>() -= K;
  P_ = IKH * P_ * IKH.transpose();
  P_ += sigma_mps * sigma_mps * K * K.transpose();
  return true;
}

}  // namespace lipwalk::estimation
