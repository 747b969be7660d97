#pragma once
// Damping (Tikhonov): every qvel coordinate toward zero, weight lambda, so that the QP stays
// strictly convex where the other tasks leave directions free. A coordinate task with one row
// per qvel coordinate (the floating base included) and no gain.

#include "ik/task.h"
#include "robot/robot_model.h"

namespace lipwalk::ik {

class DampingTask final : public Task {
 public:
  DampingTask(const robot::RobotModel& model, double weight);

  void Compute(robot::Kinematics& kinematics, Eigen::Ref<RowMajorMatrix> jacobian,
               Eigen::Ref<Eigen::VectorXd> target_velocity) override;
  void ComputeTargetVelocity(robot::Kinematics& kinematics,
                             Eigen::Ref<Eigen::VectorXd> target_velocity) override;
  // The configuration (nq); differences through mj_differentiatePos, which is qvel's tangent.
  int value_size() const override;
  void Value(const robot::Kinematics& kinematics, Eigen::Ref<Eigen::VectorXd> value) const override;
  void ValueDifference(const Eigen::Ref<const Eigen::VectorXd>& to,
                       const Eigen::Ref<const Eigen::VectorXd>& from,
                       Eigen::Ref<Eigen::VectorXd> difference) const override;

 private:
  const robot::RobotModel* model_;
};

}  // namespace lipwalk::ik
