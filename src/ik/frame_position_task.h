#pragma once
// Position of a frame (a MuJoCo site, e.g. the swing sole): J = the site's linear Jacobian
// (3 x nv, W), v = v_d + K (p_d - p). The site is settable, so one task can follow whichever
// foot swings.

#include <Eigen/Core>

#include "ik/task.h"

namespace lipwalk::ik {

class FramePositionTask final : public Task {
 public:
  FramePositionTask(int site_id, double weight, double gain_per_s);

  void set_site(int site_id) { site_id_ = site_id; }
  int site() const { return site_id_; }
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
  int site_id_;
  Eigen::Vector3d target_position_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_velocity_W_ = Eigen::Vector3d::Zero();
};

}  // namespace lipwalk::ik
