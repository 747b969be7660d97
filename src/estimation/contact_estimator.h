#pragma once
// Foot contact from the leg's load: Digit has no foot switches, so the ground force on each foot
// is estimated from the leg's measured joint torques. On the leg's six joints the equations of
// motion read  M qacc + c = tau + passive + J^T F;  with the base's acceleration from the
// accelerometer and the joints' from their differentiated (low-passed) rates, F is the
// least-squares solution of J^T F = ID(qacc) - tau - passive. Its vertical component against the
// robot's weight, with hysteresis, is the contact. What is left unmodelled (the joints'
// acceleration lag, friction) shows as a load on the swing leg of up to about its own weight:
// the thresholds sit above that and below a stance leg's load.

#include <Eigen/Core>
#include <array>

#include "control/robot_io.h"
#include "estimation/estimator_settings.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace lipwalk::estimation {

class ContactEstimator {
 public:
  ContactEstimator(const robot::RobotModel& model, const EstimatorSettings& settings);

  // `kinematics` updated with the measured state this tick; `base_acceleration_W`: the torso's
  // linear acceleration in W (accelerometer rotated, gravity added back); the joints'
  // accelerations in actuator order. No heap.
  void Update(robot::Kinematics& kinematics, const control::JointVector& torque_Nm,
              const Eigen::Vector3d& base_acceleration_W,
              const control::JointVector& joint_acceleration_radps2);
  // Starts both feet in contact or not (a robot standing, or held up).
  void Reset(bool in_contact);

  bool contact(robot::Side side) const { return contact_[static_cast<int>(side)]; }
  // Ground force on the foot (on the robot, W), and its vertical part / the robot's weight.
  const Eigen::Vector3d& force_W(robot::Side side) const {
    return force_W_[static_cast<int>(side)];
  }
  double load_fraction(robot::Side side) const {
    return force_W_[static_cast<int>(side)].z() / weight_N_;
  }

 private:
  const robot::RobotModel* model_;
  EstimatorSettings settings_;
  double weight_N_;
  Eigen::VectorXd qacc_;  // nv, allocated once
  std::array<Eigen::Vector3d, 2> force_W_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<bool, 2> contact_{true, true};
};

}  // namespace lipwalk::estimation
