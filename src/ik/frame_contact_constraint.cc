#include "ik/frame_contact_constraint.h"

#include "ik/task.h"

namespace lipwalk::ik {

FrameContactConstraint::FrameContactConstraint(const robot::RobotModel& model, int site_id)
    : Constraint("frame_contact", 6, 0, false), site_id_(site_id), jacobian_(6, model.nv()) {}

void FrameContactConstraint::ComputeEqualities(robot::Kinematics& kinematics,
                                               Eigen::Ref<Eigen::MatrixXd> matrix,
                                               Eigen::Ref<Eigen::VectorXd> rhs) {
  // The QP's A_eq is column-major and MuJoCo's Jacobian row-major: one transposing copy, with
  // the row count known at compile time (unrolled).
  const int nv = kinematics.model().nv();
  mj_jacSite(&kinematics.model().mj(), &kinematics.data(), jacobian_.data(),
             jacobian_.data() + 3 * nv, site_id_);
  matrix.topRows<6>() = jacobian_;
  rhs.setZero();
}

void FrameContactConstraint::Value(const robot::Kinematics& kinematics,
                                   Eigen::Ref<Eigen::VectorXd> value) const {
  const robot::FramePose pose = kinematics.site_pose(site_id_);
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> rotation_W = pose.rotation_W;
  value.head<3>() = pose.position_W;
  value.tail<9>() = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(rotation_W.data());
}

void FrameContactConstraint::ValueDifference(const Eigen::Ref<const Eigen::VectorXd>& to,
                                             const Eigen::Ref<const Eigen::VectorXd>& from,
                                             Eigen::Ref<Eigen::VectorXd> difference) const {
  difference.head<3>() = to.head<3>() - from.head<3>();
  difference.tail<3>() = RotationChange_W(to.tail<9>(), from.tail<9>());
}

}  // namespace lipwalk::ik
