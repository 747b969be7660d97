#include "ik/frame_position_task.h"

namespace lipwalk::ik {

FramePositionTask::FramePositionTask(int site_id, double weight, double gain_per_s)
    : Task("frame_position", 3, weight, gain_per_s), site_id_(site_id) {}

void FramePositionTask::Compute(robot::Kinematics& kinematics, Eigen::Ref<RowMajorMatrix> jacobian,
                                Eigen::Ref<Eigen::VectorXd> target_velocity) {
  WriteSiteJacobian(kinematics, site_id_, false, jacobian);
  const Eigen::Vector3d error_W = target_position_W_ - kinematics.site_pose(site_id_).position_W;
  for (int axis = 0; axis < 3; ++axis) {
    target_velocity(axis) = target_velocity_W_(axis) + gain_per_s(axis) * error_W(axis);
  }
}

void FramePositionTask::Value(const robot::Kinematics& kinematics,
                              Eigen::Ref<Eigen::VectorXd> value) const {
  value = kinematics.site_pose(site_id_).position_W;
}

}  // namespace lipwalk::ik
