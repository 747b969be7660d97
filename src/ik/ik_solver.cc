#include "ik/ik_solver.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace lipwalk::ik {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Every equality row of the constraint fixes one coordinate (a passive joint's rate).
bool Pins(const Constraint& constraint) {
  return constraint.equality_rows() > 0 &&
         constraint.pinned_dof_count() == constraint.equality_rows();
}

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

void IkSolver::set_eliminate_base(bool eliminate) {
  RequireOpen();
  eliminate_base_ = eliminate;
}

void IkSolver::set_eliminate_equalities(bool eliminate) {
  RequireOpen();
  eliminate_equalities_ = eliminate;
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
  if (eliminate_equalities_ && !eliminate_base_) {
    throw std::logic_error("IkSolver: equality elimination needs the base eliminated");
  }
  if (!eliminate_base_) {
    problem_.Resize(nv_, equalities, inequalities);
    qp_solver_ = std::make_unique<qp::DenseQpSolver>(nv_, equalities, inequalities, options_);
    return;
  }
  if (nv_ <= kBaseDofs || constraints_.empty() ||
      constraints_.front()->equality_rows() < kBaseDofs) {
    throw std::logic_error(
        "IkSolver: base elimination needs nv > 6 and a first constraint with >= 6 equality rows");
  }
  // Coordinate rows on a base coordinate become dense rows on the joints.
  int base_coordinate_rows = 0;
  for (const Task* task : tasks_) {
    if (!task->is_coordinate_task()) continue;
    for (int row = 0; row < task->rows(); ++row) {
      if (task->coordinate_dof(row) < kBaseDofs) ++base_coordinate_rows;
    }
  }
  const int joints = nv_ - kBaseDofs;
  full_eq_matrix_.setZero(equalities, nv_);
  full_eq_rhs_.setZero(equalities);
  full_ineq_matrix_.setZero(inequalities, nv_);
  full_lower_.setZero(nv_);
  full_upper_.setZero(nv_);
  base_map_.setZero(kBaseDofs, joints);
  base_offset_.setZero();
  const int rest = equalities - kBaseDofs;
  const int max_rows = dense_rows + base_coordinate_rows;
  joint_problem_.Resize(joints, max_rows, rest, inequalities);
  full_solution_.setZero(nv_);
  if (eliminate_equalities_ && rest > 0) {
    if (rest >= joints) {
      throw std::logic_error("IkSolver: more equality rows than joint coordinates to eliminate");
    }
    // Rows that pin one coordinate each fix it; the others (closures, a second contact) are
    // solved for chosen coordinates.
    int fixing = 0;
    for (std::size_t c = 1; c < constraints_.size(); ++c) {
      if (Pins(*constraints_[c])) fixing += constraints_[c]->equality_rows();
    }
    const int general = rest - fixing;
    elimination_ =
        std::make_unique<qp::EqualityElimination>(joints, max_rows, fixing, general, inequalities);
    joint_solution_.setZero(joints);
    problem_.Resize(joints - rest, 0, inequalities + general);
    qp_solver_ =
        std::make_unique<qp::DenseQpSolver>(joints - rest, 0, inequalities + general, options_);
    return;
  }
  problem_.Resize(joints, rest, inequalities);
  qp_solver_ = std::make_unique<qp::DenseQpSolver>(joints, rest, inequalities, options_);
}

