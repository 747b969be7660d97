#include "qp/dense_qp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lipwalk::qp {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

void ValidateOptions(const QpOptions& options) {
  const bool valid =
      options.max_iterations >= 0 && options.feasibility_tolerance >= 0.0 &&
      options.dependence_tolerance >= 0.0 && options.min_pivot_ratio >= 0.0 &&
      options.regularization >= 0.0 && std::isfinite(options.feasibility_tolerance) &&
      std::isfinite(options.dependence_tolerance) && std::isfinite(options.min_pivot_ratio) &&
      std::isfinite(options.regularization);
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
    case QpStatus::kSolved: return "solved";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kIterationLimit: return "iteration_limit";
    case QpStatus::kNonConvex: return "non_convex";
    case QpStatus::kInvalidInput: return "invalid_input";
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
  permuted_normal_.setZero(n);
  j_gradient_.setZero(n);
  w1_.setZero(n);
  variable_at_.assign(n, 0);
  position_of_.assign(n, 0);
  variable_is_adopted_.assign(n, 0);
  adopted_codes_.assign(n, 0);
  adopted_is_equality_.assign(n, 0);
  adopted_signs_.setZero(n);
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
    case Kind::kEquality: return problem.eq_rhs(constraint.index);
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
    case Kind::kEquality: return eq_norms_(constraint.index);
    case Kind::kBound: return 1.0;
    case Kind::kRow: return row_norms_(constraint.index);
  }
  return 1.0;
}

