#pragma once
// What crosses the boundary between the controller and a robot, simulated or real: measurements
// in, joint torques out. The measurement holds only what a real Digit-like robot measures or
// estimates on board. The simulator backend fills the base estimate from MuJoCo's true state
// where hardware would run a state estimator (see README, "What is simulated").

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lipwalk::control {

inline constexpr int kActuatorCount = 20;  // 12 leg + 8 arm joints, in the model's actuator order
using JointVector = Eigen::Matrix<double, kActuatorCount, 1>;
// Passive joints with encoders (Digit v3: shin, tarsus, toe pitch, toe roll, heel spring per leg,
// the low-level API's order); entries beyond the model's passive_joint_count() stay zero.
inline constexpr int kPassiveJointCount = 10;
using PassiveVector = Eigen::Matrix<double, kPassiveJointCount, 1>;

struct Measurement {
  double time_s = 0.0;
  JointVector joint_position_rad = JointVector::Zero();        // encoders
  JointVector joint_velocity_radps = JointVector::Zero();      // differentiated encoders
  PassiveVector passive_position_rad = PassiveVector::Zero();  // passive encoders
  PassiveVector passive_velocity_radps = PassiveVector::Zero();
  Eigen::Quaterniond imu_orientation_W = Eigen::Quaterniond::Identity();  // torso, from the IMU
  Eigen::Vector3d imu_angular_velocity_B = Eigen::Vector3d::Zero();       // gyro, torso frame
  // State-estimator outputs (base = torso origin). On hardware: leg odometry fused with the IMU.
  Eigen::Vector3d base_position_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_linear_velocity_W = Eigen::Vector3d::Zero();
  bool foot_contact[2] = {true, true};  // left, right: foot switches / contact estimate
};

struct TorqueCommand {
  JointVector torque_Nm = JointVector::Zero();  // joint side (the backend divides by the gear)
};

// A backend the walking loop talks to. MuJoCo implements it in src/sim; hardware would too.
class RobotInterface {
 public:
  virtual ~RobotInterface() = default;
  virtual const Measurement& Read() = 0;
  virtual void Write(const TorqueCommand& command) = 0;
};

}  // namespace lipwalk::control
