#include "ik/ik_solver.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace lipwalk::ik {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

IkSolver::IkSolver(int nv, const qp::QpOptions& options) : nv_(nv), options_(options) {
  if (nv <= 0) throw std::invalid_argument("IkSolver: nv must be positive");
}

void IkSolver::RequireOpen() const {
  if (finalized()) throw std::logic_error("IkSolver: Add after Finalize()");
}

void IkSolver::AddTask(Task* task) {
  RequireOpen();
  if (task == nullptr) throw std::invalid_argument("IkSolver::AddTask: null task");
  tasks_.push_back(task);
}

void IkSolver::AddConstraint(Constraint* constraint) {
  RequireOpen();
  if (constraint == nullptr) throw std::invalid_argument("IkSolver::AddConstraint: null");
  constraints_.push_back(constraint);
}

void IkSolver::Finalize() {
  RequireOpen();
  int dense_rows = 0;
  int coordinate_rows = 0;
  for (const Task* task : tasks_) {
    (task->is_coordinate_task() ? coordinate_rows : dense_rows) += task->rows();
  }
  int equalities = 0;
  int inequalities = 0;
  for (const Constraint* constraint : constraints_) {
    equalities += constraint->equality_rows();
    inequalities += constraint->inequality_rows();
  }
  task_rows_.setZero(dense_rows, nv_);
  task_targets_.setZero(dense_rows);
  coordinate_targets_.setZero(coordinate_rows);
  pinned_.assign(nv_, 0);
  problem_.Resize(nv_, equalities, inequalities);
  qp_solver_ = std::make_unique<qp::DenseQpSolver>(nv_, equalities, inequalities, options_);
}

void IkSolver::Build(robot::Kinematics& kinematics,
                     const Eigen::Ref<const Eigen::VectorXd>& qpos_reference) {
  if (!finalized()) throw std::logic_error("IkSolver: Solve before Finalize()");
  qp::DenseQpProblem& problem = problem_;

  // --- Dense tasks: J and v written in place, then each kept row scaled by sqrt(w) ----------
  int count = 0;
  for (Task* task : tasks_) {
    if (task->is_coordinate_task()) continue;
    const int rows = task->rows();
    bool any_weight = false;
    for (int row = 0; row < rows; ++row) any_weight = any_weight || task->weight(row) > 0.0;
    if (!any_weight) continue;
    task->Compute(kinematics, task_rows_.middleRows(count, rows),
                  task_targets_.segment(count, rows));
    const int first = count;
    for (int row = 0; row < rows; ++row) {
      const double weight = task->weight(row);
      if (!(weight > 0.0)) continue;
      if (count != first + row) {  // close the gap of a left-out row
        task_rows_.row(count) = task_rows_.row(first + row);
        task_targets_(count) = task_targets_(first + row);
      }
      const double scale = std::sqrt(weight);
      task_rows_.row(count) *= scale;
      task_targets_(count) *= scale;
      ++count;
    }
  }
  task_row_count_ = count;
  const auto rows = task_rows_.topRows(count);
  problem.hessian.noalias() = rows.transpose() * rows;
  // Product first, sign after: negating the product expression would evaluate it into a heap
  // temporary.
  problem.gradient.noalias() = rows.transpose() * task_targets_.head(count);
  problem.gradient *= -1.0;

  // --- Coordinate tasks: on the diagonal ---------------------------------------------------
  for (Task* task : tasks_) {
    if (!task->is_coordinate_task()) continue;
    const int rows = task->rows();
    Eigen::Ref<Eigen::VectorXd> target = coordinate_targets_.head(rows);
    task->ComputeTargetVelocity(kinematics, target);
    for (int row = 0; row < rows; ++row) {
      const int dof = task->coordinate_dof(row);
      const double weight = task->weight(row);
      problem.hessian(dof, dof) += weight;
      problem.gradient(dof) -= weight * target(row);
    }
  }

  // --- Constraints ---------------------------------------------------------------------------
  int equality = 0;
  int inequality = 0;
  for (char& pinned : pinned_) pinned = 0;
  for (Constraint* constraint : constraints_) {
    const int eq_rows = constraint->equality_rows();
    if (eq_rows > 0) {
      constraint->ComputeEqualities(kinematics, problem.eq_matrix.middleRows(equality, eq_rows),
                                    problem.eq_rhs.segment(equality, eq_rows));
      equality += eq_rows;
    }
    for (int k = 0; k < constraint->pinned_dof_count(); ++k) {
      pinned_[constraint->pinned_dof(k)] = 1;
    }
    const int ineq_rows = constraint->inequality_rows();
    if (ineq_rows > 0) {
      constraint->ComputeInequalities(kinematics, qpos_reference,
                                      problem.ineq_matrix.middleRows(inequality, ineq_rows),
                                      problem.ineq_lower.segment(inequality, ineq_rows),
                                      problem.ineq_upper.segment(inequality, ineq_rows));
      inequality += ineq_rows;
    }
  }
  problem.lower.setConstant(-kInfinity);  // what no bound constraint limits: the base
  problem.upper.setConstant(kInfinity);
  for (Constraint* constraint : constraints_) {
    if (constraint->has_bounds()) {
      constraint->ComputeBounds(kinematics, qpos_reference, pinned_.data(), problem.lower,
                                problem.upper);
    }
  }
}

qp::QpResult IkSolver::Solve(robot::Kinematics& kinematics,
                             const Eigen::Ref<const Eigen::VectorXd>& qpos_reference) {
  Build(kinematics, qpos_reference);
  return qp_solver_->Solve(problem_);
}

}  // namespace lipwalk::ik
