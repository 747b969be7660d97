#pragma once
// A dense strictly convex QP solver for the IK's problem size (tens of variables, a few to a few
// tens of constraints, solved every millisecond from a similar previous problem); the problem is
// described in qp/dense_qp_problem.h. Written here because Debian 12 packages no C++ QP solver
// but ALGLIB, whose dense interior-point QP takes about 0.8 ms at this size on this machine,
// most of the IK's 1 ms tick (the tests use it as the oracle).
//
// Algorithm: the Goldfarb-Idnani dual active-set method (Goldfarb & Idnani 1983). Why this one:
//   - It starts from the unconstrained minimum -H^{-1} g, which is dual feasible, so it needs no
//     feasible starting point. A primal active-set method does, and after the data moved the
//     previous solution is in general no longer feasible, so its warm start needs a phase 1; the
//     dual method's warm start (below) needs nothing.
//   - Each iteration adds the most violated constraint: the number of iterations is about the
//     number of constraints active at the solution, each O(n^2) on one factorization: H is
//     factored once per solve (Cholesky, n^3 / 3) and the working set is kept as the orthogonal
//     factorization of qp/working_set_factorization.h, updated by Householder and Givens
//     transformations (numerically stable, never refactored).
//   - Bounds are constraints with normal +-e_i: their projections are read off one row of that
//     factorization in O(n) and their residuals in O(1); they are never formed as dense rows.
//   - Infeasibility is detected by the method itself (a violated constraint that no change of the
//     dual variables can make room for), with no separate test.
//   - An interior-point method needs 15 to 50 iterations of an n^3 factorization and warm starts
//     poorly; ADMM-type methods give approximate answers. The active-set method ends on the exact
//     working set.
//
// Warm start: the dual method's invariant is a working set A of linearly independent
// constraints, x = argmin{f : the constraints of A hold with equality}, and non-negative
// multipliers for A's inequalities. Any set of constraints can be brought to that state: the
// solver takes the previous solve's final working set, computes x and the multipliers of its
// subproblem from the factorization, and removes the most negative multiplier until none is
// negative; the ordinary iterations then continue from there. When the active set does not
// change between ticks, a warm solve does no iteration. The bounds of that set (and bounds with
// equal sides) enter the working set at no cost: their variables are ordered last in the
// Cholesky factorization, where the factorization's structure already contains them
// (WorkingSetFactorization::AdoptTrailingUnitNormals). The equalities and general rows are
// appended one by one.
//
// Real time: every buffer is allocated by the constructor; Solve() allocates nothing and stops
// after QpOptions::max_iterations active-set changes. It never returns NaN.
//
// Limits: the problem must be strictly convex (see QpOptions::regularization otherwise). The
// iterates of a dual method start at -H^{-1} g, so the solve loses accuracy when that point lies
// more than about 1e12 times farther out than the size of the feasible region (rounding in the
// iterates then exceeds the tolerances); it may then end kInfeasible or kIterationLimit, never
// with a NaN. Tested to 1e10.

#include <Eigen/Dense>
#include <vector>

#include "qp/dense_qp_problem.h"
#include "qp/working_set_factorization.h"

