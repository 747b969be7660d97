#include "qp/dense_qp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lipwalk::qp {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

void ValidateOptions(const QpOptions& options) {
  const bool valid = options.max_iterations >= 0 && options.feasibility_tolerance >= 0.0 &&
                     options.dependence_tolerance >= 0.0 && options.min_pivot_ratio >= 0.0 &&
                     options.regularization >= 0.0 && std::isfinite(options.feasibility_tolerance) &&
                     std::isfinite(options.dependence_tolerance) &&
                     std::isfinite(options.min_pivot_ratio) && std::isfinite(options.regularization);
  if (!valid) {
    throw std::invalid_argument(
        "QpOptions: max_iterations must be >= 0 and every tolerance finite and >= 0");
  }
}

// A range lower <= v <= upper as the solver accepts it: no NaN, lower below +inf, upper above
// -inf, lower <= upper.
bool ValidRange(double lower, double upper) {
  return !std::isnan(lower) && !std::isnan(upper) && lower < kInfinity && upper > -kInfinity &&
         lower <= upper;
}

// Whether every entry is finite: 0 * v is 0 for a finite v and NaN for NaN and +-inf, and a sum
// of zeros is zero. One vectorized pass, unlike Eigen's allFinite() (a comparison per entry).
template <typename Derived>
bool AllFinite(const Eigen::DenseBase<Derived>& values) {
  return (values.derived().array() * 0.0).sum() == 0.0;
}

}  // namespace

