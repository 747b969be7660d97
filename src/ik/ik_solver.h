#pragma once
// The generic QP inverse kinematics: the list of tasks (ik/task.h) and constraints
// (ik/constraint.h) it is given, stacked every tick into one qp::DenseQpProblem and solved for
// the generalized velocity qdot (floating base included):
//
//   min  sum over dense tasks    |sqrt(w) (J qdot - v)|^2      H = A'A, g = -A'b (stacked rows)
//      + sum over coordinate tasks  w_r (qdot_{dof r} - v_r)^2   on the diagonal of H, in g
//   s.t. the equality rows, inequality rows and bounds of the constraints, in the order added.
//
// The objective is that times 1/2 (the constant dropped). Dense rows of weight <= 0 are left
// out; coordinate rows always enter (a zero weight adds nothing).
//
// Use: construct, Add the tasks and constraints (the solver keeps pointers, not copies: they
// must outlive it, and their targets may be changed between solves), Finalize() once (this
// allocates every buffer and the QP solver for exactly those rows), then Solve() every tick.
// Solve() allocates nothing; the QP is warm started from the previous solve.
//
// Base elimination (set_eliminate_base(true) before Finalize()): the first constraint's first 6
// equality rows E_b qdot_b + E_j qdot_j = b (a foot contact; E_b is the 6 x 6 block of the
// floating base's qvel coordinates 0..5, invertible for a rigid contact) are solved for the base,
// qdot_b = E_b^-1 (b - E_j qdot_j), and substituted into everything else: the QP is then the same
// problem in the joint velocities qdot_j only (nv - 6 variables, 6 equalities fewer), whose
// solution solution() expands back to all nv coordinates. problem() is that reduced QP. The base
// must be unbounded (a finite bound on a base coordinate gives kInvalidInput).
//
// Equality elimination (set_eliminate_equalities(true), with the base eliminated): the other
// equality rows (pinned coordinates, loop closures, a second contact) are solved for as many
// dependent joint coordinates (qp/equality_elimination.h), and the QP is the same problem in
// the independent ones, without equality rows: on Digit v3 24 variables instead of 48 with 24
// equality rows. An equality set without full row rank gives kInvalidInput.

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "ik/constraint.h"
#include "ik/task.h"
#include "qp/dense_qp.h"
#include "qp/equality_elimination.h"
#include "robot/kinematics.h"

namespace lipwalk::ik {

class IkSolver {
 public:
  IkSolver(int nv, const qp::QpOptions& options = qp::QpOptions());
  IkSolver(const IkSolver&) = delete;
  IkSolver& operator=(const IkSolver&) = delete;
  // Moving keeps the pointers to the tasks and constraints (they do not move).
  IkSolver(IkSolver&&) noexcept = default;
  IkSolver& operator=(IkSolver&&) noexcept = default;

  // Registration, before Finalize() (std::logic_error after). Not owned; null is an error.
  void AddTask(Task* task);
  void AddConstraint(Constraint* constraint);
  void set_eliminate_base(bool eliminate);
  bool eliminate_base() const { return eliminate_base_; }
  void set_eliminate_equalities(bool eliminate);
  bool eliminate_equalities() const { return eliminate_equalities_; }
  void Finalize();
  bool finalized() const { return qp_solver_ != nullptr; }

  // Fills problem() for the kinematics (updated with the measured state) and the reference
  // configuration q_ref that bound constraints integrate from, then solves it. The solution
  // is valid when the status is kSolved.
  qp::QpResult Solve(robot::Kinematics& kinematics,
                     const Eigen::Ref<const Eigen::VectorXd>& qpos_reference);
  // Only the first half of Solve(): fills problem().
  void Build(robot::Kinematics& kinematics,
             const Eigen::Ref<const Eigen::VectorXd>& qpos_reference);

  // All nv coordinates (the base expanded from the joints when it is eliminated).
  const Eigen::VectorXd& solution() const {
    return eliminate_base_ ? full_solution_ : qp_solver_->solution();
  }
  // The QP solved: in the joint velocities (qvel coordinates 6..nv-1) when the base is
  // eliminated, in the independent ones among them when the equalities are too.
  const qp::DenseQpProblem& problem() const { return problem_; }
  qp::DenseQpSolver& qp_solver() { return *qp_solver_; }
  const std::vector<Task*>& tasks() const { return tasks_; }
  const std::vector<Constraint*>& constraints() const { return constraints_; }
  // Dense task rows entering the last problem (after leaving out zero weights).
  int task_row_count() const { return task_row_count_; }

 private:
  void RequireOpen() const;
  // The dense tasks' rows (sqrt(w) scaled, zero weights left out) into task_rows_; their count.
  int StackDenseTasks(robot::Kinematics& kinematics);
  // The stacking of Build() for the eliminated base (see the header comment).
  void BuildReduced(robot::Kinematics& kinematics,
                    const Eigen::Ref<const Eigen::VectorXd>& qpos_reference);

  int nv_;
  qp::QpOptions options_;
  std::vector<Task*> tasks_;
  std::vector<Constraint*> constraints_;
  // Row-major like MuJoCo's Jacobians, so that a task writes them in place; sqrt(w) scaled.
  RowMajorMatrix task_rows_;
  Eigen::VectorXd task_targets_;
  Eigen::VectorXd coordinate_targets_;  // v of one coordinate task at a time
  int task_row_count_ = 0;
  std::vector<char> pinned_;  // by qvel coordinate: fixed by an equality
  qp::DenseQpProblem problem_;
  std::unique_ptr<qp::DenseQpSolver> qp_solver_;

  // Base elimination: the constraints' rows over all nv coordinates, then mapped.
  static constexpr int kBaseDofs = 6;
  using BaseMatrix = Eigen::Matrix<double, kBaseDofs, kBaseDofs>;
  bool eliminate_base_ = false;
  bool base_bounded_ = false;  // the last Build() found a finite bound on a base coordinate
  Eigen::MatrixXd full_eq_matrix_;
  Eigen::VectorXd full_eq_rhs_;
  Eigen::MatrixXd full_ineq_matrix_;
  Eigen::VectorXd full_lower_;
  Eigen::VectorXd full_upper_;
  Eigen::PartialPivLU<BaseMatrix> base_lu_;
  // qdot_b = base_map_ qdot_j + base_offset_.
  Eigen::Matrix<double, kBaseDofs, Eigen::Dynamic> base_map_;
  Eigen::Matrix<double, kBaseDofs, 1> base_offset_;
  // The problem on qdot_j: dense task rows and base coordinate rows, the joints' coordinate
  // terms on the diagonal, the remaining equalities.
  qp::LeastSquaresQp joint_problem_;
  Eigen::VectorXd full_solution_;

  // Equality elimination (null when off, or when no equality row is left after the base).
  bool eliminate_equalities_ = false;
  std::unique_ptr<qp::EqualityElimination> elimination_;
  bool elimination_failed_ = false;  // the last Build() found the equalities rank deficient
  Eigen::VectorXd joint_solution_;
};

}  // namespace lipwalk::ik