namespace lipwalk::qp {

enum class QpStatus {
  kSolved,
  kInfeasible,      // the constraints have no common point (to the tolerances below)
  kIterationLimit,  // stopped after QpOptions::max_iterations active-set changes
  kNonConvex,       // H (+ regularization I) is not numerically positive definite
  kInvalidInput,    // NaN or Inf in the data (a bound may be infinite on its own side only),
                    // sizes that differ from the solver's, lower > upper
};

const char* ToString(QpStatus status);

struct QpOptions {
  // Active-set changes (constraint additions and removals) per solve; the equalities and the
  // warm-start set entering the working set do not count, since they do not search.
  int max_iterations = 500;
  // A constraint is violated when its residual, as a distance in x (the row divided by its
  // norm), exceeds feasibility_tolerance * (1 + |right-hand side| / |row|). Also the test for a
  // redundant equality row being consistent.
  double feasibility_tolerance = 1e-9;
  // A normal is linearly dependent on the working set when the part outside the working set's
  // span is below this fraction of it (both in the H^{-1} metric). Errors there grow like
  // eps * sqrt(cond H), so 1e-10 leaves room up to cond H ~ 1e8 and beyond.
  double dependence_tolerance = 1e-10;
  // H is rejected (kNonConvex) when a Cholesky pivot squared is below this fraction of its
  // diagonal entry, i.e. when cond(H) is above about 1 / min_pivot_ratio. The ratio does not
  // change when variables are rescaled, so task weights of different magnitude do not trip it.
  double min_pivot_ratio = 1e-12;
  // Tikhonov term: the solver minimizes 1/2 x'(H + regularization I)x + g'x. Zero by default,
  // so a PSD-but-singular H is reported as kNonConvex instead of silently solving a different
  // problem (or an unbounded one as a huge finite x); a caller who knows its problem is bounded
  // may opt in to a small value. The reported objective is that of the problem as given.
  double regularization = 0.0;
};

struct QpResult {
  QpStatus status = QpStatus::kInvalidInput;
  // Active-set changes made by this solve (see QpOptions::max_iterations).
  int iterations = 0;
  // 1/2 x'Hx + g'x at solution(), with the H of the problem (no regularization).
  double objective = 0.0;
  // Constraints in the final working set: independent equalities (rows of A_eq, bounds and
  // general rows with equal sides) plus active inequalities.
  int active_set_size = 0;
};

enum class QpStart {
  kCold,  // from the equality-constrained minimum
  kWarm,  // from the working set of the last kSolved solve (cold if there is none)
};

class DenseQpSolver {
 public:
  // Allocates every buffer for problems of exactly these sizes. Throws std::invalid_argument for
  // negative sizes or options out of range.
  DenseQpSolver(int num_variables, int num_equalities, int num_inequalities,
                const QpOptions& options = QpOptions());

  // Solves the problem; allocates nothing. solution() and the multipliers afterwards:
  //   kSolved:                    the minimizer and its multipliers.
  //   kInfeasible, kIterationLimit: the last iterate of the dual method, finite but not feasible
  //                               (it satisfies the working set, not necessarily the rest), and
  //                               the working multipliers at that point.
  //   kNonConvex, kInvalidInput:  unchanged from the previous call (zeros before the first).
  // Should rounding ever make x or a multiplier non-finite (the tolerances are there to prevent
  // it; not seen in testing), they are set to zero and the status is kIterationLimit.
  QpResult Solve(const DenseQpProblem& problem, QpStart start = QpStart::kWarm);

  const Eigen::VectorXd& solution() const { return x_; }
  // Multipliers in the sign convention of the Lagrangian
  //   L = f(x) + y_eq'(A_eq x - b_eq) + y_bound' x + y_ineq' C x  (plus constants),
  // so that H x + g + A_eq' y_eq + y_bound + C' y_ineq = 0 at a solution, and an active lower
  // side has a multiplier <= 0, an active upper side one >= 0, an inactive constraint zero.
  const Eigen::VectorXd& eq_multipliers() const { return eq_multipliers_; }
  const Eigen::VectorXd& bound_multipliers() const { return bound_multipliers_; }
  const Eigen::VectorXd& ineq_multipliers() const { return ineq_multipliers_; }

  // Forgets the warm-start working set.
  void ClearWarmStart() { warm_size_ = 0; }

  const QpOptions& options() const { return options_; }
  void set_options(const QpOptions& options);

  int num_variables() const { return num_variables_; }
  int num_equalities() const { return num_equalities_; }
  int num_inequalities() const { return num_inequalities_; }

 private:
  // Every constraint is written as normal' x >= rhs and numbered by a code:
  //   [0, n_eq)                 rows of A_eq (equalities)
  //   [n_eq, n_eq + 2n)         bounds: n_eq + 2i for lower_i, n_eq + 2i + 1 for upper_i
  //   [n_eq + 2n, n_eq + 2n + 2m) general rows: lower side of row j, then its upper side
  // A bound or row with equal sides enters the working set once, as an equality, by its lower
  // code.
  enum class Kind { kEquality, kBound, kRow };
  struct Constraint {
    Kind kind;
    int index;    // row of A_eq, variable, or row of C
    double sign;  // +1 for the lower side (and equalities), -1 for the upper side
  };
  Constraint Decode(int code) const;
  int BoundCode(int variable, bool upper_side) const;
  int RowCode(int row, bool upper_side) const;
  double Rhs(const DenseQpProblem& problem, int code) const;
  double NormalNorm(int code) const;
  // normal' x_ - rhs.
  double Residual(const DenseQpProblem& problem, int code) const;
  // The tolerance on Residual(code) above which it counts as violated (see QpOptions).
  double Tolerance(const DenseQpProblem& problem, int code) const;
  void ProjectNormal(const DenseQpProblem& problem, int code, Eigen::VectorXd* projection);
  bool ValidInput(const DenseQpProblem& problem) const;
  // Chooses the variable order (variable_at_, position_of_) and the bounds adopted into the
  // working set from the start; returns how many.
  int OrderVariables(const DenseQpProblem& problem, QpStart start);
  // Cholesky factor of P (H + regularization I) P' in cholesky_; false if not positive definite.
  bool FactorHessian(const DenseQpProblem& problem, bool permuted);

