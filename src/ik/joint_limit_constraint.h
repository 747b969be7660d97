#pragma once
// Joint position and velocity limits of every actuated joint, as bounds on qdot:
//
//   max(-v_max, (q_min - q_ref) / dt) <= qdot_j <= min(v_max, (q_max - q_ref) / dt)
//
// so that q_d = q_ref + dt qdot stays in range. A reference already outside its range may only
// move back toward it, at most at the velocity limit: the interval is then that one value,
// never empty. Pinned coordinates (a passive joint's equality) get no bound. The floating base
// is unbounded.

#include "ik/constraint.h"
#include "robot/robot_model.h"

namespace lipwalk::ik {

class JointLimitConstraint final : public Constraint {
 public:
  JointLimitConstraint(const robot::RobotModel& model, double dt_s);

  void ComputeBounds(robot::Kinematics& kinematics,
                     const Eigen::Ref<const Eigen::VectorXd>& qpos_reference, const char* pinned,
                     Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) override;
  int value_size() const override { return 0; }

  double dt_s() const { return dt_s_; }

 private:
  const robot::RobotModel* model_;
  double dt_s_;
};

}  // namespace lipwalk::ik
