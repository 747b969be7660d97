#include "ik/joint_limit_constraint.h"

#include <algorithm>

#include "common/error.h"

namespace lipwalk::ik {

JointLimitConstraint::JointLimitConstraint(const robot::RobotModel& model, double dt_s)
    : Constraint("joint_limits", 0, 0, true), model_(&model), dt_s_(dt_s) {
  if (!(dt_s > 0.0)) throw InputError("ik: dt_s must be positive");
}

void JointLimitConstraint::ComputeBounds(robot::Kinematics& /*kinematics*/,
                                         const Eigen::Ref<const Eigen::VectorXd>& qpos_reference,
                                         const char* pinned, Eigen::Ref<Eigen::VectorXd> lower,
                                         Eigen::Ref<Eigen::VectorXd> upper) {
  const double dt = dt_s_;
  for (int a = 0; a < model_->nu(); ++a) {
    const robot::JointIndex& joint = model_->actuated(a);
    const int dof = joint.dof_address;
    if (pinned[dof]) continue;
    const double q = qpos_reference(joint.qpos_address);
    double low = std::max(-joint.velocity_limit_radps, (joint.position_min_rad - q) / dt);
    double high = std::min(joint.velocity_limit_radps, (joint.position_max_rad - q) / dt);
    if (low > high) {
      if (q < joint.position_min_rad) {
        low = high = std::min(joint.velocity_limit_radps, (joint.position_min_rad - q) / dt);
      } else {
        low = high = std::max(-joint.velocity_limit_radps, (joint.position_max_rad - q) / dt);
      }
    }
    // Intersected with what other constraints set; a NaN reference stays NaN (std::max and
    // std::min return their first argument when the comparison fails), so the QP rejects it.
    lower(dof) = std::max(low, lower(dof));
    upper(dof) = std::min(high, upper(dof));
  }
}

}  // namespace lipwalk::ik
