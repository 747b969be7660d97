#include "robot/kinematics.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace lipwalk::robot {

Kinematics::Kinematics(const RobotModel& model)
    : model_(&model),
      data_(model),
      qpos_(Eigen::VectorXd::Zero(model.nq())),
      qvel_(Eigen::VectorXd::Zero(model.nv())),
      com_jacobian_(3, model.nv()),
      site_jacobians_(model.mj().nsite, Jacobian6(6, model.nv())),
      site_jacobian_valid_(model.mj().nsite, 0),
      generalized_force_(Eigen::VectorXd::Zero(model.nv())),
      root_body_(model.torso_body()) {
  data_.ResetToStand(model);
  qpos_ = Eigen::Map<const Eigen::VectorXd>(data_.mj().qpos, model.nq());
}

void Kinematics::Update(const Eigen::Ref<const Eigen::VectorXd>& qpos,
                        const Eigen::Ref<const Eigen::VectorXd>& qvel) {
  const mjModel& m = model_->mj();
  mjData& d = data_.mj();
  qpos_ = qpos;
  qvel_ = qvel;
  Eigen::Map<Eigen::VectorXd>(d.qpos, m.nq) = qpos;
  Eigen::Map<Eigen::VectorXd>(d.qvel, m.nv) = qvel;
  ComputeFromData();
}

void Kinematics::UpdatePlacingRods(const Eigen::Ref<const Eigen::VectorXd>& qpos,
                                   const Eigen::Ref<const Eigen::VectorXd>& qvel) {
  if (model_->rods().empty()) {
    Update(qpos, qvel);
    return;
  }
  const mjModel& m = model_->mj();
  mjData& d = data_.mj();
  Eigen::Map<Eigen::VectorXd>(d.qpos, m.nq) = qpos;
  Eigen::Map<Eigen::VectorXd>(d.qvel, m.nv) = qvel;
  for (const Rod& rod : model_->rods()) {
    d.qpos[rod.qpos_address] = 1.0;
    for (int k = 1; k < 4; ++k) d.qpos[rod.qpos_address + k] = 0.0;
    for (int k = 0; k < 3; ++k) d.qvel[rod.dof_address + k] = 0.0;
  }
  // With every ball at identity, a rod's frame is its rest frame on its parent; the parents and
  // the closures' other bodies do not depend on the rods.
  mj_kinematics(&m, &d);
  using RowMatrix3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  for (const Rod& rod : model_->rods()) {
    const LoopClosure& closure = model_->closures()[rod.closure];
    const Eigen::Map<const RowMatrix3> R_W_body1(d.xmat + 9 * closure.body1);
    const Eigen::Vector3d anchor1_W =
        Eigen::Map<const Eigen::Vector3d>(d.xpos + 3 * closure.body1) +
        R_W_body1 * Eigen::Map<const Eigen::Vector3d>(closure.anchor1_B);
    const int joint = m.body_jntadr[rod.body_id];
    const Eigen::Map<const RowMatrix3> R_W_rest(d.xmat + 9 * rod.body_id);
    const Eigen::Vector3d target_rest =
        R_W_rest.transpose() *
        (anchor1_W - Eigen::Map<const Eigen::Vector3d>(d.xanchor + 3 * joint));
    const Eigen::Vector3d rest = Eigen::Map<const Eigen::Vector3d>(closure.anchor2_B) -
                                 Eigen::Map<const Eigen::Vector3d>(m.jnt_pos + 3 * joint);
    const Eigen::Quaterniond ball = Eigen::Quaterniond::FromTwoVectors(rest, target_rest);
    d.qpos[rod.qpos_address + 0] = ball.w();
    d.qpos[rod.qpos_address + 1] = ball.x();
    d.qpos[rod.qpos_address + 2] = ball.y();
    d.qpos[rod.qpos_address + 3] = ball.z();
  }
  qpos_ = Eigen::Map<const Eigen::VectorXd>(d.qpos, m.nq);
  qvel_ = Eigen::Map<const Eigen::VectorXd>(d.qvel, m.nv);
  ComputeFromData();
}

void Kinematics::ComputeFromData() {
  const mjModel& m = model_->mj();
  mjData& d = data_.mj();
  com_jacobian_valid_ = false;
  std::fill(site_jacobian_valid_.begin(), site_jacobian_valid_.end(), 0);
  mj_kinematics(&m, &d);
  mj_comPos(&m, &d);
  mj_comVel(&m, &d);
  {
    // Whole-body spatial momentum at the root's CoM c0: sum over bodies of cinert * cvel (both
    // in the c-frame at c0), instead of mj_subtreeVel's pass over every subtree.
    momentum_.setZero();
    for (int b = 1; b < m.nbody; ++b) {
      const double* i = d.cinert + 10 * b;
      const double* v = d.cvel + 6 * b;
      momentum_[0] += i[0] * v[0] + i[3] * v[1] + i[4] * v[2] - i[8] * v[4] + i[7] * v[5];
      momentum_[1] += i[3] * v[0] + i[1] * v[1] + i[5] * v[2] + i[8] * v[3] - i[6] * v[5];
      momentum_[2] += i[4] * v[0] + i[5] * v[1] + i[2] * v[2] - i[7] * v[3] + i[6] * v[4];
      momentum_[3] += i[8] * v[1] - i[7] * v[2] + i[9] * v[3];
      momentum_[4] += i[6] * v[2] - i[8] * v[0] + i[9] * v[4];
      momentum_[5] += i[7] * v[0] - i[6] * v[1] + i[9] * v[5];
    }
  }
}

