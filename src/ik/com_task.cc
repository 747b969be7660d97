#include "ik/com_task.h"

namespace lipwalk::ik {

ComPositionTask::ComPositionTask(double weight, double gain_per_s)
    : Task("com_position", 3, weight, gain_per_s) {}

void ComPositionTask::Compute(robot::Kinematics& kinematics, Eigen::Ref<RowMajorMatrix> jacobian,
                              Eigen::Ref<Eigen::VectorXd> target_velocity) {
  jacobian.topRows<3>() = kinematics.com_jacobian_W();
  const Eigen::Vector3d error_W = target_position_W_ - kinematics.com_position_W();
  for (int axis = 0; axis < 3; ++axis) {
    target_velocity(axis) = target_velocity_W_(axis) + gain_per_s(axis) * error_W(axis);
  }
}

void ComPositionTask::Value(const robot::Kinematics& kinematics,
                            Eigen::Ref<Eigen::VectorXd> value) const {
  value = kinematics.com_position_W();
}

}  // namespace lipwalk::ik
