#include "ik/point_coincidence_constraint.h"

#include <string>

#include "common/error.h"

namespace lipwalk::ik {
namespace {

void CheckBody(const robot::RobotModel& model, const BodyPoint& point) {
  if (point.body_id < 0 || point.body_id >= model.mj().nbody) {
    throw InputError("ik point_coincidence: body id " + std::to_string(point.body_id) +
                     " outside [0, " + std::to_string(model.mj().nbody) + ")");
  }
}

}  // namespace

BodyPoint SitePoint(const robot::RobotModel& model, int site_id) {
  if (site_id < 0 || site_id >= model.mj().nsite) {
    throw InputError("ik point_coincidence: site id " + std::to_string(site_id) + " outside [0, " +
                     std::to_string(model.mj().nsite) + ")");
  }
  BodyPoint point;
  point.body_id = model.mj().site_bodyid[site_id];
  point.position_B = Eigen::Map<const Eigen::Vector3d>(model.mj().site_pos + 3 * site_id);
  return point;
}

PointCoincidenceConstraint::PointCoincidenceConstraint(const robot::RobotModel& model,
                                                       const robot::LoopClosure& closure)
    : PointCoincidenceConstraint(
          model, BodyPoint{closure.body1, Eigen::Map<const Eigen::Vector3d>(closure.anchor1_B)},
          BodyPoint{closure.body2, Eigen::Map<const Eigen::Vector3d>(closure.anchor2_B)}) {}

PointCoincidenceConstraint::PointCoincidenceConstraint(const robot::RobotModel& model,
                                                       const BodyPoint& a, const BodyPoint& b)
    : Constraint("point_coincidence", 3, 0, false),
      a_(a),
      b_(b),
      jacobian_a_(3, model.nv()),
      jacobian_b_(3, model.nv()) {
  CheckBody(model, a);
  CheckBody(model, b);
}

Eigen::Vector3d PointCoincidenceConstraint::PointPosition_W(const robot::Kinematics& kinematics,
                                                            const BodyPoint& point) {
  const mjData& d = kinematics.data();
  const Eigen::Map<const Eigen::Vector3d> body_position_W(d.xpos + 3 * point.body_id);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> body_rotation_W(
      d.xmat + 9 * point.body_id);
  return body_position_W + body_rotation_W * point.position_B;
}

void PointCoincidenceConstraint::ComputeEqualities(robot::Kinematics& kinematics,
                                                   Eigen::Ref<Eigen::MatrixXd> matrix,
                                                   Eigen::Ref<Eigen::VectorXd> rhs) {
  const mjModel& m = kinematics.model().mj();
  const Eigen::Vector3d point_a_W = PointPosition_W(kinematics, a_);
  const Eigen::Vector3d point_b_W = PointPosition_W(kinematics, b_);
  mj_jac(&m, &kinematics.data(), jacobian_a_.data(), nullptr, point_a_W.data(), a_.body_id);
  mj_jac(&m, &kinematics.data(), jacobian_b_.data(), nullptr, point_b_W.data(), b_.body_id);
  matrix.noalias() = jacobian_a_ - jacobian_b_;
  rhs.setZero();
}

void PointCoincidenceConstraint::Value(const robot::Kinematics& kinematics,
                                       Eigen::Ref<Eigen::VectorXd> value) const {
  value = PointPosition_W(kinematics, a_) - PointPosition_W(kinematics, b_);
}

}  // namespace lipwalk::ik
