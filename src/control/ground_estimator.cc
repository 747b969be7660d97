#include "control/ground_estimator.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace lipwalk::control {

GroundEstimator::GroundEstimator(const GroundSettings& settings) : settings_(settings) {
  settings_.footholds = std::clamp(settings_.footholds, 2, GroundSettings::kMaxFootholds);
}

Eigen::Vector2d GroundEstimator::FitSlope(const Eigen::Vector3d* points, int count,
                                          double min_spread_m, double max_slope_deg) {
  if (count < 2) return Eigen::Vector2d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < count; ++i) mean += points[i];
  mean /= count;
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();  // covariance of the horizontal positions
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();  // of position and height
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d d = points[i] - mean;
    spread += d.head<2>() * d.head<2>().transpose();
    moment += d.head<2>() * d.z();
  }
  spread /= count;
  moment /= count;
  // In the eigenbasis of the spread the least-squares normal equations decouple: each direction
  // spanned well enough gets its own slope, the others none (no guess from too little lever).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(spread);
  Eigen::Vector2d slope = Eigen::Vector2d::Zero();
  for (int k = 0; k < 2; ++k) {
    const double variance = eigen.eigenvalues()(k);
    if (!(variance >= min_spread_m * min_spread_m)) continue;
    const Eigen::Vector2d direction = eigen.eigenvectors().col(k);
    slope += direction * (direction.dot(moment) / variance);
  }
  const double max_gradient = std::tan(max_slope_deg * M_PI / 180.0);
  const double norm = slope.norm();
  if (norm > max_gradient) slope *= max_gradient / norm;
  return slope;
}

void GroundEstimator::AddFoothold(const Eigen::Vector3d& sole_W) {
  footholds_[static_cast<std::size_t>(next_)] = sole_W;
  next_ = (next_ + 1) % settings_.footholds;
  count_ = std::min(count_ + 1, settings_.footholds);
  if (settings_.adapt) {
    slope_ = FitSlope(footholds_.data(), count_, settings_.min_spread_m, settings_.max_slope_deg);
  }
}

void GroundEstimator::Reset(const Eigen::Vector3d& left_sole_W, const Eigen::Vector3d& right_sole_W,
                            const Eigen::Vector3d& stance_W) {
  count_ = 0;
  next_ = 0;
  slope_.setZero();
  AddFoothold(left_sole_W);
  AddFoothold(right_sole_W);
  stance_W_ = stance_W;
  height_offset_m_ = 0.0;
}

void GroundEstimator::MoveStance(const Eigen::Vector3d& stance_W, const Eigen::Vector2d& com_xy_W,
                                 bool refit) {
  const double before_m = ReferenceHeightAt(stance_W_, com_xy_W);
  if (refit) AddFoothold(stance_W);
  stance_W_ = stance_W;
  height_offset_m_ = settings_.adapt ? before_m - PlaneHeightAt(stance_W, com_xy_W) : 0.0;
}

void GroundEstimator::OnTouchdown(const Eigen::Vector3d& stance_W,
                                  const Eigen::Vector2d& com_xy_W) {
  MoveStance(stance_W, com_xy_W, false);
}

void GroundEstimator::OnSettled(const Eigen::Vector3d& stance_W, const Eigen::Vector2d& com_xy_W) {
  MoveStance(stance_W, com_xy_W, true);
}

void GroundEstimator::Update(double dt_s) {
  if (!(settings_.height_filter_s > 0.0)) {
    height_offset_m_ = 0.0;
    return;
  }
  height_offset_m_ *= std::exp(-dt_s / settings_.height_filter_s);
}

double GroundEstimator::PlaneHeightAt(const Eigen::Vector3d& stance_W,
                                      const Eigen::Vector2d& xy_W) const {
  return stance_W.z() + slope_.dot(xy_W - stance_W.head<2>());
}

}  // namespace lipwalk::control
