#pragma once
// One hard constraint of the QP inverse kinematics on qdot, for the current kinematics:
//
//   equality rows     A qdot = b                 (equality_rows() rows: contacts, loop closures,
//                                                 passive joints)
//   inequality rows   c_lower <= C qdot <= c_upper  (inequality_rows() rows)
//   bounds            lower <= qdot <= upper     (has_bounds(): joint position/velocity limits)
//
// Row counts are fixed at construction; IkSolver (ik/ik_solver.h) stacks the rows of every
// constraint it is given, in order, into one qp::DenseQpProblem. Bounds are intersected, over
// the bound constraints, from an unbounded start.
//
// Equality constraints that fix single qvel coordinates report them (pinned_dofs): a bound on
// such a coordinate could contradict the equality (an empty feasible set), so bound
// constraints are told which coordinates are pinned and leave them alone.
//
// As for tasks (ik/task.h), equality and inequality rows come with the quantity they
// differentiate (Value, ValueDifference), for the Jacobian tests.
//
// Real time: the Compute functions and the setters allocate nothing.

#include <string>

#include <Eigen/Core>

#include "robot/kinematics.h"

namespace lipwalk::ik {

class Constraint {
 public:
  virtual ~Constraint() = default;
  Constraint(const Constraint&) = delete;
  Constraint& operator=(const Constraint&) = delete;

  const std::string& name() const { return name_; }
  int equality_rows() const { return equality_rows_; }
  int inequality_rows() const { return inequality_rows_; }
  bool has_bounds() const { return has_bounds_; }

  // A and b: `matrix` is (equality_rows x nv), column-major like the QP's A_eq. The default
  // (no equality rows) does nothing.
  virtual void ComputeEqualities(robot::Kinematics& kinematics, Eigen::Ref<Eigen::MatrixXd> matrix,
                                 Eigen::Ref<Eigen::VectorXd> rhs);
  // qvel coordinates that the equality rows fix on their own (qdot_j = b).
  virtual int pinned_dof_count() const { return 0; }
  virtual int pinned_dof(int /*index*/) const { return -1; }

  // C, c_lower, c_upper: (inequality_rows x nv) and two vectors. Default: nothing.
  virtual void ComputeInequalities(robot::Kinematics& kinematics,
                                   const Eigen::Ref<const Eigen::VectorXd>& qpos_reference,
                                   Eigen::Ref<Eigen::MatrixXd> matrix,
                                   Eigen::Ref<Eigen::VectorXd> lower,
                                   Eigen::Ref<Eigen::VectorXd> upper);

  // Intersects [lower, upper] (nv each) with this constraint's bounds. `pinned` (nv, nonzero
  // where an equality fixes the coordinate) must be left unbounded. `qpos_reference` is the
  // configuration q_d = q_ref + dt qdot is integrated from. Default: nothing.
  virtual void ComputeBounds(robot::Kinematics& kinematics,
                             const Eigen::Ref<const Eigen::VectorXd>& qpos_reference,
                             const char* pinned, Eigen::Ref<Eigen::VectorXd> lower,
                             Eigen::Ref<Eigen::VectorXd> upper);

  // The quantity the equality rows (then the inequality rows) differentiate, for the tests;
  // value_size() is 0 for a bounds-only constraint.
  virtual int value_size() const { return equality_rows_ + inequality_rows_; }
  virtual void Value(const robot::Kinematics& kinematics, Eigen::Ref<Eigen::VectorXd> value) const;
  virtual void ValueDifference(const Eigen::Ref<const Eigen::VectorXd>& to,
                               const Eigen::Ref<const Eigen::VectorXd>& from,
                               Eigen::Ref<Eigen::VectorXd> difference) const;

 protected:
  Constraint(std::string name, int equality_rows, int inequality_rows, bool has_bounds);

 private:
  std::string name_;
  int equality_rows_;
  int inequality_rows_;
  bool has_bounds_;
};

}  // namespace lipwalk::ik
