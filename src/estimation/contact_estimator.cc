#include "estimation/contact_estimator.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace lipwalk::estimation {

ContactEstimator::ContactEstimator(const robot::RobotModel& model,
                                   const EstimatorSettings& settings)
    : model_(&model),
      settings_(settings),
      weight_N_(model.total_mass_kg() * std::abs(model.mj().opt.gravity[2])),
      qacc_(Eigen::VectorXd::Zero(model.nv())) {}

void ContactEstimator::Reset(bool in_contact) { contact_ = {in_contact, in_contact}; }

void ContactEstimator::Update(robot::Kinematics& kinematics, const control::JointVector& torque_Nm,
                              const Eigen::Vector3d& base_acceleration_W,
                              const control::JointVector& joint_acceleration_radps2) {
  qacc_.setZero();
  qacc_.head<3>() = base_acceleration_W;
  for (int a = 0; a < control::kActuatorCount; ++a) {
    qacc_(model_->actuated(a).dof_address) = joint_acceleration_radps2(a);
  }
  // With the rotors' inertia (armature): the drives' torque accelerates them too.
  const Eigen::VectorXd& inverse_dynamics =
      kinematics.InverseDynamics(qacc_, robot::Kinematics::Armature::kWithArmature);
  const Eigen::VectorXd& qvel = kinematics.qvel();
  const mjModel& m = model_->mj();
  for (robot::Side side : {robot::Side::kLeft, robot::Side::kRight}) {
    const robot::Jacobian6& jacobian = kinematics.site_jacobian_W(model_->sole_site(side));
    Eigen::Matrix<double, 3, robot::kLegJointCount> J;
    Eigen::Matrix<double, robot::kLegJointCount, 1> residual_Nm;
    for (int j = 0; j < robot::kLegJointCount; ++j) {
      const robot::JointIndex& joint = model_->leg(side, static_cast<robot::LegJoint>(j));
      const int dof = joint.dof_address;
      J.col(j) = jacobian.block<3, 1>(0, dof);
      // What the joint torques and the joint damping do not explain is the ground's.
      residual_Nm(j) =
          inverse_dynamics(dof) - torque_Nm(joint.actuator_id) + m.dof_damping[dof] * qvel(dof);
    }
    // Damped least squares: a straight knee makes J J^T singular in the leg's axis.
    const Eigen::Matrix3d normal = J * J.transpose() + 1e-6 * Eigen::Matrix3d::Identity();
    const int s = static_cast<int>(side);
    force_W_[s] = normal.ldlt().solve(J * residual_Nm);
    const double load = load_fraction(side);
    if (contact_[s] && load < settings_.contact_off_load_fraction) contact_[s] = false;
    if (!contact_[s] && load > settings_.contact_on_load_fraction) contact_[s] = true;
  }
}

}  // namespace lipwalk::estimation
