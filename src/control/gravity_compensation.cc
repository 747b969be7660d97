#include "control/gravity_compensation.h"

#include <algorithm>
#include <cmath>

namespace lipwalk::control {
namespace {

using robot::Side;

// Tikhonov weight on the closure forces (N^2 per N^2 of residual): keeps the least squares
// defined when a rod's row is momentarily unloaded; small against rows of order 1.
constexpr double kClosureForceDamping = 1e-8;

}  // namespace

GravityCompensation::GravityCompensation(const robot::RobotModel& model)
    : model_(&model),
      residual_(Eigen::VectorXd::Zero(model.nv())),
      torque_(Eigen::VectorXd::Zero(model.nv())),
      solver_(3 * static_cast<int>(model.closures().size())),
      point_jacobian_a_(3, model.nv()),
      point_jacobian_b_(3, model.nv()) {
  const mjModel& m = model.mj();
  std::vector<char> is_motor(m.nv, 0);
  for (int a = 0; a < model.nu(); ++a) is_motor[model.actuated(a).dof_address] = 1;
  for (int v = 0; v < m.nv; ++v) {
    if (m.jnt_type[m.dof_jntid[v]] == mjJNT_FREE) continue;
    (is_motor[v] ? motor_dofs_ : passive_dofs_).push_back(v);
  }
  const int closure_rows = 3 * static_cast<int>(model.closures().size());
  closure_transpose_ = Eigen::MatrixXd::Zero(m.nv, closure_rows);
  // The passive dofs and, in single support, the stance foot's two motors.
  passive_rows_ = Eigen::MatrixXd::Zero(static_cast<int>(passive_dofs_.size()) + 2, closure_rows);
  passive_rhs_ = Eigen::VectorXd::Zero(passive_rows_.rows());
  normal_matrix_ = Eigen::MatrixXd::Zero(closure_rows, closure_rows);
  lambda_ = Eigen::VectorXd::Zero(closure_rows);
  normal_rhs_ = Eigen::VectorXd::Zero(closure_rows);
  // LDLT(size) leaves its status unset, and moving or copying the solver reads it (UBSan): one
  // factorization here sets it.
  solver_.compute(Eigen::MatrixXd::Identity(closure_rows, closure_rows));
}

const Eigen::VectorXd& GravityCompensation::Compute(
    robot::Kinematics& kinematics, const Eigen::Ref<const Eigen::VectorXd>& qacc_desired,
    bool double_support, Side stance, double support_scale) {
  const mjModel& m = model_->mj();
  residual_ = kinematics.InverseDynamics(qacc_desired);
  // The springs carry their share: tau_spring = -k (q - q_spring) acts on the joint already.
  for (const robot::JointIndex& spring : model_->springs()) {
    residual_(spring.dof_address) +=
        spring.stiffness_Nm_per_rad *
        (kinematics.qpos()(spring.qpos_address) - m.qpos_spring[spring.qpos_address]);
  }
  // The ground's force through the sole(s), along the sole-to-CoM line, the weight in all.
  const Eigen::Vector3d com_W = kinematics.com_position_W();
  const double weight_N = support_scale * model_->total_mass_kg() * -m.opt.gravity[2];
  auto apply_sole_force = [&](Side side, double share) {
    const int site = model_->sole_site(side);
    const Eigen::Vector3d sole_W = kinematics.site_pose(site).position_W;
    const double height_m = std::max(com_W.z() - sole_W.z(), 0.1);
    const Eigen::Vector3d force_W = share * weight_N / height_m * (com_W - sole_W);
    residual_.noalias() -= kinematics.site_jacobian_W(site).topRows<3>().transpose() * force_W;
  };
  if (double_support) {
    const Eigen::Vector3d left_W = kinematics.site_pose(model_->sole_site(Side::kLeft)).position_W;
    const Eigen::Vector3d right_W =
        kinematics.site_pose(model_->sole_site(Side::kRight)).position_W;
    const Eigen::Vector2d between = (right_W - left_W).head<2>();
    const double length_sq = std::max(between.squaredNorm(), 1e-6);
    const double to_right =
        std::clamp((com_W - left_W).head<2>().dot(between) / length_sq, 0.0, 1.0);
    apply_sole_force(Side::kLeft, 1.0 - to_right);
    apply_sole_force(Side::kRight, to_right);
  } else {
    apply_sole_force(stance, 1.0);
  }
  torque_.setZero();
  const std::vector<robot::LoopClosure>& closures = model_->closures();
  if (!closures.empty()) {
    for (std::size_t k = 0; k < closures.size(); ++k) {
      kinematics.ClosureAnchorJacobians_W(closures[k], &point_jacobian_a_, &point_jacobian_b_);
      closure_transpose_.middleCols<3>(3 * static_cast<int>(k)) =
          (point_jacobian_a_ - point_jacobian_b_).transpose();
    }
    int row = 0;
    for (int v : passive_dofs_) {
      passive_rows_.row(row) = closure_transpose_.row(v);
      passive_rhs_(row) = residual_(v);
      ++row;
    }
    // The limp stance foot motors are passive too; in double support their rows stay empty.
    for (robot::LegJoint j : {robot::kFootMotorA, robot::kFootMotorB}) {
      const int v = model_->leg(stance, j).dof_address;
      if (double_support) {
        passive_rows_.row(row).setZero();
        passive_rhs_(row) = 0.0;
      } else {
        passive_rows_.row(row) = closure_transpose_.row(v);
        passive_rhs_(row) = residual_(v);
      }
      ++row;
    }
    normal_matrix_.noalias() = passive_rows_.transpose() * passive_rows_;
    normal_matrix_.diagonal().array() += kClosureForceDamping;
    solver_.compute(normal_matrix_);
    normal_rhs_.noalias() = passive_rows_.transpose() * passive_rhs_;
    lambda_ = solver_.solve(normal_rhs_);
    residual_.noalias() -= closure_transpose_ * lambda_;
  }
  for (int v : motor_dofs_) torque_(v) = residual_(v);
  if (!double_support) {
    for (robot::LegJoint j : {robot::kFootMotorA, robot::kFootMotorB}) {
      torque_(model_->leg(stance, j).dof_address) = 0.0;
    }
  }
  return torque_;
}

}  // namespace lipwalk::control
