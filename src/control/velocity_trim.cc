#include "control/velocity_trim.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace lipwalk::control {

void VelocityTrim::Accumulate(const WalkCommand& applied, double heading_rad, double dt_s) {
  commanded_W_ +=
      Eigen::Rotation2Dd(heading_rad) * Eigen::Vector2d(applied.vx_mps, applied.vy_mps) * dt_s;
  time_s_ += dt_s;
  step_.Add(applied);
}

void VelocityTrim::CommandRange::Add(const WalkCommand& applied) {
  max_yaw_rate_radps = std::max(max_yaw_rate_radps, std::abs(applied.yaw_rate_radps));
  const Eigen::Vector2d command_H(applied.vx_mps, applied.vy_mps);
  min_H_mps = min_H_mps.cwiseMin(command_H);
  max_H_mps = max_H_mps.cwiseMax(command_H);
}

VelocityTrim::CommandRange VelocityTrim::CommandRange::Merged(const CommandRange& other) const {
  return {std::max(max_yaw_rate_radps, other.max_yaw_rate_radps),
          min_H_mps.cwiseMin(other.min_H_mps), max_H_mps.cwiseMax(other.max_H_mps)};
}

bool VelocityTrim::SteadyStraightStride(const Touchdown& now) const {
  // The stride's two steps: the one that ended at the latest touchdown and this one.
  const CommandRange stride = now.step.Merged(last_[0].step);
  return stride.VelocitySpread_mps() <= kSteadyCommandRange_mps &&
         stride.max_yaw_rate_radps <= settings_.max_yaw_rate_radps;
}

void VelocityTrim::OnTouchdown(const Eigen::Vector2d& com_W, double heading_rad, bool learn) {
  const Touchdown now{com_W, commanded_W_, time_s_, step_};
  step_ = CommandRange{};
  // The stride: from the touchdown before the last one to this one (its two steps).
  if (learn && touchdowns_ >= 2 && SteadyStraightStride(now)) {
    const Touchdown& stride_start = last_[1];
    const double stride_s = now.time_s - stride_start.time_s;
    const double since_last_s = now.time_s - last_[0].time_s;
    if (stride_s > 0.0) {
      const Eigen::Vector2d error_W =
          ((now.commanded_W - stride_start.commanded_W) - (now.com_W - stride_start.com_W)) /
          stride_s;
      // A stride error beyond the trim's bound is a push or a stumble the footstep law is
      // recovering from, not a bias: it counts only up to the bound (no wind-up on it).
      const Eigen::Vector2d error_H = (Eigen::Rotation2Dd(-heading_rad) * error_W)
                                          .cwiseMax(-settings_.limit_mps)
                                          .cwiseMin(settings_.limit_mps);
      bool at_limit = false;
      for (int axis = 0; axis < 2; ++axis) {
        const double wanted =
            trim_H_mps_(axis) + settings_.gain_per_s[axis] * error_H(axis) * since_last_s;
        trim_H_mps_(axis) = std::clamp(wanted, -settings_.limit_mps, settings_.limit_mps);
        at_limit = at_limit || std::abs(wanted) >= settings_.limit_mps;
      }
      if (at_limit) ++limits_;
    }
  }
  last_[1] = last_[0];
  last_[0] = now;
  ++touchdowns_;
}

WalkCommand VelocityTrim::Trimmed(const WalkCommand& applied) const {
  return {applied.vx_mps + trim_H_mps_.x(), applied.vy_mps + trim_H_mps_.y(),
          applied.yaw_rate_radps};
}

}  // namespace lipwalk::control
