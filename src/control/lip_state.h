#pragma once
// Stage 3 of the controller: the LIP state of each plane. The CoM relative to the stance sole and
// its velocity, in the heading frame of the step being planned (sagittal x along the heading,
// frontal y across), and their predicted values at the end of the step.

#include <Eigen/Core>

#include "control/walking_settings.h"
#include "lip/lip_model.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace lipwalk::control {

struct LipPlaneStates {
  Eigen::Vector2d x = Eigen::Vector2d::Zero();      // sagittal (p_m, v_mps) now
  Eigen::Vector2d y = Eigen::Vector2d::Zero();      // frontal
  Eigen::Vector2d x_pre = Eigen::Vector2d::Zero();  // predicted at the end of the step
  Eigen::Vector2d y_pre = Eigen::Vector2d::Zero();
  Eigen::Vector3d stance_foot_W = Eigen::Vector3d::Zero();
  Eigen::Matrix2d R_WH = Eigen::Matrix2d::Identity();  // the planning heading frame, horizontal
};

class LipStateEstimator {
 public:
  LipStateEstimator(const robot::RobotModel& model, const GaitSettings& gait,
                    VelocitySource velocity_source);

  // `planning_heading_rad`: the heading the step is planned in; `time_to_step_end_s` from now
  // to the step's planned end, for the end-of-step prediction.
  const LipPlaneStates& Update(const robot::Kinematics& kinematics, robot::Side stance,
                               double planning_heading_rad, double time_to_step_end_s);
  const LipPlaneStates& states() const { return states_; }
  const lip::LipParams& params() const { return params_; }

 private:
  // The horizontal CoM velocity in W. ALIP: L about the contact = m z0 (v_x, v_y) rotated.
  Eigen::Vector2d Velocity_W(const robot::Kinematics& kinematics,
                             const Eigen::Vector3d& stance_W) const;

  const robot::RobotModel* model_;
  lip::LipParams params_;
  VelocitySource velocity_source_;
  LipPlaneStates states_;
};

}  // namespace lipwalk::control
