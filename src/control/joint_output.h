#pragma once
// Stage 7 of the controller (after the IK): joint references and torques. The IK's qdot_d is
// integrated into q_d (from the previous reference or the measurement), kept within the joint
// limits and max_reference_offset_rad of the measurement (clamps counted). Torques are PD on
// (q_d - q, qdot_d - qdot) plus the swing leg's feed-forward, within the motor limits
// (saturations counted); with `damping_in_drive` the D part goes to the drives as a velocity
// target and a damping instead of into the torque. While stepping the stance ankle is limp, exactly
// zero torque: the paper's underactuated walking; the new stance leg's Kd ramps in after touchdown.

#include <array>

#include <Eigen/Core>

#include "control/robot_io.h"
#include "control/walking_settings.h"
#include "robot/robot_model.h"

namespace lipwalk::control {

class JointOutput {
 public:
  JointOutput(const robot::RobotModel& model, const PdSettings& pd, double control_period_s);

  // The reference restarts at the measurement.
  void Reset(const JointVector& q_rad) { reference_rad_ = q_rad; }
  // A leg starts swinging: its ankle, limp until now, restarts its reference from where it is.
  void ResyncAnkle(robot::Side side, const JointVector& q_rad);
  void IntegrateReference(const Eigen::VectorXd& qvel_desired, const JointVector& q_rad,
                          bool stepping, robot::Side stance);
  // `feedforward_Nm` (nv) is added on every actuated joint but the limp stance ankle.
  const TorqueCommand& Torques(const Eigen::VectorXd& qvel_desired, const JointVector& q_rad,
                               const JointVector& qdot_radps, const Eigen::VectorXd& feedforward_Nm,
                               bool stepping, robot::Side stance, double time_since_touchdown_s);
  // Joint damping only (fall, fault): in the controller a joint whose rate is not finite gets
  // zero; in the drives (damping_in_drive) the drive damps on its own encoder, within
  // drive_kd_max.
  const TorqueCommand& DampingTorques(const JointVector& qdot_radps);

  const TorqueCommand& torque() const { return torque_; }
  const JointVector& reference_rad() const { return reference_rad_; }
  int reference_clamps() const { return reference_clamps_; }
  int torque_saturations() const { return torque_saturations_; }

 private:
  struct Actuator {
    robot::JointIndex joint;
    JointGains gains;
    int leg = -1;  // 0 left, 1 right, -1 not a leg joint
    bool ankle = false;
    bool knee = false;
  };

  PdSettings pd_;
  double period_s_;
  std::array<Actuator, kActuatorCount> actuators_{};
  std::array<std::array<int, 2>, 2> ankles_{};  // [side][pitch, roll] actuator ids
  JointVector reference_rad_ = JointVector::Zero();
  TorqueCommand torque_;
  int reference_clamps_ = 0;
  int torque_saturations_ = 0;
};

}  // namespace lipwalk::control
