#include "control/joint_output.h"

#include <algorithm>
#include <cmath>

namespace lipwalk::control {
namespace {

const JointGains& LegGains(const PdSettings& pd, int leg_joint) {
  switch (leg_joint) {
    case robot::kHipRoll: return pd.hip_roll;
    case robot::kHipYaw: return pd.hip_yaw;
    case robot::kHipPitch: return pd.hip_pitch;
    case robot::kKnee: return pd.knee;
    default: return pd.ankle;
  }
}

}  // namespace

JointOutput::JointOutput(const robot::RobotModel& model, const PdSettings& pd,
                         double control_period_s)
    : pd_(pd), period_s_(control_period_s) {
  for (int a = 0; a < kActuatorCount; ++a) {
    actuators_[a].joint = model.actuated(a);
    actuators_[a].gains = pd.arm;
  }
  for (robot::Side side : {robot::Side::kLeft, robot::Side::kRight}) {
    const int s = static_cast<int>(side);
    for (int j = 0; j < robot::kLegJointCount; ++j) {
      const int a = model.leg(side, static_cast<robot::LegJoint>(j)).actuator_id;
      actuators_[a].gains = LegGains(pd, j);
      actuators_[a].leg = s;
      actuators_[a].ankle = j == robot::kFootMotorA || j == robot::kFootMotorB;
      actuators_[a].knee = j == robot::kKnee;
    }
    ankles_[s] = {model.leg(side, robot::kFootMotorA).actuator_id,
                  model.leg(side, robot::kFootMotorB).actuator_id};
  }
}

void JointOutput::ResyncAnkle(robot::Side side, const JointVector& q_rad) {
  for (int a : ankles_[static_cast<int>(side)]) reference_rad_(a) = q_rad(a);
}

void JointOutput::IntegrateReference(const Eigen::VectorXd& qvel_desired, const JointVector& q_rad,
                                     bool stepping, robot::Side stance) {
  const double dt = period_s_;
  const double max_offset = pd_.max_reference_offset_rad;
  const bool all_measured = pd_.reference_integration == ReferenceIntegration::kMeasured;
  const bool loaded_measured =
      pd_.reference_integration == ReferenceIntegration::kMeasuredWhenLoaded;
  const int loaded_leg = stepping ? static_cast<int>(stance) : -2;  // -2: both legs loaded
  for (int a = 0; a < kActuatorCount; ++a) {
    const robot::JointIndex& joint = actuators_[a].joint;
    const int leg = actuators_[a].leg;
    const bool loaded = leg >= 0 && (loaded_leg == -2 || leg == loaded_leg);
    // Standing, the foot motors are what holds the CoM over the feet (no wind-up through them:
    // they drive the foot directly); following the measurement there would leave them only Kd.
    const bool holds_standing = actuators_[a].ankle && !stepping;
    const bool from_measured = all_measured || (loaded_measured && loaded && !holds_standing);
    const double base = from_measured ? q_rad(a) : reference_rad_(a);
    double reference = base + dt * qvel_desired(joint.dof_address);
    reference = std::clamp(reference, joint.position_min_rad, joint.position_max_rad);
    const double clamped = std::clamp(reference, q_rad(a) - max_offset, q_rad(a) + max_offset);
    if (clamped != reference) ++reference_clamps_;
    reference_rad_(a) = clamped;
  }
  // The stance ankle is limp; its reference stays on the measurement, in sync for the next swing.
  if (stepping) ResyncAnkle(stance, q_rad);
}

const TorqueCommand& JointOutput::Torques(const Eigen::VectorXd& qvel_desired,
                                          const JointVector& q_rad, const JointVector& qdot_radps,
                                          const Eigen::VectorXd& feedforward_Nm, bool stepping,
                                          robot::Side stance, double time_since_touchdown_s) {
  const int stance_leg = stepping ? static_cast<int>(stance) : -2;
  // Right after touchdown the Kd term reacts to the impact and kicks the new stance leg into its
  // torque limits; ramping Kd in over a few milliseconds removes the bounce.
  torque_.damping_commanded = pd_.damping_in_drive;
  const double kd_ramp = pd_.stance_kd_ramp_s > 0.0
                             ? std::min(1.0, time_since_touchdown_s / pd_.stance_kd_ramp_s)
                             : 1.0;
  for (int a = 0; a < kActuatorCount; ++a) {
    const Actuator& actuator = actuators_[a];
    const bool on_stance_leg = actuator.leg == stance_leg;
    if (on_stance_leg && actuator.ankle) {
      torque_.torque_Nm(a) = 0.0;
      torque_.damping_Nms_per_rad(a) = 0.0;
      torque_.velocity_target_radps(a) = 0.0;
      continue;
    }
    double kd = actuator.gains.kd_Nms_per_rad;
    if (on_stance_leg) kd *= actuator.knee ? kd_ramp * pd_.stance_knee_kd_scale : kd_ramp;
    const int dof = actuator.joint.dof_address;
    const double feedforward = feedforward_Nm(dof);
    const double stiffness_Nm = actuator.gains.kp_Nm_per_rad * (reference_rad_(a) - q_rad(a));
    // In the drives: the Kd up to the drive's limit; the rest acts on the measured rate, here.
    const double kd_drive =
        pd_.damping_in_drive ? std::min(kd, actuator.gains.drive_kd_max_Nms_per_rad) : 0.0;
    const double rate_error = qvel_desired(dof) - qdot_radps(a);
    const double tau = stiffness_Nm + (kd - kd_drive) * rate_error + feedforward;
    // Counted on the controller's part; a drive clamps the sum to its own limit.
    const double limit = actuator.joint.torque_limit_Nm;
    const double limited = std::clamp(tau, -limit, limit);
    if (limited != tau) ++torque_saturations_;
    torque_.torque_Nm(a) = limited;
    torque_.damping_Nms_per_rad(a) = kd_drive;
    torque_.velocity_target_radps(a) = pd_.damping_in_drive ? qvel_desired(dof) : 0.0;
  }
  return torque_;
}

const TorqueCommand& JointOutput::DampingTorques(const JointVector& qdot_radps) {
  const double kd = pd_.damping_mode_kd_Nms_per_rad;
  torque_.damping_commanded = pd_.damping_in_drive;
  for (int a = 0; a < kActuatorCount; ++a) {
    torque_.velocity_target_radps(a) = 0.0;
    if (pd_.damping_in_drive) {
      torque_.torque_Nm(a) = 0.0;
      torque_.damping_Nms_per_rad(a) = std::min(kd, actuators_[a].gains.drive_kd_max_Nms_per_rad);
      continue;
    }
    const double rate = qdot_radps(a);
    torque_.torque_Nm(a) = std::isfinite(rate) ? -kd * rate : 0.0;
    torque_.damping_Nms_per_rad(a) = 0.0;
  }
  return torque_;
}

}  // namespace lipwalk::control