Eigen::Vector3d Kinematics::com_position_W() const {
  return Eigen::Map<const Eigen::Vector3d>(data_.mj().subtree_com + 3 * root_body_);
}

Eigen::Vector3d Kinematics::com_velocity_W() const {
  return momentum_.tail<3>() / model_->mj().body_subtreemass[root_body_];
}

FramePose Kinematics::site_pose(int site_id) const {
  FramePose pose;
  pose.position_W = Eigen::Map<const Eigen::Vector3d>(data_.mj().site_xpos + 3 * site_id);
  pose.rotation_W = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
      data_.mj().site_xmat + 9 * site_id);
  return pose;
}

Eigen::Vector3d Kinematics::site_linear_velocity_W(int site_id) {
  return site_jacobian_W(site_id).topRows<3>() * qvel_;
}

const Jacobian3& Kinematics::com_jacobian_W() {
  if (!com_jacobian_valid_) {
    // O(nv): dof i moves its body's subtree rigidly with the motion cdof_i (angular; linear at the
    // root's CoM c0), so column i is (m_subtree / M) (lin_i + ang_i x (c_subtree - c0)).
    const mjModel& m = model_->mj();
    const mjData& d = data_.mj();
    const Eigen::Map<const Eigen::Vector3d> c0(d.subtree_com + 3 * root_body_);
    const double inverse_mass = 1.0 / m.body_subtreemass[root_body_];
    for (int i = 0; i < m.nv; ++i) {
      const int body = m.dof_bodyid[i];
      const Eigen::Map<const Eigen::Vector3d> angular(d.cdof + 6 * i);
      const Eigen::Map<const Eigen::Vector3d> linear(d.cdof + 6 * i + 3);
      const Eigen::Map<const Eigen::Vector3d> c(d.subtree_com + 3 * body);
      com_jacobian_.col(i) =
          (m.body_subtreemass[body] * inverse_mass) * (linear + angular.cross(c - c0));
    }
    com_jacobian_valid_ = true;
  }
  return com_jacobian_;
}

const Jacobian6& Kinematics::site_jacobian_W(int site_id) {
  Jacobian6& jacobian = site_jacobians_[site_id];
  if (!site_jacobian_valid_[site_id]) {
    // Row-major 6 x nv: the linear rows are the first 3 nv numbers, the angular ones the next,
    // exactly the two 3 x nv blocks mj_jacSite writes.
    mj_jacSite(&model_->mj(), &data_.mj(), jacobian.data(), jacobian.data() + 3 * model_->nv(),
               site_id);
    site_jacobian_valid_[site_id] = 1;
  }
  return jacobian;
}

Eigen::Vector3d Kinematics::angular_momentum_about_W(const Eigen::Vector3d& point_W) const {
  // The momentum's angular part is about the CoM; shift it: L_p = L_c + m (c - p) x v_c.
  const Eigen::Vector3d about_com = momentum_.head<3>();
  const double mass = model_->mj().body_subtreemass[root_body_];
  return about_com + mass * (com_position_W() - point_W).cross(com_velocity_W());
}

void Kinematics::ClosureAnchorJacobians_W(const LoopClosure& closure, Jacobian3* body1_anchor,
                                          Jacobian3* body2_anchor) const {
  const mjModel& m = model_->mj();
  const mjData& d = data_.mj();
  auto anchor_W = [&d](int body, const double* anchor_B) {
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d.xmat + 9 * body);
    return Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(d.xpos + 3 * body) +
                           R * Eigen::Map<const Eigen::Vector3d>(anchor_B));
  };
  const Eigen::Vector3d p1 = anchor_W(closure.body1, closure.anchor1_B);
  const Eigen::Vector3d p2 = anchor_W(closure.body2, closure.anchor2_B);
  mj_jac(&m, &d, body1_anchor->data(), nullptr, p1.data(), closure.body1);
  mj_jac(&m, &d, body2_anchor->data(), nullptr, p2.data(), closure.body2);
}

const Eigen::VectorXd& Kinematics::InverseDynamics(const Eigen::Ref<const Eigen::VectorXd>& qacc,
                                                   Armature armature) {
  const mjModel& m = model_->mj();
  mjData& d = data_.mj();
  Eigen::Map<Eigen::VectorXd>(d.qacc, m.nv) = qacc;
  // mj_rne needs cinert and cdof (mj_comPos) and cvel and cdof_dot (mj_comVel): Update() left
  // them in d for this state.
  mj_rne(&m, &d, 1, generalized_force_.data());
  if (armature == Armature::kWithArmature) {
    generalized_force_ +=
        Eigen::Map<const Eigen::VectorXd>(m.dof_armature, m.nv).cwiseProduct(qacc);
  }
  return generalized_force_;
}

Eigen::Vector3d QuaternionError(const Eigen::Quaterniond& current_W,
                                const Eigen::Quaterniond& desired_W) {
  // Both quaternions describe the same rotation with either sign; take the desired one in the
  // hemisphere of the current one so the error is the short way round.
  Eigen::Quaterniond desired = desired_W;
  if (current_W.dot(desired) < 0.0) desired.coeffs() = -desired.coeffs();
  const double eta = current_W.w();
  const double eta_d = desired.w();
  const Eigen::Vector3d eps = current_W.vec();
  const Eigen::Vector3d eps_d = desired.vec();
  return eta_d * eps - eta * eps_d + eps_d.cross(eps);
}

double YawOf(const Eigen::Matrix3d& rotation_W) {
  return std::atan2(rotation_W(1, 0), rotation_W(0, 0));
}

}  // namespace lipwalk::robot
