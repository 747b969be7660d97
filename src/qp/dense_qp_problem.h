#pragma once
// The data of one dense convex QP, held in place so that a caller (the IK) can refill it every
// tick without allocating:
//
//   minimize    1/2 x' H x + g' x
//   subject to  A_eq x = b_eq
//               lower <= x <= upper                (entries may be -inf / +inf)
//               c_lower <= C x <= c_upper          (entries may be -inf / +inf, equal allowed)
//
// The members are public plain data: a solver-neutral description, like a task's (J, e).

#include <Eigen/Dense>

namespace lipwalk::qp {

struct DenseQpProblem {
  DenseQpProblem() = default;
  DenseQpProblem(int num_variables, int num_equalities, int num_inequalities);

  // Sizes every member (this allocates) and resets it to the neutral problem: H = 0, g = 0, zero
  // equality rows with zero right-hand side, and every bound and general row at -inf / +inf.
  // Unused rows may be left that way: a general row with both sides infinite is ignored, and a
  // zero equality row with a zero right-hand side is a consistent redundant row, so a caller with
  // a varying number of rows can size the problem for the most it will ever need.
  void Resize(int num_variables, int num_equalities, int num_inequalities);

  int num_variables() const { return static_cast<int>(gradient.size()); }
  int num_equalities() const { return static_cast<int>(eq_rhs.size()); }
  int num_inequalities() const { return static_cast<int>(ineq_lower.size()); }

  // H, n x n, symmetric: the solver computes with its lower triangle (every entry must still be
  // finite).
  Eigen::MatrixXd hessian;
  // g, n.
  Eigen::VectorXd gradient;
  // A_eq (n_eq x n) and b_eq (n_eq).
  Eigen::MatrixXd eq_matrix;
  Eigen::VectorXd eq_rhs;
  // Bounds on x, n each. lower may be -inf, upper may be +inf.
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  // C (n_ineq x n) and its two-sided range: c_lower may be -inf, c_upper may be +inf.
  Eigen::MatrixXd ineq_matrix;
  Eigen::VectorXd ineq_lower;
  Eigen::VectorXd ineq_upper;
};

}  // namespace lipwalk::qp
