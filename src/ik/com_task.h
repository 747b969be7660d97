#pragma once
// Whole-body centre of mass position: J = d(CoM)/d(qvel) (3 x nv, W), v = v_d + K (c_d - c) per
// axis. Rows are x, y, z of W, so set_weight(2, ...) weights the height apart from the
// horizontal.

#include <Eigen/Core>

#include "ik/task.h"

namespace lipwalk::ik {

class ComPositionTask final : public Task {
 public:
  ComPositionTask(double weight, double gain_per_s);

  void set_target(const Eigen::Vector3d& position_W, const Eigen::Vector3d& velocity_W) {
    target_position_W_ = position_W;
    target_velocity_W_ = velocity_W;
  }
  const Eigen::Vector3d& target_position_W() const { return target_position_W_; }
  const Eigen::Vector3d& target_velocity_W() const { return target_velocity_W_; }

  void Compute(robot::Kinematics& kinematics, Eigen::Ref<RowMajorMatrix> jacobian,
               Eigen::Ref<Eigen::VectorXd> target_velocity) override;
  void Value(const robot::Kinematics& kinematics, Eigen::Ref<Eigen::VectorXd> value) const override;

 private:
  Eigen::Vector3d target_position_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_velocity_W_ = Eigen::Vector3d::Zero();
};

}  // namespace lipwalk::ik
