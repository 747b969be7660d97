#include "ik/posture_task.h"

#include <vector>

namespace lipwalk::ik {
namespace {

std::vector<int> ActuatedDofs(const robot::RobotModel& model) {
  std::vector<int> dofs;
  for (int a = 0; a < model.nu(); ++a) dofs.push_back(model.actuated(a).dof_address);
  return dofs;
}

}  // namespace

Eigen::VectorXd StandQpos(const robot::RobotModel& model) {
  return Eigen::Map<const Eigen::VectorXd>(model.mj().key_qpos + model.stand_key() * model.nq(),
                                           model.nq());
}

JointPostureTask::JointPostureTask(const robot::RobotModel& model, double weight, double gain_per_s)
    : Task("joint_posture", ActuatedDofs(model), weight, gain_per_s),
      model_(&model),
      target_qpos_(StandQpos(model)) {}

void JointPostureTask::set_arm_weight(double weight, double gain_per_s) {
  for (robot::Side side : {robot::Side::kLeft, robot::Side::kRight}) {
    for (int j = 0; j < robot::kArmJointCount; ++j) {
      const int row = RowOf(model_->arm(side, static_cast<robot::ArmJoint>(j)).actuator_id);
      set_weight(row, weight);
      set_gain(row, gain_per_s);
    }
  }
}

void JointPostureTask::Compute(robot::Kinematics& kinematics, Eigen::Ref<RowMajorMatrix> jacobian,
                               Eigen::Ref<Eigen::VectorXd> target_velocity) {
  FillSelection(jacobian);
  ComputeTargetVelocity(kinematics, target_velocity);
}

void JointPostureTask::ComputeTargetVelocity(robot::Kinematics& kinematics,
                                             Eigen::Ref<Eigen::VectorXd> target_velocity) {
  const Eigen::VectorXd& qpos = kinematics.qpos();
  for (int a = 0; a < model_->nu(); ++a) {
    const int address = model_->actuated(a).qpos_address;
    target_velocity(a) = gain_per_s(a) * (target_qpos_(address) - qpos(address));
  }
}

void JointPostureTask::Value(const robot::Kinematics& kinematics,
                             Eigen::Ref<Eigen::VectorXd> value) const {
  for (int a = 0; a < model_->nu(); ++a) {
    value(a) = kinematics.qpos()(model_->actuated(a).qpos_address);
  }
}

}  // namespace lipwalk::ik
