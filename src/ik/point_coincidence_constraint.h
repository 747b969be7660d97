#pragma once
// Two points on two bodies stay together (a loop closure, e.g. a rod's end on the link it
// drives): (J_a - J_b) qdot = 0, with J_a, J_b the linear Jacobians (3 x nv, W) of the points.
// The constraint keeps their separation p_a - p_b constant to first order; it does not pull
// separated points together.

#include <Eigen/Core>

#include "ik/constraint.h"
#include "ik/task.h"
#include "robot/robot_model.h"

namespace lipwalk::ik {

// A point fixed on a body, in the body's frame (m).
struct BodyPoint {
  int body_id = 0;
  Eigen::Vector3d position_B = Eigen::Vector3d::Zero();
};

// The point where a site is, on the site's body.
BodyPoint SitePoint(const robot::RobotModel& model, int site_id);

class PointCoincidenceConstraint final : public Constraint {
 public:
  PointCoincidenceConstraint(const robot::RobotModel& model, const BodyPoint& a,
                             const BodyPoint& b);
  // One of the model's loop closures (its two anchors, as the MJCF's connect equality has them).
  PointCoincidenceConstraint(const robot::RobotModel& model, const robot::LoopClosure& closure);

  void ComputeEqualities(robot::Kinematics& kinematics, Eigen::Ref<Eigen::MatrixXd> matrix,
                         Eigen::Ref<Eigen::VectorXd> rhs) override;
  // p_a - p_b in W.
  void Value(const robot::Kinematics& kinematics, Eigen::Ref<Eigen::VectorXd> value) const override;

  // A point's position in W for the kinematics as last updated.
  static Eigen::Vector3d PointPosition_W(const robot::Kinematics& kinematics,
                                         const BodyPoint& point);

 private:
  BodyPoint a_;
  BodyPoint b_;
  RowMajorMatrix jacobian_a_;  // 3 x nv, MuJoCo's layout
  RowMajorMatrix jacobian_b_;
};

}  // namespace lipwalk::ik
