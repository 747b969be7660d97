#include "qp/equality_elimination.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lipwalk::qp {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Smallest |U_ii| / largest |U_ii| of E_d's LU kept before the dependent coordinates are chosen
// anew: a cheap, allocation-free stand-in for a condition estimate (a singular E_d has a zero
// pivot; a well chosen one, of joint Jacobian rows, is within 1e-3).
constexpr double kPivotRatioMin = 1e-8;

}  // namespace

void LeastSquaresQp::Resize(int num_variables, int max_rows, int num_equalities,
                            int num_inequalities) {
  if (num_variables < 0 || max_rows < 0 || num_equalities < 0 || num_inequalities < 0) {
    throw std::invalid_argument("LeastSquaresQp::Resize: negative size");
  }
  rows.setZero(max_rows, num_variables);
  targets.setZero(max_rows);
  row_count = 0;
  diagonal_weight.setZero(num_variables);
  diagonal_linear.setZero(num_variables);
  eq_matrix.setZero(num_equalities, num_variables);
  eq_rhs.setZero(num_equalities);
  eq_fixes.assign(num_equalities, -1);
  ineq_matrix.setZero(num_inequalities, num_variables);
  ineq_lower.setConstant(num_inequalities, -kInfinity);
  ineq_upper.setConstant(num_inequalities, kInfinity);
  lower.setConstant(num_variables, -kInfinity);
  upper.setConstant(num_variables, kInfinity);
}

void LeastSquaresQp::ToDense(DenseQpProblem* problem) const {
  const auto used_rows = rows.topRows(row_count);
  problem->hessian.setZero();
  problem->hessian.diagonal() = diagonal_weight;
  problem->hessian.noalias() += used_rows.transpose() * used_rows;
  problem->gradient = -diagonal_linear;
  problem->gradient.noalias() -= used_rows.transpose() * targets.head(row_count);
  problem->eq_matrix = eq_matrix;
  problem->eq_rhs = eq_rhs;
  problem->ineq_matrix = ineq_matrix;
  problem->ineq_lower = ineq_lower;
  problem->ineq_upper = ineq_upper;
  problem->lower = lower;
  problem->upper = upper;
}

EqualityElimination::EqualityElimination(int num_variables, int max_rows, int num_fixing,
                                         int num_general, int num_inequalities)
    : n_(num_variables),
      u_(num_fixing),
      g_(num_general),
      free_(num_variables - num_fixing - num_general),
      fixed_now_(std::max(num_fixing, 0), -1),
      fixed_value_(std::max(num_fixing, 0)),
      general_(std::max(num_general, 0), num_variables),
      general_rhs_(std::max(num_general, 0)),
      chooser_(std::max(num_general, 0), num_variables),
      dependent_block_(std::max(num_general, 0), std::max(num_general, 0)),
      independent_block_(std::max(num_general, 0), std::max(free_, 0)),
      lu_(std::max(num_general, 0)),
      coupled_(std::max(free_, 0), -1),
      coupled_map_(std::max(num_general, 0), std::max(free_, 0)),
      map_(std::max(num_general, 0), std::max(free_, 0)),
      offset_(std::max(num_general, 0)),
      mapped_rows_(std::max(max_rows, 0) + std::max(num_general, 0), std::max(free_, 0)),
      mapped_targets_(std::max(max_rows, 0) + std::max(num_general, 0)),
      dependent_rows_(std::max(max_rows, 0), std::max(num_general, 0)),
      coupled_rows_(std::max(max_rows, 0), std::max(free_, 0)),
      dependent_ineq_(std::max(num_inequalities, 0), std::max(num_general, 0)) {
  if (num_fixing < 0 || num_general < 0 || num_fixing + num_general <= 0 || free_ <= 0 ||
      max_rows < 0 || num_inequalities < 0) {
    throw std::invalid_argument("EqualityElimination: needs 0 < equalities < variables");
  }
  for (Choice& choice : choices_kept_) {
    choice.fixed.assign(num_fixing, -1);
    choice.dependent.assign(num_general, -1);
    choice.independent.assign(free_, -1);
    choice.variable_of.assign(num_variables, -1);
  }
}

bool EqualityElimination::Choose(Choice* choice) {
  choice->valid = false;
  for (int& slot : choice->variable_of) slot = 0;
  for (int i = 0; i < u_; ++i) {
    choice->fixed[i] = fixed_now_[i];
    choice->variable_of[fixed_now_[i]] = -2;
  }
  if (g_ > 0) {
    // The fixed columns are zero in general_: never chosen while the rank is full.
    chooser_.compute(general_);
    if (chooser_.rank() < g_) return false;
    const auto& order = chooser_.colsPermutation().indices();
    for (int q = 0; q < g_; ++q) {
      choice->dependent[q] = order(q);
      choice->variable_of[order(q)] = -1;
    }
  }
  int p = 0;
  for (int k = 0; k < n_; ++k) {
    if (choice->variable_of[k] < 0) continue;
    choice->independent[p] = k;
    choice->variable_of[k] = p;
    ++p;
  }
  choice->valid = true;
  ++choices_;
  return true;
}