const char* ToString(QpStatus status) {
  switch (status) {
    case QpStatus::kSolved:
      return "solved";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kIterationLimit:
      return "iteration_limit";
    case QpStatus::kNonConvex:
      return "non_convex";
    case QpStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

DenseQpSolver::DenseQpSolver(int num_variables, int num_equalities, int num_inequalities,
                             const QpOptions& options)
    : num_variables_(num_variables),
      num_equalities_(num_equalities),
      num_inequalities_(num_inequalities),
      num_codes_(num_equalities + 2 * num_variables + 2 * num_inequalities),
      options_(options),
      cholesky_(Eigen::MatrixXd::Zero(std::max(num_variables, 0), std::max(num_variables, 0))),
      factorization_(std::max(num_variables, 0)) {
  if (num_variables < 0 || num_equalities < 0 || num_inequalities < 0) {
    throw std::invalid_argument("DenseQpSolver: negative problem size");
  }
  ValidateOptions(options);
  const int n = num_variables;
  working_codes_.assign(n, 0);
  working_is_equality_.assign(n, 0);
  working_multipliers_.setZero(n);
  working_rhs_.setZero(n);
  in_working_set_.assign(num_codes_, 0);
  // Skipped equality-type constraints: rows of A_eq plus the bounds and rows with equal sides.
  dependent_codes_.assign(num_equalities + n + num_inequalities, 0);
  warm_codes_.assign(n, 0);
  x_.setZero(n);
  row_values_.setZero(num_inequalities);
  row_norms_.setZero(num_inequalities);
  eq_norms_.setZero(num_equalities);
  projection_.setZero(n);
  primal_direction_.setZero(n);
  dual_direction_.setZero(n);
  scratch_n_.setZero(n);
  scratch_n2_.setZero(n);
  eq_multipliers_.setZero(num_equalities);
  bound_multipliers_.setZero(n);
  ineq_multipliers_.setZero(num_inequalities);
}

void DenseQpSolver::set_options(const QpOptions& options) {
  ValidateOptions(options);
  options_ = options;
}

DenseQpSolver::Constraint DenseQpSolver::Decode(int code) const {
  if (code < num_equalities_) {
    return {Kind::kEquality, code, 1.0};
  }
  int offset = code - num_equalities_;
  if (offset < 2 * num_variables_) {
    return {Kind::kBound, offset / 2, offset % 2 == 0 ? 1.0 : -1.0};
  }
  offset -= 2 * num_variables_;
  return {Kind::kRow, offset / 2, offset % 2 == 0 ? 1.0 : -1.0};
}

int DenseQpSolver::BoundCode(int variable, bool upper_side) const {
  return num_equalities_ + 2 * variable + (upper_side ? 1 : 0);
}

int DenseQpSolver::RowCode(int row, bool upper_side) const {
  return num_equalities_ + 2 * num_variables_ + 2 * row + (upper_side ? 1 : 0);
}

double DenseQpSolver::Rhs(const DenseQpProblem& problem, int code) const {
  const Constraint constraint = Decode(code);
  switch (constraint.kind) {
    case Kind::kEquality:
      return problem.eq_rhs(constraint.index);
    case Kind::kBound:
      return constraint.sign > 0.0 ? problem.lower(constraint.index)
                                   : -problem.upper(constraint.index);
    case Kind::kRow:
      return constraint.sign > 0.0 ? problem.ineq_lower(constraint.index)
                                   : -problem.ineq_upper(constraint.index);
  }
  return 0.0;
}

double DenseQpSolver::NormalNorm(int code) const {
  const Constraint constraint = Decode(code);
  switch (constraint.kind) {
    case Kind::kEquality:
      return eq_norms_(constraint.index);
    case Kind::kBound:
      return 1.0;
    case Kind::kRow:
      return row_norms_(constraint.index);
  }
  return 1.0;
}

double DenseQpSolver::Residual(const DenseQpProblem& problem, int code) const {
  const Constraint constraint = Decode(code);
  double value = 0.0;
  switch (constraint.kind) {
    case Kind::kEquality:
      value = problem.eq_matrix.row(constraint.index).dot(x_);
      break;
    case Kind::kBound:
      value = constraint.sign * x_(constraint.index);
      break;
    case Kind::kRow:
      value = constraint.sign * problem.ineq_matrix.row(constraint.index).dot(x_);
      break;
  }
  return value - Rhs(problem, code);
}

double DenseQpSolver::Tolerance(const DenseQpProblem& problem, int code) const {
  return options_.feasibility_tolerance * (NormalNorm(code) + std::abs(Rhs(problem, code)));
}

void DenseQpSolver::ProjectNormal(const DenseQpProblem& problem, int code,
                                  Eigen::VectorXd* projection) {
  const Constraint constraint = Decode(code);
  switch (constraint.kind) {
    case Kind::kEquality:
      scratch_n_ = problem.eq_matrix.row(constraint.index).transpose();
      factorization_.Project(scratch_n_, projection);
      return;
    case Kind::kBound:
      factorization_.ProjectUnit(constraint.index, constraint.sign, projection);
      return;
    case Kind::kRow:
      scratch_n_ = constraint.sign * problem.ineq_matrix.row(constraint.index).transpose();
      factorization_.Project(scratch_n_, projection);
      return;
  }
}

bool DenseQpSolver::ValidInput(const DenseQpProblem& problem) const {
  const int n = num_variables_;
  const int m_eq = num_equalities_;
  const int m = num_inequalities_;
  const bool sizes_match =
      problem.hessian.rows() == n && problem.hessian.cols() == n && problem.gradient.size() == n &&
      problem.eq_matrix.rows() == m_eq && problem.eq_matrix.cols() == n &&
      problem.eq_rhs.size() == m_eq && problem.lower.size() == n && problem.upper.size() == n &&
      problem.ineq_matrix.rows() == m && problem.ineq_matrix.cols() == n &&
      problem.ineq_lower.size() == m && problem.ineq_upper.size() == m;
  if (!sizes_match) {
    return false;
  }
  if (!AllFinite(problem.hessian) || !AllFinite(problem.gradient) ||
      !AllFinite(problem.eq_matrix) || !AllFinite(problem.eq_rhs) ||
      !AllFinite(problem.ineq_matrix)) {
    return false;
  }
  for (int i = 0; i < n; ++i) {
    if (!ValidRange(problem.lower(i), problem.upper(i))) {
      return false;
    }
  }
  for (int j = 0; j < m; ++j) {
    if (!ValidRange(problem.ineq_lower(j), problem.ineq_upper(j))) {
      return false;
    }
  }
  return true;
}

bool DenseQpSolver::FactorHessian(const DenseQpProblem& problem) {
  cholesky_ = problem.hessian;
  cholesky_.diagonal().array() += options_.regularization;
  const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(cholesky_);
  if (llt.info() != Eigen::Success) {
    return false;
  }
  // A PSD-singular H often factors with a pivot at rounding level instead of failing: the pivot
  // test below is what tells it from a positive definite one.
  for (int i = 0; i < num_variables_; ++i) {
    const double pivot_squared = cholesky_(i, i) * cholesky_(i, i);
    const double diagonal = problem.hessian(i, i) + options_.regularization;
    if (!(pivot_squared >= options_.min_pivot_ratio * diagonal) || !(pivot_squared > 0.0)) {
      return false;
    }
  }
  return true;
}

bool DenseQpSolver::AppendIfIndependent(const DenseQpProblem& problem, int code, bool equality) {
  ProjectNormal(problem, code, &projection_);
  const double outside = factorization_.NullSpaceNorm(projection_);
  if (!(outside > options_.dependence_tolerance * projection_.norm())) {
    return false;
  }
  factorization_.PrimalDirection(projection_, &primal_direction_);
  const int position = factorization_.size();
  factorization_.Append(projection_, primal_direction_);
  working_codes_[position] = code;
  working_is_equality_[position] = equality ? 1 : 0;
  working_multipliers_(position) = 0.0;
  working_rhs_(position) = Rhs(problem, code);
  in_working_set_[code] = 1;
  return true;
}

void DenseQpSolver::RemoveFromWorkingSet(int position) {
  const int size = factorization_.size();
  in_working_set_[working_codes_[position]] = 0;
  factorization_.Remove(position);
  for (int k = position; k + 1 < size; ++k) {
    working_codes_[k] = working_codes_[k + 1];
    working_is_equality_[k] = working_is_equality_[k + 1];
    working_multipliers_(k) = working_multipliers_(k + 1);
    working_rhs_(k) = working_rhs_(k + 1);
  }
}

void DenseQpSolver::SolveWorkingSubproblem(const DenseQpProblem& problem) {
  // With J' N = [R; 0]: x = J1 R^{-T} b - J2 J2' g and u = R^{-1} (R^{-T} b + J1' g) solve
  // H x + g = N u, N' x = b (substitute x = J w: w1 = R^{-T} b, w2 = -J2' g).
  const int n = num_variables_;
  const int q = factorization_.size();
  const Eigen::MatrixXd& j = factorization_.j();
  scratch_n_.noalias() = j.transpose() * problem.gradient;
  scratch_n2_.head(q) = working_rhs_.head(q);
  factorization_.SolveRTransposedInPlace(&scratch_n2_);
  x_.setZero();
  if (q > 0) {
    x_.noalias() += j.leftCols(q) * scratch_n2_.head(q);
  }
  if (q < n) {
    x_.noalias() -= j.rightCols(n - q) * scratch_n_.tail(n - q);
  }
  working_multipliers_.head(q) = scratch_n2_.head(q) + scratch_n_.head(q);
  factorization_.SolveRInPlace(&working_multipliers_);
}

void DenseQpSolver::UpdateRowValues(const DenseQpProblem& problem) {
  if (num_inequalities_ > 0) {
    row_values_.noalias() = problem.ineq_matrix * x_;
  }
}

int DenseQpSolver::MostViolated(const DenseQpProblem& problem) const {
  // The score is the violation as a distance in x (residual over the row's norm), so that the
  // scaling of a row does not decide the order in which constraints enter.
  const double tolerance = options_.feasibility_tolerance;
  int most_violated = -1;
  double worst_score = 0.0;
  const auto consider = [&](int code, double residual, double norm, double rhs) {
    if (in_working_set_[code] || !(-residual > tolerance * (norm + std::abs(rhs)))) {
      return;
    }
    const double score = -residual / norm;
    if (score > worst_score) {
      worst_score = score;
      most_violated = code;
    }
  };
  for (int i = 0; i < num_variables_; ++i) {
    const double lower = problem.lower(i);
    const double upper = problem.upper(i);
    if (lower == upper) {
      continue;  // an equality, in the working set or checked for consistency
    }
    if (lower > -kInfinity) {
      consider(BoundCode(i, false), x_(i) - lower, 1.0, lower);
    }
    if (upper < kInfinity) {
      consider(BoundCode(i, true), upper - x_(i), 1.0, upper);
    }
  }
  for (int j = 0; j < num_inequalities_; ++j) {
    const double lower = problem.ineq_lower(j);
    const double upper = problem.ineq_upper(j);
    if (lower == upper) {
      continue;
    }
    if (lower > -kInfinity) {
      consider(RowCode(j, false), row_values_(j) - lower, row_norms_(j), lower);
    }
    if (upper < kInfinity) {
      consider(RowCode(j, true), upper - row_values_(j), row_norms_(j), upper);
    }
  }
  return most_violated;
}

bool DenseQpSolver::UsableForWarmStart(const DenseQpProblem& problem, int code) const {
  if (in_working_set_[code]) {
    return false;
  }
  const Constraint constraint = Decode(code);
  double lower = 0.0;
  double upper = 0.0;
  if (constraint.kind == Kind::kBound) {
    lower = problem.lower(constraint.index);
    upper = problem.upper(constraint.index);
  } else if (constraint.kind == Kind::kRow) {
    lower = problem.ineq_lower(constraint.index);
    upper = problem.ineq_upper(constraint.index);
  } else {
    return false;
  }
  // A side that became infinite no longer exists; equal sides are already an equality.
  return lower != upper && std::isfinite(constraint.sign > 0.0 ? lower : upper);
}

void DenseQpSolver::ExportMultipliers() {
  // The dual method's stationarity is H x + g = sum_k u_k n_k with n_k = sign_k * row_k, so the
  // multiplier of row_k in the convention of the header is -sign_k u_k.
  eq_multipliers_.setZero();
  bound_multipliers_.setZero();
  ineq_multipliers_.setZero();
  for (int k = 0; k < factorization_.size(); ++k) {
    const Constraint constraint = Decode(working_codes_[k]);
    const double multiplier = -constraint.sign * working_multipliers_(k);
    switch (constraint.kind) {
      case Kind::kEquality:
        eq_multipliers_(constraint.index) = multiplier;
        break;
      case Kind::kBound:
        bound_multipliers_(constraint.index) = multiplier;
        break;
      case Kind::kRow:
        ineq_multipliers_(constraint.index) = multiplier;
        break;
    }
  }
}

double DenseQpSolver::Objective(const DenseQpProblem& problem) {
  scratch_n_.noalias() = problem.hessian.selfadjointView<Eigen::Lower>() * x_;
  return 0.5 * x_.dot(scratch_n_) + problem.gradient.dot(x_);
}

QpResult DenseQpSolver::Finish(const DenseQpProblem& problem, QpStatus status, int iterations) {
  QpResult result;
  result.status = status;
  result.iterations = iterations;
  result.active_set_size = factorization_.size();
  if (!AllFinite(x_) || !AllFinite(working_multipliers_.head(factorization_.size()))) {
    // Numerical breakdown, which the tolerances are there to prevent: report a stop without an
    // answer rather than let a NaN out.
    x_.setZero();
    working_multipliers_.setZero();
    result.status = QpStatus::kIterationLimit;
  }
  ExportMultipliers();
  result.objective = Objective(problem);
  if (result.status == QpStatus::kSolved) {
    warm_size_ = 0;
    for (int k = 0; k < factorization_.size(); ++k) {
      if (!working_is_equality_[k]) {
        warm_codes_[warm_size_++] = working_codes_[k];
      }
    }
  }
  return result;
}

QpResult DenseQpSolver::Solve(const DenseQpProblem& problem, QpStart start) {
  QpResult early;
  if (!ValidInput(problem)) {
    early.status = QpStatus::kInvalidInput;
    return early;
  }
  if (!FactorHessian(problem)) {
    early.status = QpStatus::kNonConvex;
    return early;
  }
  factorization_.Reset(cholesky_);
  std::fill(in_working_set_.begin(), in_working_set_.end(), 0);
  num_dependent_ = 0;
  for (int e = 0; e < num_equalities_; ++e) {
    eq_norms_(e) = problem.eq_matrix.row(e).norm();
  }
  for (int j = 0; j < num_inequalities_; ++j) {
    row_norms_(j) = problem.ineq_matrix.row(j).norm();
  }

  // Equalities first: they stay in the working set for the whole solve. A dependent one is
  // redundant if it holds at x (checked below), contradictory if not.
  const auto append_equality = [&](int code) {
    if (!AppendIfIndependent(problem, code, true)) {
      dependent_codes_[num_dependent_++] = code;
    }
  };
  for (int e = 0; e < num_equalities_; ++e) {
    append_equality(e);
  }
  for (int j = 0; j < num_inequalities_; ++j) {
    if (problem.ineq_lower(j) == problem.ineq_upper(j)) {
      append_equality(RowCode(j, false));
    }
  }
  for (int i = 0; i < num_variables_; ++i) {
    if (problem.lower(i) == problem.upper(i)) {
      append_equality(BoundCode(i, false));
    }
  }
  if (start == QpStart::kWarm) {
    for (int k = 0; k < warm_size_; ++k) {
      if (UsableForWarmStart(problem, warm_codes_[k])) {
        AppendIfIndependent(problem, warm_codes_[k], false);
      }
    }
  }
  SolveWorkingSubproblem(problem);

  int iterations = 0;
  // Restore dual feasibility of a warm working set (a cold one has no inequalities): drop the
  // most negative multiplier and re-solve the subproblem until none is negative.
  for (;;) {
    int most_negative = -1;
    double lowest = 0.0;
    for (int k = 0; k < factorization_.size(); ++k) {
      if (!working_is_equality_[k] && working_multipliers_(k) < lowest) {
        lowest = working_multipliers_(k);
        most_negative = k;
      }
    }
    if (most_negative < 0) {
      break;
    }
    if (iterations >= options_.max_iterations) {
      return Finish(problem, QpStatus::kIterationLimit, iterations);
    }
    RemoveFromWorkingSet(most_negative);
    ++iterations;
    SolveWorkingSubproblem(problem);
  }

  // x satisfies the independent equalities, hence every redundant one that is consistent.
  for (int k = 0; k < num_dependent_; ++k) {
    const int code = dependent_codes_[k];
    if (std::abs(Residual(problem, code)) > Tolerance(problem, code)) {
      return Finish(problem, QpStatus::kInfeasible, iterations);
    }
  }

  for (;;) {
    UpdateRowValues(problem);
    const int added = MostViolated(problem);
    if (added < 0) {
      // Recompute x and the multipliers from the final factorization rather than keep the
      // accumulated steps: the working constraints then hold to rounding.
      SolveWorkingSubproblem(problem);
      for (int k = 0; k < factorization_.size(); ++k) {
        if (!working_is_equality_[k]) {
          working_multipliers_(k) = std::max(working_multipliers_(k), 0.0);
        }
      }
      return Finish(problem, QpStatus::kSolved, iterations);
    }
    // Move along the primal direction z (which keeps the working constraints) and the dual
    // direction (-r, 1) until the added constraint holds (a full step: it joins the working set)
    // or a working multiplier reaches zero first (a partial step: that constraint leaves, and the
    // same constraint is tried again on the smaller working set).
    double added_multiplier = 0.0;
    for (;;) {
      if (iterations >= options_.max_iterations) {
        return Finish(problem, QpStatus::kIterationLimit, iterations);
      }
      const int size = factorization_.size();
      ProjectNormal(problem, added, &projection_);
      const double outside = factorization_.NullSpaceNorm(projection_);
      const bool dependent = !(outside > options_.dependence_tolerance * projection_.norm());
      factorization_.DualDirection(projection_, &dual_direction_);

      double dual_step = kInfinity;
      int blocking = -1;
      for (int k = 0; k < size; ++k) {
        if (!working_is_equality_[k] && dual_direction_(k) > 0.0) {
          const double ratio = working_multipliers_(k) / dual_direction_(k);
          if (ratio < dual_step) {
            dual_step = ratio;
            blocking = k;
          }
        }
      }
      if (dependent && blocking < 0) {
        // No change of the dual variables can make room for this constraint: the working set
        // and the constraint have no common point.
        return Finish(problem, QpStatus::kInfeasible, iterations);
      }
      const double slack = Residual(problem, added);
      const double primal_step =
          dependent ? kInfinity : std::max(0.0, -slack / (outside * outside));
      const double step = std::min(dual_step, primal_step);

      if (!dependent) {
        factorization_.PrimalDirection(projection_, &primal_direction_);
        x_ += step * primal_direction_;
      }
      for (int k = 0; k < size; ++k) {
        working_multipliers_(k) -= step * dual_direction_(k);
        if (!working_is_equality_[k]) {
          working_multipliers_(k) = std::max(working_multipliers_(k), 0.0);
        }
      }
      added_multiplier += step;
      ++iterations;

      if (primal_step <= dual_step) {
        factorization_.Append(projection_, primal_direction_);
        working_codes_[size] = added;
        working_is_equality_[size] = 0;
        working_multipliers_(size) = added_multiplier;
        working_rhs_(size) = Rhs(problem, added);
        in_working_set_[added] = 1;
        break;
      }
      working_multipliers_(blocking) = 0.0;
      RemoveFromWorkingSet(blocking);
    }
  }
}

}  // namespace lipwalk::qp
