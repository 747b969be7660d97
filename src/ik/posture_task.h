#pragma once
// Joint posture: every actuated joint toward a target configuration (by default the model's
// `stand` keyframe), v_j = K_j (q_target_j - q_j), with its own weight per joint (the arms are
// weighted apart). A coordinate task: one row per actuated joint, in actuator order.

#include <Eigen/Core>

#include "ik/task.h"
#include "robot/robot_model.h"

namespace lipwalk::ik {

class JointPostureTask final : public Task {
 public:
  JointPostureTask(const robot::RobotModel& model, double weight, double gain_per_s);

  // The row of actuator a (rows are in actuator order).
  static int RowOf(int actuator_id) { return actuator_id; }
  // Weight and gain of every arm joint (both sides).
  void set_arm_weight(double weight, double gain_per_s);

  // A full configuration (nq); only the actuated joints' entries are used.
  void set_target_qpos(const Eigen::Ref<const Eigen::VectorXd>& qpos) { target_qpos_ = qpos; }
  const Eigen::VectorXd& target_qpos() const { return target_qpos_; }

  void Compute(robot::Kinematics& kinematics, Eigen::Ref<RowMajorMatrix> jacobian,
               Eigen::Ref<Eigen::VectorXd> target_velocity) override;
  void ComputeTargetVelocity(robot::Kinematics& kinematics,
                             Eigen::Ref<Eigen::VectorXd> target_velocity) override;
  void Value(const robot::Kinematics& kinematics, Eigen::Ref<Eigen::VectorXd> value) const override;

 private:
  const robot::RobotModel* model_;
  Eigen::VectorXd target_qpos_;
};

// The `stand` keyframe's configuration (nq).
Eigen::VectorXd StandQpos(const robot::RobotModel& model);

}  // namespace lipwalk::ik
