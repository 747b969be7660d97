#include "control/task_references.h"

#include <cmath>

#include <Eigen/Geometry>
#include <algorithm>

namespace lipwalk::control {
namespace {

// Level, x axis along the heading.
Eigen::Quaterniond HeadingOrientation(double heading_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(heading_rad, Eigen::Vector3d::UnitZ()));
}

}  // namespace

// The sole's orientation on a plane of gradient `slope`: level heading, then tilted so that its
// normal is the plane's (the least rotation).
Eigen::Quaterniond OnPlane(const Eigen::Quaterniond& level, const Eigen::Vector2d& slope) {
  const Eigen::Vector3d normal = Eigen::Vector3d(-slope.x(), -slope.y(), 1.0).normalized();
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), normal) * level;
}

TaskReferences::TaskReferences(const GaitSettings& gait, const GroundSettings& ground)
    : gait_(gait), ground_(ground), landing_depth_m_(gait.landing_depth_m) {
  swing_.clearance_m = gait.swing_clearance_m;
  swing_.landing_z_m = -landing_depth_m_;
  swing_.duration_s = gait.step_time_s;
}

void TaskReferences::StartSwing(const Eigen::Vector3d& liftoff_W, double duration_s) {
  swing_.liftoff_W = liftoff_W;
  swing_.duration_s = duration_s;
}

void TaskReferences::SetLanding(const Eigen::Vector3d& stance_foot_W, const Eigen::Matrix2d& R_WH,
                                const Eigen::Vector2d& u_H, const Eigen::Vector2d& ground_slope_W) {
  swing_.target_xy_W = stance_foot_W.head<2>() + R_WH * u_H;
  const double ground_z_m =
      stance_foot_W.z() + ground_slope_W.dot(swing_.target_xy_W - stance_foot_W.head<2>());
  swing_.landing_z_m = ground_z_m - landing_depth_m_;
  ground_slope_W_ = ground_slope_W;
  swing_target_W_ =
      Eigen::Vector3d(swing_.target_xy_W.x(), swing_.target_xy_W.y(), swing_.landing_z_m);
}

void TaskReferences::FillStanding(const Standing& state, double heading_rad, double yaw_rate_radps,
                                  ik::IkTargets* targets) const {
  targets->torso_orientation_W = HeadingOrientation(heading_rad);
  targets->torso_angular_velocity_W = Eigen::Vector3d(0.0, 0.0, yaw_rate_radps);
  targets->double_support = true;
  targets->stance = robot::Side::kLeft;
  targets->com_position_W = state.com_W;
  targets->com_velocity_W.setZero();
  targets->arm_swing_rad = 0.0;
}

void TaskReferences::FillStepping(const Stepping& state, double heading_rad, double yaw_rate_radps,
                                  ik::IkTargets* targets) {
  targets->torso_orientation_W = HeadingOrientation(heading_rad);
  targets->torso_angular_velocity_W = Eigen::Vector3d(0.0, 0.0, yaw_rate_radps);
  targets->double_support = false;
  targets->stance = state.stance;
  targets->com_position_W = state.com_W;
  // z0 above the ground under the CoM: on a plane the LIP's horizontal dynamics stay those of z0.
  targets->com_position_W.z() = state.ground_height_m + gait_.com_height_m;
  // The LIP velocities are those of the heading frame; with the weak horizontal CoM task this
  // only asks the body to keep moving as the pendulum does. Vertically: along the plane.
  targets->com_velocity_W = Eigen::Vector3d(state.com_velocity_H.x(), state.com_velocity_H.y(),
                                            state.ground_slope_W.dot(state.com_velocity_W));
  trajectory::SwingSample sample = swing_.Evaluate(state.swing_time_s);
  const double finish = gait_.swing_horizontal_finish_phase;
  if (finish < 1.0) {
    trajectory::SwingTrajectory horizontal = swing_;
    horizontal.duration_s = finish * swing_.duration_s;
    const trajectory::SwingSample fast = horizontal.Evaluate(state.swing_time_s);
    sample.position_W.head<2>() = fast.position_W.head<2>();
    sample.velocity_W.head<2>() = fast.velocity_W.head<2>();
    sample.acceleration_W.head<2>() = fast.acceleration_W.head<2>();
  }
  // No contact by the planned touchdown: the ground is lower than planned, keep descending.
  const double late_s = state.swing_time_s - swing_.duration_s;
  if (ground_.adapt && late_s > 0.0 && ground_.late_descent_mps > 0.0) {
    sample.position_W.z() -= ground_.late_descent_mps * late_s;
    sample.velocity_W.z() = -ground_.late_descent_mps;
  }
  targets->swing_position_W = sample.position_W;
  swing_reference_W_ = sample.position_W;
  // The arm on the swing leg's side goes back as that leg goes forward, the other arm forward.
  const double lead_m = (sample.position_W - state.stance_foot_W)
                            .head<2>()
                            .dot(Eigen::Vector2d(std::cos(heading_rad), std::sin(heading_rad)));
  const double swing_arm_rad = -gait_.arm_swing_rad_per_m * lead_m;
  targets->arm_swing_rad = state.stance == robot::Side::kLeft ? -swing_arm_rad : swing_arm_rad;
  targets->swing_velocity_W = sample.velocity_W;
  targets->swing_orientation_W =
      OnPlane(HeadingOrientation(state.touchdown_heading_rad), ground_slope_W_);
}

}  // namespace lipwalk::control
