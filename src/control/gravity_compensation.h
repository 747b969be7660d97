#pragma once
// Stage 7a of the controller (beside the joint PD): the motor torques that hold the measured
// configuration against gravity and give the IK's acceleration, so that the PD only corrects; for
// any robot the RobotModel describes (digit_like's open chains, Digit v3's closed chains and
// springs):
//
//   S' tau + J_c' F + J_eq' lambda = M(q) qacc_d + c(q, qdot) - tau_spring(q)
//
// M qacc_d + c: MuJoCo's inverse dynamics of the open tree (mj_rne) at the desired acceleration
// (zero: gravity and Coriolis only). F: the force the
// ground puts through the stance sole, the whole weight along the line from the sole to the CoM
// (the LIP's leg force: no moment at a limp ankle); in double support split between the soles by
// where the CoM is between them. lambda: the closures' forces (Digit v3's rods), the least-squares
// solution of the rows of the passive dofs (passive hinges, rod balls and the limp stance foot
// motors), which no motor can drive. tau: what remains on the motor rows (zero on the limp ones).
// The floating base's rows are left out: their residual is the body's acceleration, the LIP's
// business. Everything is allocated at construction; Compute() does not allocate.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace lipwalk::control {

class GravityCompensation {
 public:
  explicit GravityCompensation(const robot::RobotModel& model);

  // For the state of the last kinematics.Update() and the generalized acceleration `qacc_desired`
  // (nv; zero: gravity and Coriolis only, the quasi-static torques). Returns nv entries, nonzero
  // on motor dofs only; overwritten by the next call. `support_scale` multiplies the ground's
  // force: (g + a_z) / g for a desired vertical CoM acceleration a_z (1: just the weight).
  const Eigen::VectorXd& Compute(robot::Kinematics& kinematics,
                                 const Eigen::Ref<const Eigen::VectorXd>& qacc_desired,
                                 bool double_support, robot::Side stance,
                                 double support_scale = 1.0);

 private:
  const robot::RobotModel* model_;
  std::vector<int> passive_dofs_;  // every dof neither free joint nor motor
  std::vector<int> motor_dofs_;
  Eigen::VectorXd residual_;           // nv: right-hand side minus the contact term
  Eigen::VectorXd torque_;             // nv: the result
  Eigen::MatrixXd closure_transpose_;  // nv x 3 n_closures: J_eq'
  Eigen::MatrixXd passive_rows_;       // rows of J_eq' on the passive dofs (and limp motors)
  Eigen::VectorXd passive_rhs_;
  Eigen::MatrixXd normal_matrix_;
  Eigen::VectorXd normal_rhs_;
  Eigen::VectorXd lambda_;
  Eigen::LDLT<Eigen::MatrixXd> solver_;
  robot::Jacobian3 point_jacobian_a_;
  robot::Jacobian3 point_jacobian_b_;
};

}  // namespace lipwalk::control
