#include "control/velocity_trim.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace lipwalk::control {

void VelocityTrim::Accumulate(const WalkCommand& applied, double heading_rad, double dt_s) {
  commanded_W_ +=
      Eigen::Rotation2Dd(heading_rad) * Eigen::Vector2d(applied.vx_mps, applied.vy_mps) * dt_s;
  time_s_ += dt_s;
  step_max_yaw_rate_radps_ = std::max(step_max_yaw_rate_radps_, std::abs(applied.yaw_rate_radps));
  const Eigen::Vector2d command_H(applied.vx_mps, applied.vy_mps);
  step_min_command_H_mps_ = step_min_command_H_mps_.cwiseMin(command_H);
  step_max_command_H_mps_ = step_max_command_H_mps_.cwiseMax(command_H);
}

bool VelocityTrim::SteadyStraightStride(const Touchdown& now) const {
  const Touchdown& first_step = last_[0];
  const double range_mps = (now.max_command_H_mps.cwiseMax(first_step.max_command_H_mps) -
                            now.min_command_H_mps.cwiseMin(first_step.min_command_H_mps))
                               .maxCoeff();
  return range_mps <= kSteadyCommandRange_mps &&
         std::max(now.max_yaw_rate_radps, first_step.max_yaw_rate_radps) <=
             settings_.max_yaw_rate_radps;
}

void VelocityTrim::OnTouchdown(const Eigen::Vector2d& com_W, double heading_rad, bool learn) {
  const Touchdown now{com_W,
                      commanded_W_,
                      time_s_,
                      step_max_yaw_rate_radps_,
                      step_min_command_H_mps_,
                      step_max_command_H_mps_};
  step_max_yaw_rate_radps_ = 0.0;
  step_min_command_H_mps_.setConstant(HUGE_VAL);
  step_max_command_H_mps_.setConstant(-HUGE_VAL);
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