double DenseQpSolver::Residual(const DenseQpProblem& problem, int code) const {
  const Constraint constraint = Decode(code);
  double value = 0.0;
  switch (constraint.kind) {
    case Kind::kEquality: value = problem.eq_matrix.row(constraint.index).dot(x_); break;
    case Kind::kBound: value = constraint.sign * x_(constraint.index); break;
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
  if (constraint.kind == Kind::kBound) {
    factorization_.ProjectUnit(position_of_[constraint.index], constraint.sign, projection);
    return;
  }
  const Eigen::MatrixXd& matrix =
      constraint.kind == Kind::kEquality ? problem.eq_matrix : problem.ineq_matrix;
  for (int p = 0; p < num_variables_; ++p) {
    permuted_normal_(p) = constraint.sign * matrix(constraint.index, variable_at_[p]);
  }
  factorization_.Project(permuted_normal_, projection);
}

bool DenseQpSolver::ValidInput(const DenseQpProblem& problem) const {
  const int n = num_variables_;
  const int m_eq = num_equalities_;
  const int m = num_inequalities_;
  const bool sizes_match = problem.hessian.rows() == n && problem.hessian.cols() == n &&
                           problem.gradient.size() == n && problem.eq_matrix.rows() == m_eq &&
                           problem.eq_matrix.cols() == n && problem.eq_rhs.size() == m_eq &&
                           problem.lower.size() == n && problem.upper.size() == n &&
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

bool DenseQpSolver::FactorHessian(const DenseQpProblem& problem, bool permuted) {
  const int n = num_variables_;
  if (permuted) {
    // The lower triangle of P H P', read from the lower triangle of H.
    for (int c = 0; c < n; ++c) {
      const int variable_c = variable_at_[c];
      for (int r = c; r < n; ++r) {
        const int variable_r = variable_at_[r];
        cholesky_(r, c) =
            problem.hessian(std::max(variable_r, variable_c), std::min(variable_r, variable_c));
      }
    }
  } else {
    cholesky_.triangularView<Eigen::Lower>() = problem.hessian;
  }
  cholesky_.diagonal().array() += options_.regularization;
  // Left-looking Cholesky: column j of L is (A(j:n, j) - L(j:n, 0:j) L(j, 0:j)') / L(j, j), one
  // matrix-vector product per column (faster at these sizes than Eigen's blocked LLT). A pivot
  // L(j, j)^2 is the Schur complement of the leading block in A(j, j); H is rejected when it is
  // below min_pivot_ratio A(j, j): a PSD-but-singular H often factors with a pivot at rounding
  // level instead of a negative one, and this is what tells it from a positive definite one.
  for (int j = 0; j < n; ++j) {
    const int below = n - j;
    if (j > 0) {
      permuted_normal_.head(j) = cholesky_.row(j).head(j).transpose();
      cholesky_.col(j).tail(below).noalias() -=
          cholesky_.bottomLeftCorner(below, j) * permuted_normal_.head(j);
    }
    const double pivot = cholesky_(j, j);
    const int variable = variable_at_[j];
    const double diagonal = problem.hessian(variable, variable) + options_.regularization;
    if (!(pivot > 0.0) || !(pivot >= options_.min_pivot_ratio * diagonal)) {
      return false;
    }
    const double root = std::sqrt(pivot);
    cholesky_(j, j) = root;
    cholesky_.col(j).tail(below - 1) /= root;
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
  // H x + g = N u, N' x = b (substitute x = J w: w1 = R^{-T} b, w2 = -J2' g). In the solver's
  // variable order, then scattered back to x_.
  const int n = num_variables_;
  const int q = factorization_.size();
  const Eigen::MatrixXd& j = factorization_.j();
  for (int p = 0; p < n; ++p) {
    permuted_normal_(p) = problem.gradient(variable_at_[p]);
  }
  j_gradient_.noalias() = j.transpose() * permuted_normal_;
  w1_.head(q) = working_rhs_.head(q);
  factorization_.SolveRTransposedInPlace(&w1_);
  permuted_normal_.setZero();
  if (q > 0) {
    permuted_normal_.noalias() += j.leftCols(q) * w1_.head(q);
  }
  if (q < n) {
    permuted_normal_.noalias() -= j.rightCols(n - q) * j_gradient_.tail(n - q);
  }
  for (int p = 0; p < n; ++p) {
    x_(variable_at_[p]) = permuted_normal_(p);
  }
  working_multipliers_.head(q) = w1_.head(q) + j_gradient_.head(q);
  factorization_.SolveRInPlace(&working_multipliers_);
}

void DenseQpSolver::UpdateRowValues(const DenseQpProblem& problem) {
  if (num_inequalities_ > 0) {
    row_values_.noalias() = problem.ineq_matrix * x_;
  }
}

int DenseQpSolver::MostViolated(const DenseQpProblem& problem) const {
  // The score is the violation as a distance in x (residual over the row's norm), so that the
  // scaling of a row does not decide the order in which constraints enter. An infinite side has
  // a violation of -inf and never counts. Both sides of a bound or row are skipped when either
  // is in the working set: the other then holds in exact arithmetic (lower < upper), and its
  // residual is only the rounding of x, which would hand the dual method a contradiction that
  // is not there when x is large against the constraint's scale.
  const double tolerance = options_.feasibility_tolerance;
  int most_violated = -1;
  double worst_score = 0.0;
  const auto consider = [&](int code, double violation, double side, double norm) {
    if (violation > tolerance * (norm + std::abs(side))) {
      const double score = violation / norm;
      if (score > worst_score) {
        worst_score = score;
        most_violated = code;
      }
    }
  };
  for (int i = 0; i < num_variables_; ++i) {
    const double lower = problem.lower(i);
    const double upper = problem.upper(i);
    const int code = BoundCode(i, false);
    if (lower == upper || in_working_set_[code] || in_working_set_[code + 1]) {
      continue;  // equal sides: an equality, in the working set or checked for consistency
    }
    consider(code, lower - x_(i), lower, 1.0);
    consider(code + 1, x_(i) - upper, upper, 1.0);
  }
  for (int j = 0; j < num_inequalities_; ++j) {
    const double lower = problem.ineq_lower(j);
    const double upper = problem.ineq_upper(j);
    const int code = RowCode(j, false);
    if (lower == upper || in_working_set_[code] || in_working_set_[code + 1]) {
      continue;
    }
    consider(code, lower - row_values_(j), lower, row_norms_(j));
    consider(code + 1, row_values_(j) - upper, upper, row_norms_(j));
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
      case Kind::kEquality: eq_multipliers_(constraint.index) = multiplier; break;
      case Kind::kBound: bound_multipliers_(constraint.index) = multiplier; break;
      case Kind::kRow: ineq_multipliers_(constraint.index) = multiplier; break;
    }
  }
}

double DenseQpSolver::Objective(const DenseQpProblem& problem) {
  if (num_variables_ == 0) {
    return 0.0;  // Eigen's symmetric product reads the first entry even of an empty matrix
  }
  permuted_normal_.noalias() = problem.hessian.selfadjointView<Eigen::Lower>() * x_;
  return 0.5 * x_.dot(permuted_normal_) + problem.gradient.dot(x_);
}

int DenseQpSolver::OrderVariables(const DenseQpProblem& problem, QpStart start) {
  // Bounds known to be in the working set from the start (equal sides, and the warm set's
  // bounds) get their variables last, in reverse order of adoption, so that the factorization
  // adopts them for free (WorkingSetFactorization::AdoptTrailingUnitNormals).
  const int n = num_variables_;
  std::fill(variable_is_adopted_.begin(), variable_is_adopted_.end(), 0);
  int count = 0;
  const auto adopt = [&](int code, bool equality) {
    const Constraint constraint = Decode(code);
    variable_is_adopted_[constraint.index] = 1;
    adopted_codes_[count] = code;
    adopted_is_equality_[count] = equality ? 1 : 0;
    adopted_signs_(count) = constraint.sign;
    variable_at_[n - 1 - count] = constraint.index;
    ++count;
  };
  for (int i = 0; i < n; ++i) {
    if (problem.lower(i) == problem.upper(i)) {
      adopt(BoundCode(i, false), true);
    }
  }
  if (start == QpStart::kWarm) {
    for (int k = 0; k < warm_size_; ++k) {
      const int code = warm_codes_[k];
      if (Decode(code).kind == Kind::kBound && !variable_is_adopted_[Decode(code).index] &&
          UsableForWarmStart(problem, code)) {
        adopt(code, false);
      }
    }
  }
  int next = 0;
  for (int i = 0; i < n; ++i) {
    if (!variable_is_adopted_[i]) {
      variable_at_[next++] = i;
    }
  }
  for (int p = 0; p < n; ++p) {
    position_of_[variable_at_[p]] = p;
  }
  return count;
}

void DenseQpSolver::AppendEquality(const DenseQpProblem& problem, int code) {
  if (AppendIfIndependent(problem, code, true)) {
    return;
  }
  // The normal is a combination N c of the working normals, with c = R^{-1} d1 for its
  // projection d. If an inequality has a non-zero share, the equality cannot be dropped in its
  // favour: remove that inequality instead (the largest share, for the best conditioned
  // result), which makes the normal independent, and append it.
  factorization_.DualDirection(projection_, &dual_direction_);
  const int size = factorization_.size();
  const double largest = dual_direction_.head(size).lpNorm<Eigen::Infinity>();
  int leaving = -1;
  double largest_inequality = options_.dependence_tolerance * largest;
  for (int k = 0; k < size; ++k) {
    if (!working_is_equality_[k] && std::abs(dual_direction_(k)) > largest_inequality) {
      largest_inequality = std::abs(dual_direction_(k));
      leaving = k;
    }
  }
  if (leaving >= 0) {
    RemoveFromWorkingSet(leaving);
    if (AppendIfIndependent(problem, code, true)) {
      return;
    }
  }
  dependent_codes_[num_dependent_++] = code;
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
  std::fill(in_working_set_.begin(), in_working_set_.end(), 0);
  const int num_adopted = OrderVariables(problem, start);
  if (!FactorHessian(problem, num_adopted > 0)) {
    early.status = QpStatus::kNonConvex;
    return early;
  }
  BuildInitialWorkingSet(problem, start, num_adopted);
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

  const int iterations_before_search = iterations;
  for (;;) {
    UpdateRowValues(problem);
    const int violated = MostViolated(problem);
    if (violated < 0) {
      // Recompute x and the multipliers from the final factorization rather than keep the
      // accumulated steps (unless there were none): the working constraints then hold to
      // rounding.
      if (iterations > iterations_before_search) {
        SolveWorkingSubproblem(problem);
      }
      for (int k = 0; k < factorization_.size(); ++k) {
        if (!working_is_equality_[k]) {
          working_multipliers_(k) = std::max(working_multipliers_(k), 0.0);
        }
      }
      return Finish(problem, QpStatus::kSolved, iterations);
    }
    const QpStatus status = AddViolated(problem, violated, &iterations);
    if (status != QpStatus::kSolved) {
      return Finish(problem, status, iterations);
    }
  }
}

void DenseQpSolver::BuildInitialWorkingSet(const DenseQpProblem& problem, QpStart start,
                                           int num_adopted) {
  factorization_.Reset(cholesky_);
  factorization_.AdoptTrailingUnitNormals(adopted_signs_, num_adopted);
  for (int t = 0; t < num_adopted; ++t) {
    working_codes_[t] = adopted_codes_[t];
    working_is_equality_[t] = adopted_is_equality_[t];
    working_multipliers_(t) = 0.0;
    working_rhs_(t) = Rhs(problem, adopted_codes_[t]);
    in_working_set_[adopted_codes_[t]] = 1;
  }
  num_dependent_ = 0;
  for (int e = 0; e < num_equalities_; ++e) {
    eq_norms_(e) = problem.eq_matrix.row(e).norm();
  }
  for (int j = 0; j < num_inequalities_; ++j) {
    row_norms_(j) = problem.ineq_matrix.row(j).norm();
  }
  // The equalities stay in the working set for the whole solve (bounds with equal sides were
  // adopted above).
  for (int e = 0; e < num_equalities_; ++e) {
    AppendEquality(problem, e);
  }
  for (int j = 0; j < num_inequalities_; ++j) {
    if (problem.ineq_lower(j) == problem.ineq_upper(j)) {
      AppendEquality(problem, RowCode(j, false));
    }
  }
  // The warm set's general rows (its bounds were adopted).
  if (start == QpStart::kWarm) {
    for (int k = 0; k < warm_size_; ++k) {
      if (UsableForWarmStart(problem, warm_codes_[k])) {
        AppendIfIndependent(problem, warm_codes_[k], false);
      }
    }
  }
}

QpStatus DenseQpSolver::AddViolated(const DenseQpProblem& problem, int violated, int* iterations) {
  // Move along the primal direction z (which keeps the working constraints) and the dual
  // direction (-r, 1) until the violated constraint holds (a full step: it joins the working
  // set) or a working multiplier reaches zero first (a partial step: that constraint leaves, and
  // the same constraint is tried again on the smaller working set). Each step counts as one
  // iteration; kSolved here means that the constraint joined the working set.
  double added_multiplier = 0.0;
  for (;;) {
    if (*iterations >= options_.max_iterations) {
      return QpStatus::kIterationLimit;
    }
    const int size = factorization_.size();
    ProjectNormal(problem, violated, &projection_);
    const double outside = factorization_.NullSpaceNorm(projection_);
    const double slack = Residual(problem, violated);
    double primal_step = std::max(0.0, -slack / (outside * outside));
    // A normal in the span of the working set (or so nearly that the full step overflows):
    // only the dual variables can move.
    const bool dependent = !(outside > options_.dependence_tolerance * projection_.norm()) ||
                           !std::isfinite(primal_step);
    if (dependent) {
      primal_step = kInfinity;
    }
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
      return QpStatus::kInfeasible;
    }
    const double step = std::min(dual_step, primal_step);
    if (!dependent) {
      factorization_.PrimalDirection(projection_, &primal_direction_);
      for (int p = 0; p < num_variables_; ++p) {
        x_(variable_at_[p]) += step * primal_direction_(p);
      }
    }
    for (int k = 0; k < size; ++k) {
      working_multipliers_(k) -= step * dual_direction_(k);
      if (!working_is_equality_[k]) {
        working_multipliers_(k) = std::max(working_multipliers_(k), 0.0);
      }
    }
    added_multiplier += step;
    ++*iterations;

    if (primal_step <= dual_step) {
      factorization_.Append(projection_, primal_direction_);
      working_codes_[size] = violated;
      working_is_equality_[size] = 0;
      working_multipliers_(size) = added_multiplier;
      working_rhs_(size) = Rhs(problem, violated);
      in_working_set_[violated] = 1;
      return QpStatus::kSolved;
    }
    working_multipliers_(blocking) = 0.0;
    RemoveFromWorkingSet(blocking);
  }
}

}  // namespace lipwalk::qp
