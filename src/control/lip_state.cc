#include "control/lip_state.h"

#include <Eigen/Geometry>

#include "lip/footstep_controller.h"

namespace lipwalk::control {

LipStateEstimator::LipStateEstimator(const robot::RobotModel& model, const GaitSettings& gait,
                                     VelocitySource velocity_source)
    : model_(&model),
      params_{gait.com_height_m, gait.step_time_s},
      velocity_source_(velocity_source) {}

Eigen::Vector2d LipStateEstimator::Velocity_W(const robot::Kinematics& kinematics,
                                              const Eigen::Vector3d& stance_W) const {
  if (velocity_source_ == VelocitySource::kComVelocity) {
    return kinematics.com_velocity_W().head<2>();
  }
  // L_y = m z v_x, L_x = -m z v_y.
  const Eigen::Vector3d momentum_W = kinematics.angular_momentum_about_W(stance_W);
  const double scale = 1.0 / (model_->total_mass_kg() * params_.z0_m);
  return Eigen::Vector2d(momentum_W.y() * scale, -momentum_W.x() * scale);
}

const LipPlaneStates& LipStateEstimator::Update(const robot::Kinematics& kinematics,
                                                robot::Side stance, double planning_heading_rad,
                                                double time_to_step_end_s) {
  const Eigen::Vector3d stance_W = kinematics.site_pose(model_->sole_site(stance)).position_W;
  states_.stance_foot_W = stance_W;
  states_.R_WH = Eigen::Rotation2Dd(planning_heading_rad).toRotationMatrix();
  const Eigen::Vector2d com_rel =
      states_.R_WH.transpose() * (kinematics.com_position_W() - stance_W).head<2>();
  const Eigen::Vector2d velocity = states_.R_WH.transpose() * Velocity_W(kinematics, stance_W);
  states_.x = Eigen::Vector2d(com_rel.x(), velocity.x());
  states_.y = Eigen::Vector2d(com_rel.y(), velocity.y());
  const Eigen::Matrix2d to_end = lip::PropagatorToStepEnd(params_, time_to_step_end_s);
  states_.x_pre = to_end * states_.x;
  states_.y_pre = to_end * states_.y;
  return states_;
}

}  // namespace lipwalk::control
