#include "ik/frame_orientation_task.h"

namespace lipwalk::ik {

FrameOrientationTask::FrameOrientationTask(int site_id, double weight, double gain_per_s)
    : Task("frame_orientation", 3, weight, gain_per_s), site_id_(site_id) {}

void FrameOrientationTask::Compute(robot::Kinematics& kinematics,
                                   Eigen::Ref<RowMajorMatrix> jacobian,
                                   Eigen::Ref<Eigen::VectorXd> target_velocity) {
  WriteSiteJacobian(kinematics, site_id_, true, jacobian);
  const Eigen::Vector3d error =
      robot::QuaternionError(kinematics.site_pose(site_id_).orientation_W(), target_orientation_W_);
  for (int axis = 0; axis < 3; ++axis) {
    target_velocity(axis) = target_angular_velocity_W_(axis) - gain_per_s(axis) * error(axis);
  }
}

void FrameOrientationTask::Value(const robot::Kinematics& kinematics,
                                 Eigen::Ref<Eigen::VectorXd> value) const {
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> rotation_W =
      kinematics.site_pose(site_id_).rotation_W;
  value = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(rotation_W.data());
}

void FrameOrientationTask::ValueDifference(const Eigen::Ref<const Eigen::VectorXd>& to,
                                           const Eigen::Ref<const Eigen::VectorXd>& from,
                                           Eigen::Ref<Eigen::VectorXd> difference) const {
  difference = RotationChange_W(to, from);
}

}  // namespace lipwalk::ik
