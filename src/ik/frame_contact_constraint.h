#pragma once
// A frame in contact does not move: J_site qdot = 0, all six rows (linear, then angular) of a
// MuJoCo site's Jacobian in W. The stance sole in single support, both soles in double support.
// The site is settable, so one constraint can follow whichever foot stands.

#include "ik/constraint.h"
#include "ik/task.h"
#include "robot/robot_model.h"

namespace lipwalk::ik {

class FrameContactConstraint final : public Constraint {
 public:
  FrameContactConstraint(const robot::RobotModel& model, int site_id);

  void set_site(int site_id) { site_id_ = site_id; }
  int site() const { return site_id_; }

  void ComputeEqualities(robot::Kinematics& kinematics, Eigen::Ref<Eigen::MatrixXd> matrix,
                         Eigen::Ref<Eigen::VectorXd> rhs) override;
  // Position (3) then the rotation matrix, row-major (9); differences [dp; rotation vector].
  int value_size() const override { return 12; }
  void Value(const robot::Kinematics& kinematics, Eigen::Ref<Eigen::VectorXd> value) const override;
  void ValueDifference(const Eigen::Ref<const Eigen::VectorXd>& to,
                       const Eigen::Ref<const Eigen::VectorXd>& from,
                       Eigen::Ref<Eigen::VectorXd> difference) const override;

 private:
  int site_id_;
  RowMajorMatrix jacobian_;  // 6 x nv: MuJoCo's linear then angular rows, written in place
};

}  // namespace lipwalk::ik
