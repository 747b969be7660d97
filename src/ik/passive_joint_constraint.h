#pragma once
// Passive (unactuated) joints move as measured: qdot_j = qdot_measured_j, one row per joint. The
// limp stance ankle in single support: its velocity is what it is, not the IK's to choose. The
// joints are settable per row, so one constraint can follow whichever ankle stands. Or they are
// held still (qdot_j = 0): springs.

#include <vector>

#include "ik/constraint.h"
#include "robot/robot_model.h"

namespace lipwalk::ik {

class PassiveJointConstraint final : public Constraint {
 public:
  // kAsMeasured: qdot_j = measured qdot_j (a limp joint). kHeldStill: qdot_j = 0 (a spring no
  // motor drives, e.g. Digit v3's shin and heel springs: the IK must not plan with them).
  enum class Rate { kAsMeasured, kHeldStill };
  explicit PassiveJointConstraint(const std::vector<robot::JointIndex>& joints,
                                  Rate rate = Rate::kAsMeasured);

  void set_joint(int row, const robot::JointIndex& joint) { joints_[row] = joint; }
  const robot::JointIndex& joint(int row) const { return joints_[row]; }

  void ComputeEqualities(robot::Kinematics& kinematics, Eigen::Ref<Eigen::MatrixXd> matrix,
                         Eigen::Ref<Eigen::VectorXd> rhs) override;
  int pinned_dof_count() const override { return equality_rows(); }
  int pinned_dof(int index) const override { return joints_[index].dof_address; }
  // The joints' angles.
  void Value(const robot::Kinematics& kinematics, Eigen::Ref<Eigen::VectorXd> value) const override;

 private:
  std::vector<robot::JointIndex> joints_;
  Rate rate_;
};

}  // namespace lipwalk::ik
