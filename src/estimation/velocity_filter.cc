#include "estimation/velocity_filter.h"

#include <Eigen/Cholesky>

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
}

void VelocityFilter::Correct(const Eigen::Vector3d& velocity_W, double sigma_mps) {
  // H = [I 0]: the innovation covariance is P's velocity block plus the measurement noise.
  Eigen::Matrix3d S = P_.topLeftCorner<3, 3>();
  S.diagonal().array() += sigma_mps * sigma_mps;
  const Eigen::Matrix<double, 6, 3> PHt = P_.leftCols<3>();
  const Eigen::Matrix<double, 6, 3> K = S.ldlt().solve(PHt.transpose()).transpose();
  x_ += K * (velocity_W - x_.head<3>());
  // Joseph form keeps P symmetric and positive.
  Covariance IKH = Covariance::Identity();
  IKH.leftCols<3>() -= K;
  P_ = IKH * P_ * IKH.transpose();
  P_ += sigma_mps * sigma_mps * K * K.transpose();
}

}  // namespace lipwalk::estimation