  // Factors the working set of adopted bounds, equalities and (warm) general rows.
  void BuildInitialWorkingSet(const DenseQpProblem& problem, QpStart start, int num_adopted);
  // One addition of the dual method (with the partial steps it needs); see the definition.
  QpStatus AddViolated(const DenseQpProblem& problem, int violated, int* iterations);
  // Appends the constraint unless its normal depends on the working set; returns whether it did.
  bool AppendIfIndependent(const DenseQpProblem& problem, int code, bool equality);
  // Appends an equality-type constraint, making room for it if needed (see the definition);
  // records it as dependent if it depends on other equalities.
  void AppendEquality(const DenseQpProblem& problem, int code);
  void RemoveFromWorkingSet(int position);
  // x_ and working_multipliers_ of the subproblem with the working set held as equalities.
  void SolveWorkingSubproblem(const DenseQpProblem& problem);
  // The most violated constraint outside the working set (by residual over tolerance), or -1.
  // Reads row_values_, which must be C x_.
  int MostViolated(const DenseQpProblem& problem) const;
  bool UsableForWarmStart(const DenseQpProblem& problem, int code) const;
  void UpdateRowValues(const DenseQpProblem& problem);
  void ExportMultipliers();
  double Objective(const DenseQpProblem& problem);
  QpResult Finish(const DenseQpProblem& problem, QpStatus status, int iterations);

  int num_variables_;
  int num_equalities_;
  int num_inequalities_;
  int num_codes_;
  QpOptions options_;

  // The factorization works on the variables in the order variable_at_ (position -> variable;
  // position_of_ is its inverse): P H P' = L L'. Normals are gathered into that order and
  // steps scattered back, so that x_, residuals and multipliers stay in the problem's order.
  std::vector<int> variable_at_;
  std::vector<int> position_of_;
  std::vector<char> variable_is_adopted_;
  // Bounds that enter the working set through AdoptTrailingUnitNormals(), t-th at position
  // n - 1 - t.
  std::vector<int> adopted_codes_;
  std::vector<char> adopted_is_equality_;
  Eigen::VectorXd adopted_signs_;

  Eigen::MatrixXd cholesky_;  // P (H + regularization I) P', then L in its lower triangle
  internal::WorkingSetFactorization factorization_;

  // The working set, in factorization order: code, whether it is an equality (its multiplier is
  // free and it is never removed), its multiplier (>= 0 for inequalities) and its rhs.
  std::vector<int> working_codes_;
  std::vector<char> working_is_equality_;
  Eigen::VectorXd working_multipliers_;
  Eigen::VectorXd working_rhs_;
  std::vector<char> in_working_set_;  // by code
  // Equality-type constraints skipped as dependent: they must hold at x (consistency).
  std::vector<int> dependent_codes_;
  int num_dependent_ = 0;

  // The warm-start working set (inequality codes) of the last kSolved solve.
  std::vector<int> warm_codes_;
  int warm_size_ = 0;

  Eigen::VectorXd x_;
  Eigen::VectorXd row_values_;  // C x
  Eigen::VectorXd row_norms_;   // |row j of C|
  Eigen::VectorXd eq_norms_;    // |row e of A_eq|
  // In the solver's variable order: a gathered normal (or gradient, or x before scattering),
  // d = J' n, J' g, z = J2 d2 and R^{-T} b.
  Eigen::VectorXd permuted_normal_;
  Eigen::VectorXd projection_;
  Eigen::VectorXd j_gradient_;
  Eigen::VectorXd primal_direction_;
  Eigen::VectorXd w1_;
  // r = R^{-1} d1, by working-set position.
  Eigen::VectorXd dual_direction_;

  Eigen::VectorXd eq_multipliers_;
  Eigen::VectorXd bound_multipliers_;
  Eigen::VectorXd ineq_multipliers_;
};

}  // namespace lipwalk::qp
