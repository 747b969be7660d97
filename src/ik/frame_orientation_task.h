#pragma once
// Orientation of a frame (a MuJoCo site: the torso, the swing sole): J = the site's angular
// Jacobian (3 x nv, W), v = w_d - K e with e the paper's quaternion error
// (robot::QuaternionError) between the site's orientation and the target.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ik/task.h"

namespace lipwalk::ik {

class FrameOrientationTask final : public Task {
 public:
  FrameOrientationTask(int site_id, double weight, double gain_per_s);

  void set_site(int site_id) { site_id_ = site_id; }
  int site() const { return site_id_; }
  void set_target(const Eigen::Quaterniond& orientation_W,
                  const Eigen::Vector3d& angular_velocity_W) {
    target_orientation_W_ = orientation_W;
    target_angular_velocity_W_ = angular_velocity_W;
  }
  const Eigen::Quaterniond& target_orientation_W() const { return target_orientation_W_; }
  const Eigen::Vector3d& target_angular_velocity_W() const { return target_angular_velocity_W_; }

  void Compute(robot::Kinematics& kinematics, Eigen::Ref<RowMajorMatrix> jacobian,
               Eigen::Ref<Eigen::VectorXd> target_velocity) override;
  // The site's rotation matrix, row-major (9 numbers); differences are world-frame rotation
  // vectors.
  int value_size() const override { return 9; }
  void Value(const robot::Kinematics& kinematics, Eigen::Ref<Eigen::VectorXd> value) const override;
  void ValueDifference(const Eigen::Ref<const Eigen::VectorXd>& to,
                       const Eigen::Ref<const Eigen::VectorXd>& from,
                       Eigen::Ref<Eigen::VectorXd> difference) const override;

 private:
  int site_id_;
  Eigen::Quaterniond target_orientation_W_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d target_angular_velocity_W_ = Eigen::Vector3d::Zero();
};

}  // namespace lipwalk::ik
