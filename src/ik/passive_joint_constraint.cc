#include "ik/passive_joint_constraint.h"

namespace lipwalk::ik {

PassiveJointConstraint::PassiveJointConstraint(const std::vector<robot::JointIndex>& joints,
                                               Rate rate)
    : Constraint(rate == Rate::kAsMeasured ? "passive_joints" : "held_joints",
                 static_cast<int>(joints.size()), 0, false),
      joints_(joints),
      rate_(rate) {}

void PassiveJointConstraint::ComputeEqualities(robot::Kinematics& kinematics,
                                               Eigen::Ref<Eigen::MatrixXd> matrix,
                                               Eigen::Ref<Eigen::VectorXd> rhs) {
  for (int row = 0; row < equality_rows(); ++row) {
    const int dof = joints_[row].dof_address;
    // Row by row: a whole-block setZero() on the strided column-major rows costs a loop per
    // column.
    matrix.row(row).setZero();
    matrix(row, dof) = 1.0;
    rhs(row) = rate_ == Rate::kAsMeasured ? kinematics.qvel()(dof) : 0.0;
  }
}

void PassiveJointConstraint::Value(const robot::Kinematics& kinematics,
                                   Eigen::Ref<Eigen::VectorXd> value) const {
  for (int row = 0; row < equality_rows(); ++row) {
    value(row) = kinematics.qpos()(joints_[row].qpos_address);
  }
}

}  // namespace lipwalk::ik
