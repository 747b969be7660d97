#pragma once
// Foot contact from the leg's load: Digit has no foot switches, so the ground force on each foot
// is estimated from the leg's measured joint torques. On the leg's six joints the equations of
// motion read  M qacc + c = tau + passive + J^T F;  with the base's acceleration from the
// accelerometer and the joints' from their differentiated (low-passed) rates, F is the
// least-squares solution of J^T F = ID(qacc) - tau - passive. Its vertical component against the
// robot's weight, with hysteresis, is the contact. What is left unmodelled (the joints'
// acceleration lag, friction) shows as a load on the swing leg of up to about its own weight:
// the thresholds sit above that and below a stance leg's load.
// On closed chains (Digit v3) the motor rows alone also carry the rods' forces: there every dof
// of the leg (motors, springs and other passive joints, the rods' balls) is a row, the springs'
// torques -k (q - q0) come from the passive encoders, and the unknowns are the ground force and
// the leg's closure forces (each closure's rows J_body1(p1) - J_body2(p2), as MuJoCo's).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <vector>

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
  // accelerations in actuator order, and the passive joints' (Digit v3: a spring unloading at
  // lift-off accelerates its light links; unmodelled, that reads as a load). No heap.
  void Update(
      robot::Kinematics& kinematics, const control::JointVector& torque_Nm,
      const Eigen::Vector3d& base_acceleration_W,
      const control::JointVector& joint_acceleration_radps2,
      const control::PassiveVector& passive_acceleration_radps2 = control::PassiveVector::Zero());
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
  // The closed-chain least squares of one leg, allocated at construction.
  struct LegChain {
    std::vector<int> dofs;      // every dof of the leg's subtree
    std::vector<int> closures;  // indices into RobotModel::closures() within the leg
    Eigen::MatrixXd rows;       // dofs x (3 + 3 closures): [J_sole | J_closures] transposed
    Eigen::VectorXd residual;   // dofs
    Eigen::MatrixXd normal;
    Eigen::VectorXd rhs;
    Eigen::VectorXd solution;  // the ground force (first 3), then the closures' forces
    Eigen::LDLT<Eigen::MatrixXd> solver;
  };
  void UpdateContact(robot::Side side);
  void SolveClosedChain(robot::Kinematics& kinematics, robot::Side side);

  Eigen::VectorXd qacc_;  // nv, allocated once
  std::array<LegChain, 2> chains_;
  // nv: what the drives, the springs and the joint damping do not explain (the ground's and
  // the rods' share), this tick.
  Eigen::VectorXd unexplained_;
  robot::Jacobian3 jacobian_a_;  // 3 x nv, a closure's anchor on body1
  robot::Jacobian3 jacobian_b_;  // and on body2
  std::array<Eigen::Vector3d, 2> force_W_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<bool, 2> contact_{true, true};
};

}  // namespace lipwalk::estimation
