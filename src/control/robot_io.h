#pragma once
// What crosses the boundary between the controller and a robot, simulated or real: measurements
// in, motor commands out (torque, and optionally the drives' velocity target and damping). The
// measurement holds only what Digit's low-level API gives (motor encoders and torques, the raw IMU,
// and Agility's own base estimate, flagged as such): no foot switches and no simulator truth. Foot
// contact and the base's velocity are estimated on board (src/estimation); the simulator's truth
// reaches only the runner's judge and the log.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robot/robot_model.h"

namespace lipwalk::control {

inline constexpr int kActuatorCount = 20;  // 12 leg + 8 arm joints, in the model's actuator order
using JointVector = Eigen::Matrix<double, kActuatorCount, 1>;
// Passive joints with encoders (Digit v3: shin, tarsus, toe pitch, toe roll, heel spring per leg,
// the low-level API's order); entries beyond the model's passive_joint_count() stay zero.
inline constexpr int kPassiveJointCount = 10;
using PassiveVector = Eigen::Matrix<double, kPassiveJointCount, 1>;

struct Measurement {
  double time_s = 0.0;  // when the sample was taken (the robot's clock)
  JointVector joint_position_rad = JointVector::Zero();        // motor encoders, joint side
  JointVector joint_velocity_radps = JointVector::Zero();      // from the drives (differentiated)
  JointVector joint_torque_Nm = JointVector::Zero();           // as the drives report it
  PassiveVector passive_position_rad = PassiveVector::Zero();  // passive joint encoders
  PassiveVector passive_velocity_radps = PassiveVector::Zero();
  // The IMU (on the torso, axes = the torso's): its own orientation estimate (tilt from gravity,
  // heading integrated: it drifts), the gyro, and the accelerometer's specific force (a - g,
  // reads +9.81 up at rest), body frame.
  Eigen::Quaterniond imu_orientation_W = Eigen::Quaterniond::Identity();
  Eigen::Vector3d imu_angular_velocity_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d imu_linear_acceleration_B = Eigen::Vector3d::Zero();
  // The robot's own base estimate (Agility's estimator; base = torso origin), when the backend
  // has one. Used only with `estimator: robot`.
  bool base_estimate_valid = false;
  Eigen::Vector3d base_position_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_linear_velocity_W = Eigen::Vector3d::Zero();
};

// The measured joints into a generalized state: every motor and passive encoder's position and
// rate at its qpos / qvel address (the free joint and the unmeasured rods are left as they are).
inline void WriteMeasuredJoints(const robot::RobotModel& model, const Measurement& m,
                                Eigen::Ref<Eigen::VectorXd> qpos,
                                Eigen::Ref<Eigen::VectorXd> qvel) {
  for (int a = 0; a < kActuatorCount; ++a) {
    const robot::JointIndex& joint = model.actuated(a);
    qpos(joint.qpos_address) = m.joint_position_rad(a);
    qvel(joint.dof_address) = m.joint_velocity_radps(a);
  }
  for (int p = 0; p < model.passive_joint_count(); ++p) {
    const robot::JointIndex& joint = model.passive(p);
    qpos(joint.qpos_address) = m.passive_position_rad(p);
    qvel(joint.dof_address) = m.passive_velocity_radps(p);
  }
}

// Per motor, joint side (the backend divides by the gear): the low-level API's drive law, which
// the drive runs at its own rate on its own encoder, tau = torque + damping (velocity - qdot).
// Damping 0 (the default) is a plain torque command.
struct TorqueCommand {
  JointVector torque_Nm = JointVector::Zero();
  JointVector velocity_target_radps = JointVector::Zero();
  JointVector damping_Nms_per_rad = JointVector::Zero();
  // The controller's Kd is in the damping fields (a backend adds no damping of its own then,
  // even where it is 0: a limp ankle, a Kd ramping in after touchdown).
  bool damping_commanded = false;

  // The drive law's torque at the joint rate `qdot_radps` (the torque alone without
  // damping_commanded, as a backend sends it then).
  double DriveTorqueNm(int actuator, double qdot_radps) const {
    if (!damping_commanded) return torque_Nm(actuator);
    return torque_Nm(actuator) +
           damping_Nms_per_rad(actuator) * (velocity_target_radps(actuator) - qdot_radps);
  }
};

// A backend the walking loop talks to. MuJoCo implements it in src/sim; hardware would too.
class RobotInterface {
 public:
  virtual ~RobotInterface() = default;
  virtual const Measurement& Read() = 0;
  virtual void Write(const TorqueCommand& command) = 0;
};

}  // namespace lipwalk::control