bool EqualityElimination::Factor(const Choice& choice) {
  if (!choice.valid || choice.fixed != fixed_now_) return false;
  if (g_ == 0) return true;
  for (int q = 0; q < g_; ++q) dependent_block_.col(q) = general_.col(choice.dependent[q]);
  // Only the independent coordinates the general rows touch (on Digit v3 about half: the
  // loops' own joints) get a column of M; the others' is zero.
  coupled_count_ = 0;
  for (int p = 0; p < free_; ++p) {
    const auto column = general_.col(choice.independent[p]);
    if ((column.array() == 0.0).all()) continue;
    independent_block_.col(coupled_count_) = column;
    coupled_[coupled_count_++] = p;
  }
  lu_.compute(dependent_block_);
  const auto pivots = lu_.matrixLU().diagonal().cwiseAbs();
  const double smallest = pivots.minCoeff();
  const double largest = pivots.maxCoeff();
  return std::isfinite(largest) && smallest > kPivotRatioMin * largest;
}

bool EqualityElimination::Eliminate(const LeastSquaresQp& qp, DenseQpProblem* reduced) {
  const int m = u_ + g_;
  if (qp.num_variables() != n_ || qp.eq_matrix.rows() != m ||
      static_cast<int>(qp.eq_fixes.size()) != m || qp.row_count > dependent_rows_.rows() ||
      qp.ineq_matrix.rows() != dependent_ineq_.rows() || reduced->num_variables() != free_ ||
      reduced->num_equalities() != 0 || reduced->num_inequalities() != qp.ineq_matrix.rows() + g_) {
    throw std::invalid_argument("EqualityElimination::Eliminate: sizes differ from construction");
  }
  int fixing = 0;
  for (int fixes : qp.eq_fixes) fixing += fixes >= 0;
  if (fixing != u_) {
    throw std::invalid_argument("EqualityElimination::Eliminate: not the constructed fixing rows");
  }
  if (!qp.eq_matrix.allFinite() || !qp.eq_rhs.allFinite()) return false;

  // --- The fixed coordinates, and the general rows with them moved to the right-hand side ---
  int f = 0;
  int j = 0;
  for (int row = 0; row < m; ++row) {
    const int k = qp.eq_fixes[row];
    if (k >= 0) {
      fixed_now_[f] = k;
      fixed_value_(f) = qp.eq_rhs(row) / qp.eq_matrix(row, k);
      if (!(fixed_value_(f) >= qp.lower(k) && fixed_value_(f) <= qp.upper(k))) return false;
      ++f;
    } else {
      general_.row(j) = qp.eq_matrix.row(row);
      general_rhs_(j) = qp.eq_rhs(row);
      ++j;
    }
  }
  for (int i = 0; i < u_; ++i) {
    general_rhs_.noalias() -= fixed_value_(i) * general_.col(fixed_now_[i]);
    general_.col(fixed_now_[i]).setZero();
  }

  if (!Factor(choices_kept_[current_])) {
    current_ = 1 - current_;  // the choice before, or a new one in its slot
    if (!Factor(choices_kept_[current_])) {
      if (!Choose(&choices_kept_[current_]) || !Factor(choices_kept_[current_])) return false;
    }
  }
  const Choice& choice = choices_kept_[current_];
  const std::vector<int>& dependent = choice.dependent;
  const std::vector<int>& independent = choice.independent;
  // x_d = M x_i + m0.
  if (g_ > 0) {
    const int c = coupled_count_;
    coupled_map_.leftCols(c).noalias() = lu_.solve(independent_block_.leftCols(c));
    coupled_map_.leftCols(c) *= -1.0;
    map_.setZero();
    for (int j = 0; j < c; ++j) map_.col(coupled_[j]) = coupled_map_.col(j);
    offset_.noalias() = lu_.solve(general_rhs_);
  }

  // --- R x - r = (R_i + R_d M) x_i - (r - R_d m0 - R_f x_f) ----------------------------------
  const int rows = qp.row_count;
  for (int p = 0; p < free_; ++p) {
    mapped_rows_.col(p).head(rows) = qp.rows.col(independent[p]).head(rows);
  }
  mapped_targets_.head(rows) = qp.targets.head(rows);
  for (int i = 0; i < u_; ++i) {
    mapped_targets_.head(rows).noalias() -= fixed_value_(i) * qp.rows.col(fixed_now_[i]).head(rows);
  }
  if (g_ > 0) {
    for (int q = 0; q < g_; ++q) {
      dependent_rows_.col(q).head(rows) = qp.rows.col(dependent[q]).head(rows);
    }
    const int c = coupled_count_;
    coupled_rows_.topLeftCorner(rows, c).noalias() =
        dependent_rows_.topRows(rows) * coupled_map_.leftCols(c);
    for (int j = 0; j < c; ++j) {
      mapped_rows_.col(coupled_[j]).head(rows) += coupled_rows_.col(j).head(rows);
    }
    mapped_targets_.head(rows).noalias() -= dependent_rows_.topRows(rows) * offset_;
  }

  // --- Diagonal terms: on the diagonal for an independent coordinate, a constant for a fixed
  // one; for a dependent one, 1/2 w x_k^2 - c x_k with x_k = M_q x_i + m0_q is the row
  // sqrt(w) M_q with target sqrt(w) (c / w - m0_q), or (w = 0) a linear term alone.
  reduced->hessian.setZero();
  reduced->gradient.setZero();
  int count = rows;
  for (int q = 0; q < g_; ++q) {
    const int k = dependent[q];
    const double w = qp.diagonal_weight(k);
    const double c = qp.diagonal_linear(k);
    if (w > 0.0) {
      const double scale = std::sqrt(w);
      mapped_rows_.row(count) = scale * map_.row(q);
      mapped_targets_(count) = scale * (c / w - offset_(q));
      ++count;
    } else if (c != 0.0) {
      reduced->gradient.noalias() -= c * map_.row(q).transpose();
    }
  }
  for (int p = 0; p < free_; ++p) {
    reduced->hessian(p, p) = qp.diagonal_weight(independent[p]);
    reduced->gradient(p) -= qp.diagonal_linear(independent[p]);
  }
  // H = R'R on the lower triangle (half the work), mirrored.
  const auto used = mapped_rows_.topRows(count);
  reduced->hessian.selfadjointView<Eigen::Lower>().rankUpdate(used.transpose());
  for (int c = 1; c < free_; ++c) {
    for (int r = 0; r < c; ++r) reduced->hessian(r, c) = reduced->hessian(c, r);
  }
  reduced->gradient.noalias() -= used.transpose() * mapped_targets_.head(count);

  // --- General rows C x = (C_i + C_d M) x_i + C_d m0 + C_f x_f, then the dependent bounds ----
  const int general = static_cast<int>(qp.ineq_matrix.rows());
  if (general > 0) {
    for (int p = 0; p < free_; ++p) {
      reduced->ineq_matrix.col(p).head(general) = qp.ineq_matrix.col(independent[p]);
    }
    reduced->ineq_lower.head(general) = qp.ineq_lower;
    reduced->ineq_upper.head(general) = qp.ineq_upper;
    for (int i = 0; i < u_; ++i) {
      for (int row = 0; row < general; ++row) {
        const double shift = qp.ineq_matrix(row, fixed_now_[i]) * fixed_value_(i);
        reduced->ineq_lower(row) -= shift;
        reduced->ineq_upper(row) -= shift;
      }
    }
    if (g_ > 0) {
      for (int q = 0; q < g_; ++q) dependent_ineq_.col(q) = qp.ineq_matrix.col(dependent[q]);
      reduced->ineq_matrix.topRows(general).noalias() += dependent_ineq_ * map_;
      for (int row = 0; row < general; ++row) {
        const double shift = dependent_ineq_.row(row).dot(offset_);
        reduced->ineq_lower(row) -= shift;
        reduced->ineq_upper(row) -= shift;
      }
    }
  }
  for (int q = 0; q < g_; ++q) {
    const int k = dependent[q];
    reduced->ineq_matrix.row(general + q) = map_.row(q);
    reduced->ineq_lower(general + q) = qp.lower(k) - offset_(q);
    reduced->ineq_upper(general + q) = qp.upper(k) - offset_(q);
  }
  for (int p = 0; p < free_; ++p) {
    reduced->lower(p) = qp.lower(independent[p]);
    reduced->upper(p) = qp.upper(independent[p]);
  }
  return true;
}

void EqualityElimination::Expand(const Eigen::VectorXd& reduced_solution,
                                 Eigen::Ref<Eigen::VectorXd> x) const {
  const Choice& choice = choices_kept_[current_];
  for (int p = 0; p < free_; ++p) x(choice.independent[p]) = reduced_solution(p);
  for (int q = 0; q < g_; ++q) {
    x(choice.dependent[q]) = map_.row(q).dot(reduced_solution) + offset_(q);
  }
  for (int i = 0; i < u_; ++i) x(choice.fixed[i]) = fixed_value_(i);
}

}  // namespace lipwalk::qp
