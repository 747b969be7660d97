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

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "ik/constraint.h"
#include "ik/task.h"
#include "qp/dense_qp.h"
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

  const Eigen::VectorXd& solution() const { return qp_solver_->solution(); }
  const qp::DenseQpProblem& problem() const { return problem_; }
  qp::DenseQpSolver& qp_solver() { return *qp_solver_; }
  const std::vector<Task*>& tasks() const { return tasks_; }
  const std::vector<Constraint*>& constraints() const { return constraints_; }
  // Dense task rows entering the last problem (after leaving out zero weights).
  int task_row_count() const { return task_row_count_; }

 private:
  void RequireOpen() const;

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
};

}  // namespace lipwalk::ik
