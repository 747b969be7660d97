#include "estimation/contact_estimator.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace lipwalk::estimation {

ContactEstimator::ContactEstimator(const robot::RobotModel& model,
                                   const EstimatorSettings& settings)
    : model_(&model),
      settings_(settings),
      weight_N_(model.total_mass_kg() * std::abs(model.mj().opt.gravity[2])),
      qacc_(Eigen::VectorXd::Zero(model.nv())),
      unexplained_(Eigen::VectorXd::Zero(model.nv())),
      jacobian_a_(3, model.nv()),
      jacobian_b_(3, model.nv()) {
  if (model.closures().empty()) return;
  const mjModel& m = model.mj();
  // A body belongs to a leg if the leg's hip roll body is among its ancestors (or is it).
  auto in_leg = [&m](int body, int leg_root) {
    for (; body > 0; body = m.body_parentid[body]) {
      if (body == leg_root) return true;
    }
    return false;
  };
  for (robot::Side side : {robot::Side::kLeft, robot::Side::kRight}) {
    LegChain& chain = chains_[static_cast<int>(side)];
    const int root = m.jnt_bodyid[model.leg(side, robot::kHipRoll).joint_id];
    for (int v = 0; v < m.nv; ++v) {
      if (in_leg(m.dof_bodyid[v], root)) chain.dofs.push_back(v);
    }
    for (std::size_t k = 0; k < model.closures().size(); ++k) {
      if (in_leg(model.closures()[k].body1, root)) chain.closures.push_back(static_cast<int>(k));
    }
    const int rows = static_cast<int>(chain.dofs.size());
    const int unknowns = 3 + 3 * static_cast<int>(chain.closures.size());
    chain.rows = Eigen::MatrixXd::Zero(rows, unknowns);
    chain.residual = Eigen::VectorXd::Zero(rows);
    chain.normal = Eigen::MatrixXd::Identity(unknowns, unknowns);
    chain.rhs = Eigen::VectorXd::Zero(unknowns);
    chain.solution = Eigen::VectorXd::Zero(unknowns);
    // LDLT(size) leaves its status unset (UBSan on a copy): one factorization here sets it.
    chain.solver.compute(chain.normal);
  }
}

void ContactEstimator::SolveClosedChain(robot::Kinematics& kinematics, robot::Side side) {
  LegChain& chain = chains_[static_cast<int>(side)];
  const robot::Jacobian6& sole = kinematics.site_jacobian_W(model_->sole_site(side));
  for (std::size_t k = 0; k < chain.closures.size(); ++k) {
    kinematics.ClosureAnchorJacobians_W(model_->closures()[chain.closures[k]], &jacobian_a_,
                                        &jacobian_b_);
    for (std::size_t r = 0; r < chain.dofs.size(); ++r) {
      const int v = chain.dofs[r];
      chain.rows.block<1, 3>(static_cast<int>(r), 3 + 3 * static_cast<int>(k)) =
          (jacobian_a_.col(v) - jacobian_b_.col(v)).transpose();
    }
  }
  for (std::size_t r = 0; r < chain.dofs.size(); ++r) {
    const int v = chain.dofs[r];
    const int row = static_cast<int>(r);
    chain.rows.block<1, 3>(row, 0) = sole.block<3, 1>(0, v).transpose();
    chain.residual(row) = unexplained_(v);
  }
  chain.normal.noalias() = chain.rows.transpose() * chain.rows;
  chain.normal.diagonal().array() += 1e-6;
  chain.rhs.noalias() = chain.rows.transpose() * chain.residual;
  chain.solver.compute(chain.normal);
  chain.solution = chain.solver.solve(chain.rhs);
  force_W_[static_cast<int>(side)] = chain.solution.head<3>();
}

void ContactEstimator::Reset(bool in_contact) { contact_ = {in_contact, in_contact}; }

void ContactEstimator::Update(robot::Kinematics& kinematics, const control::JointVector& torque_Nm,
                              const Eigen::Vector3d& base_acceleration_W,
                              const control::JointVector& joint_acceleration_radps2,
                              const control::PassiveVector& passive_acceleration_radps2) {
  qacc_.setZero();
  qacc_.head<3>() = base_acceleration_W;
  for (int a = 0; a < control::kActuatorCount; ++a) {
    qacc_(model_->actuated(a).dof_address) = joint_acceleration_radps2(a);
  }
  for (int p = 0; p < model_->passive_joint_count(); ++p) {
    qacc_(model_->passive(p).dof_address) = passive_acceleration_radps2(p);
  }
  // With the rotors' inertia (armature): the drives' torque accelerates them too.
  const Eigen::VectorXd& inverse_dynamics =
      kinematics.InverseDynamics(qacc_, robot::Kinematics::Armature::kWithArmature);
  const Eigen::VectorXd& qvel = kinematics.qvel();
  const mjModel& m = model_->mj();
  // What the drives, the springs and the joint damping do not explain is the ground's (and, on
  // closed chains, the rods').
  unexplained_ = inverse_dynamics;
  for (int a = 0; a < control::kActuatorCount; ++a) {
    unexplained_(model_->actuated(a).dof_address) -= torque_Nm(a);
  }
  unexplained_ += Eigen::Map<const Eigen::VectorXd>(m.dof_damping, m.nv).cwiseProduct(qvel);
  for (const robot::JointIndex& spring : model_->springs()) {
    unexplained_(spring.dof_address) +=
        spring.stiffness_Nm_per_rad *
        (kinematics.qpos()(spring.qpos_address) - m.qpos_spring[spring.qpos_address]);
  }
  for (robot::Side side : {robot::Side::kLeft, robot::Side::kRight}) {
    const int s = static_cast<int>(side);
    if (!model_->closures().empty()) {
      SolveClosedChain(kinematics, side);
      UpdateContact(side);
      continue;
    }
    const robot::Jacobian6& jacobian = kinematics.site_jacobian_W(model_->sole_site(side));
    Eigen::Matrix<double, 3, robot::kLegJointCount> J;
    Eigen::Matrix<double, robot::kLegJointCount, 1> residual_Nm;
    for (int j = 0; j < robot::kLegJointCount; ++j) {
      const robot::JointIndex& joint = model_->leg(side, static_cast<robot::LegJoint>(j));
      const int dof = joint.dof_address;
      J.col(j) = jacobian.block<3, 1>(0, dof);
      residual_Nm(j) = unexplained_(dof);
    }
    // Damped least squares: a straight knee makes J J^T singular in the leg's axis.
    const Eigen::Matrix3d normal = J * J.transpose() + 1e-6 * Eigen::Matrix3d::Identity();
    force_W_[s] = normal.ldlt().solve(J * residual_Nm);
    UpdateContact(side);
  }
}

void ContactEstimator::UpdateContact(robot::Side side) {
  const int s = static_cast<int>(side);
  const double load = load_fraction(side);
  if (contact_[s] && load < settings_.contact_off_load_fraction) contact_[s] = false;
  if (!contact_[s] && load > settings_.contact_on_load_fraction) contact_[s] = true;
}

}  // namespace lipwalk::estimation