void IkSolver::Build(robot::Kinematics& kinematics,
                     const Eigen::Ref<const Eigen::VectorXd>& qpos_reference) {
  if (!finalized()) throw std::logic_error("IkSolver: Solve before Finalize()");
  if (eliminate_base_) {
    BuildReduced(kinematics, qpos_reference);
    return;
  }
  qp::DenseQpProblem& problem = problem_;

  // --- Dense tasks: J and v written in place, then each kept row scaled by sqrt(w) ----------
  const int count = StackDenseTasks(kinematics);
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

int IkSolver::StackDenseTasks(robot::Kinematics& kinematics) {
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
  return count;
}

void IkSolver::BuildReduced(robot::Kinematics& kinematics,
                            const Eigen::Ref<const Eigen::VectorXd>& qpos_reference) {
  constexpr int b = kBaseDofs;
  const int joints = nv_ - b;
  qp::LeastSquaresQp& problem = joint_problem_;  // the QP on qdot_j, in least-squares form

  // --- Constraints over all coordinates --------------------------------------------------------
  int equality = 0;
  int inequality = 0;
  for (char& pinned : pinned_) pinned = 0;
  for (Constraint* constraint : constraints_) {
    const int eq_rows = constraint->equality_rows();
    if (eq_rows > 0) {
      constraint->ComputeEqualities(kinematics, full_eq_matrix_.middleRows(equality, eq_rows),
                                    full_eq_rhs_.segment(equality, eq_rows));
      equality += eq_rows;
    }
    for (int k = 0; k < constraint->pinned_dof_count(); ++k) {
      pinned_[constraint->pinned_dof(k)] = 1;
    }
    // The rows after the base's: fixing (a later constraint that pins) or general.
    const bool pins = constraint != constraints_.front() && Pins(*constraint);
    for (int row = 0; row < eq_rows; ++row) {
      const int rest_row = equality - eq_rows + row - b;
      if (rest_row >= 0) problem.eq_fixes[rest_row] = pins ? constraint->pinned_dof(row) - b : -1;
    }
    const int ineq_rows = constraint->inequality_rows();
    if (ineq_rows > 0) {
      constraint->ComputeInequalities(kinematics, qpos_reference,
                                      full_ineq_matrix_.middleRows(inequality, ineq_rows),
                                      problem.ineq_lower.segment(inequality, ineq_rows),
                                      problem.ineq_upper.segment(inequality, ineq_rows));
      inequality += ineq_rows;
    }
  }
  full_lower_.setConstant(-kInfinity);
  full_upper_.setConstant(kInfinity);
  for (Constraint* constraint : constraints_) {
    if (constraint->has_bounds()) {
      constraint->ComputeBounds(kinematics, qpos_reference, pinned_.data(), full_lower_,
                                full_upper_);
    }
  }
  base_bounded_ = false;
  for (int dof = 0; dof < b; ++dof) {
    base_bounded_ =
        base_bounded_ || full_lower_(dof) != -kInfinity || full_upper_(dof) != kInfinity;
  }
  problem.lower = full_lower_.tail(joints);
  problem.upper = full_upper_.tail(joints);

  // --- The base from the joints: qdot_b = -E_b^-1 E_j qdot_j + E_b^-1 b ------------------------
  // E_b is a rigid motion's Jacobian block (identity and rotations): well conditioned, so its
  // explicit inverse is as good as a solve, and a fixed-size one allocates nothing.
  base_lu_.compute(full_eq_matrix_.topLeftCorner<b, b>());
  const BaseMatrix inverse = base_lu_.inverse();
  base_map_.noalias() = inverse * full_eq_matrix_.topRightCorner(b, joints);
  base_map_ *= -1.0;
  base_offset_.noalias() = inverse * full_eq_rhs_.head<b>();

  // The other rows M qdot = M_j qdot_j + M_b (base_map qdot_j + base_offset).
  const int rest = equality - b;
  if (rest > 0) {
    const auto rows = full_eq_matrix_.bottomRows(rest);
    problem.eq_matrix = rows.rightCols(joints);
    problem.eq_matrix.noalias() += rows.leftCols<b>() * base_map_;
    problem.eq_rhs = full_eq_rhs_.tail(rest);
    problem.eq_rhs.noalias() -= rows.leftCols<b>() * base_offset_;
  }
  if (inequality > 0) {
    problem.ineq_matrix = full_ineq_matrix_.rightCols(joints);
    problem.ineq_matrix.noalias() += full_ineq_matrix_.leftCols<b>() * base_map_;
    for (int row = 0; row < inequality; ++row) {
      const double shift = full_ineq_matrix_.row(row).head<b>().dot(base_offset_);
      problem.ineq_lower(row) -= shift;
      problem.ineq_upper(row) -= shift;
    }
  }

  // --- Dense tasks, mapped; coordinate rows on the base as dense rows ---------------------------
  const int count = StackDenseTasks(kinematics);
  task_row_count_ = count;
  {
    const auto rows = task_rows_.topRows(count);
    problem.rows.topRows(count) = rows.rightCols(joints);
    problem.rows.topRows(count).noalias() += rows.leftCols<b>() * base_map_;
    problem.targets.head(count) = task_targets_.head(count);
    problem.targets.head(count).noalias() -= rows.leftCols<b>() * base_offset_;
  }
  int reduced_count = count;
  // Coordinate rows: on the diagonal for a joint, a dense row base_map_.row(dof) for the base.
  problem.diagonal_weight.setZero();
  problem.diagonal_linear.setZero();
  for (Task* task : tasks_) {
    if (!task->is_coordinate_task()) continue;
    const int rows = task->rows();
    Eigen::Ref<Eigen::VectorXd> target = coordinate_targets_.head(rows);
    task->ComputeTargetVelocity(kinematics, target);
    for (int row = 0; row < rows; ++row) {
      const int dof = task->coordinate_dof(row);
      const double weight = task->weight(row);
      if (dof >= b) {
        problem.diagonal_weight(dof - b) += weight;
        problem.diagonal_linear(dof - b) += weight * target(row);
      } else {
        const double scale = std::sqrt(weight);
        problem.rows.row(reduced_count) = scale * base_map_.row(dof);
        problem.targets(reduced_count) = scale * (target(row) - base_offset_(dof));
        ++reduced_count;
      }
    }
  }
  problem.row_count = reduced_count;
  if (elimination_ == nullptr) {
    problem.ToDense(&problem_);
    return;
  }
  elimination_failed_ = !elimination_->Eliminate(problem, &problem_);
}

qp::QpResult IkSolver::Solve(robot::Kinematics& kinematics,
                             const Eigen::Ref<const Eigen::VectorXd>& qpos_reference) {
  Build(kinematics, qpos_reference);
  if (!eliminate_base_) return qp_solver_->Solve(problem_);
  if (base_bounded_ || (elimination_ != nullptr && elimination_failed_)) {
    qp::QpResult invalid;
    invalid.status = qp::QpStatus::kInvalidInput;
    return invalid;
  }
  const qp::QpResult result = qp_solver_->Solve(problem_);
  if (elimination_ != nullptr) elimination_->Expand(qp_solver_->solution(), joint_solution_);
  const Eigen::VectorXd& joints =
      elimination_ != nullptr ? joint_solution_ : qp_solver_->solution();
  full_solution_.tail(nv_ - kBaseDofs) = joints;
  full_solution_.head<kBaseDofs>() = base_offset_;
  full_solution_.head<kBaseDofs>().noalias() += base_map_ * joints;
  return result;
}

}  // namespace lipwalk::ik
