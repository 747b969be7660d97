// EqualityElimination against independent solves of the problem it rewrites: the reduced QP's
// minimizer, expanded, is the minimizer of the full least-squares QP (equality rows kept) as
// ALGLIB's interior-point method finds it, and as our active-set solver finds it; the
// dependent coordinates are chosen again only when the old choice fails.

#include "qp/equality_elimination.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "qp/dense_qp.h"
#include "qp_testing.h"

namespace lipwalk::qp {
namespace {

using testing::Chance;
using testing::Gaussian;
using testing::kInf;
using testing::SolveWithAlglib;
using testing::Uniform;
using testing::UniformInt;

struct Shape {
  int variables = 48;
  int rows = 20;
  int pinned = 6;    // equality rows that fix one coordinate each (unit rows)
  int general = 18;  // dense equality rows, each over a few coordinates (as a loop closure's)
  int inequalities = 6;
};

// A feasible least-squares QP of the IK's shape around a point x0: unit rows and sparse loop-like
// equality rows, every kind of diagonal term (weights, zero weights with a linear term), finite
// and infinite bounds close to x0 (so that some become active), general rows.
LeastSquaresQp RandomProblem(std::mt19937_64& rng, const Shape& shape) {
  const int n = shape.variables;
  const int m = shape.pinned + shape.general;
  LeastSquaresQp qp;
  qp.Resize(n, shape.rows, m, shape.inequalities);
  const Eigen::VectorXd x0 = Gaussian(rng, n, 1);
  qp.row_count = shape.rows;
  qp.rows = Gaussian(rng, shape.rows, n);
  qp.targets = 3.0 * Gaussian(rng, shape.rows, 1);
  for (int k = 0; k < n; ++k) {
    qp.diagonal_weight(k) = Chance(rng, 0.1) ? 0.0 : Uniform(rng, 1e-3, 2.0);
    qp.diagonal_linear(k) = Uniform(rng, -2.0, 2.0);
  }
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k) order[k] = k;
  std::shuffle(order.begin(), order.end(), rng);
  for (int row = 0; row < shape.pinned; ++row) {
    qp.eq_matrix(row, order[row]) = 1.0;
    qp.eq_fixes[row] = order[row];
  }
  for (int row = shape.pinned; row < m; ++row) {
    for (int entry = 0; entry < 6; ++entry) {
      qp.eq_matrix(row, UniformInt(rng, 0, n - 1)) = Uniform(rng, -0.4, 0.4);
    }
  }
  qp.eq_rhs = qp.eq_matrix * x0;
  for (int k = 0; k < n; ++k) {
    if (Chance(rng, 0.5)) continue;
    qp.lower(k) = x0(k) - Uniform(rng, 0.0, 0.3);
    qp.upper(k) = x0(k) + Uniform(rng, 0.0, 0.3);
  }
  qp.ineq_matrix = Gaussian(rng, shape.inequalities, n);
  const Eigen::VectorXd values = qp.ineq_matrix * x0;
  for (int row = 0; row < shape.inequalities; ++row) {
    qp.ineq_lower(row) = Chance(rng, 0.3) ? -kInf : values(row) - Uniform(rng, 0.0, 0.5);
    qp.ineq_upper(row) = values(row) + Uniform(rng, 0.0, 0.5);
  }
  return qp;
}

DenseQpProblem ReducedProblemFor(const LeastSquaresQp& qp) {
  const int n = qp.num_variables();
  const int m = static_cast<int>(qp.eq_matrix.rows());
  const int general = static_cast<int>(std::count(qp.eq_fixes.begin(), qp.eq_fixes.end(), -1));
  return DenseQpProblem(n - m, 0, static_cast<int>(qp.ineq_matrix.rows()) + general);
}

TEST(EqualityEliminationTest, ReducedQpHasTheFullQpsMinimizer) {
  std::mt19937_64 rng(11);
  const Shape shape;
  const int n = shape.variables;
  const int m = shape.pinned + shape.general;
  EqualityElimination elimination(n, shape.rows, shape.pinned, shape.general, shape.inequalities);
  DenseQpSolver reduced_solver(n - m, 0, shape.inequalities + shape.general);
  DenseQpSolver full_solver(n, m, shape.inequalities);
  double worst_oracle = 0.0;
  double worst_ours = 0.0;
  int active = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const LeastSquaresQp qp = RandomProblem(rng, shape);
    DenseQpProblem full(n, m, shape.inequalities);
    qp.ToDense(&full);
    DenseQpProblem reduced = ReducedProblemFor(qp);
    ASSERT_TRUE(elimination.Eliminate(qp, &reduced)) << "trial " << trial;
    ASSERT_EQ(reduced_solver.Solve(reduced, QpStart::kCold).status, QpStatus::kSolved);
    Eigen::VectorXd x(n);
    elimination.Expand(reduced_solver.solution(), x);

    // Feasible for the full problem: its equalities, bounds and rows.
    EXPECT_LT((qp.eq_matrix * x - qp.eq_rhs).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
    for (int k = 0; k < n; ++k) {
      EXPECT_GE(x(k), qp.lower(k) - 1e-9);
      EXPECT_LE(x(k), qp.upper(k) + 1e-9);
      active += std::isfinite(qp.lower(k)) &&
                (std::abs(x(k) - qp.lower(k)) < 1e-9 || std::abs(x(k) - qp.upper(k)) < 1e-9);
    }
    const Eigen::VectorXd rows = qp.ineq_matrix * x;
    for (int row = 0; row < shape.inequalities; ++row) {
      EXPECT_GE(rows(row), qp.ineq_lower(row) - 1e-9);
      EXPECT_LE(rows(row), qp.ineq_upper(row) + 1e-9);
    }
    // The same minimizer as ALGLIB's IPM (accurate to ~1e-10, see dense_qp_oracle_test.cc) and
    // as our solver on the full problem (exact to rounding).
    const testing::OracleAnswer oracle = SolveWithAlglib(full);
    ASSERT_GT(oracle.termination_type, 0) << "trial " << trial;
    const double scale = 1.0 + oracle.x.cwiseAbs().maxCoeff();
    worst_oracle = std::max(worst_oracle, (x - oracle.x).cwiseAbs().maxCoeff() / scale);
    ASSERT_EQ(full_solver.Solve(full, QpStart::kCold).status, QpStatus::kSolved);
    worst_ours = std::max(worst_ours, (x - full_solver.solution()).cwiseAbs().maxCoeff() / scale);
  }
  EXPECT_LT(worst_oracle, 1e-6);
  EXPECT_LT(worst_ours, 1e-9);
  EXPECT_GT(active, 40) << "bounds of both kinds of coordinates must be met, not avoided";
}

TEST(EqualityEliminationTest, ChoosesAgainOnlyWhenTheChoiceFails) {
  std::mt19937_64 rng(5);
  const Shape shape{/*variables=*/12, /*rows=*/6, /*pinned=*/2, /*general=*/3, /*inequalities=*/0};
  const int n = shape.variables;
  const int m = shape.pinned + shape.general;
  LeastSquaresQp qp = RandomProblem(rng, shape);
  EqualityElimination elimination(n, shape.rows, shape.pinned, shape.general, 0);
  DenseQpProblem reduced = ReducedProblemFor(qp);
  ASSERT_TRUE(elimination.Eliminate(qp, &reduced));
  EXPECT_EQ(elimination.choices(), 1);
  // The same structure a little changed (the next tick): the choice is kept.
  LeastSquaresQp next = qp;
  next.eq_matrix *= 1.01;
  ASSERT_TRUE(elimination.Eliminate(next, &reduced));
  EXPECT_EQ(elimination.choices(), 1);
  // A fixing row that moves to a coordinate the choice left independent (the other foot's
  // motors pinned after a stance switch): the coordinates are chosen again.
  int moved = -1;
  for (int k = 0; k < n && moved < 0; ++k) {
    if (elimination.variable_of()[k] >= 0 && next.eq_matrix.col(k).cwiseAbs().sum() == 0.0)
      moved = k;
  }
  ASSERT_GE(moved, 0);
  next.eq_matrix.row(0).setZero();
  next.eq_matrix(0, moved) = 1.0;
  next.eq_fixes[0] = moved;
  ASSERT_TRUE(elimination.Eliminate(next, &reduced));
  EXPECT_EQ(elimination.choices(), 2);
  EXPECT_EQ(elimination.variable_of()[moved], -2) << "the pinned coordinate is fixed now";
  // And back: the first choice is still kept, not made again.
  ASSERT_TRUE(elimination.Eliminate(qp, &reduced));
  EXPECT_EQ(elimination.choices(), 2);
  ASSERT_TRUE(elimination.Eliminate(next, &reduced));
  EXPECT_EQ(elimination.choices(), 2);
  DenseQpSolver solver(n - m, 0, shape.general);
  ASSERT_EQ(solver.Solve(reduced, QpStart::kCold).status, QpStatus::kSolved);
  Eigen::VectorXd x(n);
  elimination.Expand(solver.solution(), x);
  EXPECT_LT((next.eq_matrix * x - next.eq_rhs).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(EqualityEliminationTest, ZeroWeightLinearTermOnADependentCoordinate) {
  // min 1/2 (x1^2 + x2^2) - 5 x0 s.t. x0 + x1 + x2 = 1. Whichever coordinate is dependent, the
  // answer is x0 = 1 - x1 - x2 with 1/2 (x1^2 + x2^2) - 5 (1 - x1 - x2) least: x1 = x2 = -5.
  LeastSquaresQp qp;
  qp.Resize(3, 0, 1, 0);
  qp.diagonal_weight << 0.0, 1.0, 1.0;
  qp.diagonal_linear << 5.0, 0.0, 0.0;
  qp.eq_matrix << 1.0, 1.0, 1.0;
  qp.eq_rhs << 1.0;
  EqualityElimination elimination(3, 0, 0, 1, 0);
  DenseQpProblem reduced = ReducedProblemFor(qp);
  ASSERT_TRUE(elimination.Eliminate(qp, &reduced));
  DenseQpSolver solver(2, 0, 1);
  ASSERT_EQ(solver.Solve(reduced, QpStart::kCold).status, QpStatus::kSolved);
  Eigen::VectorXd x(3);
  elimination.Expand(solver.solution(), x);
  EXPECT_NEAR(x(0), 11.0, 1e-12);
  EXPECT_NEAR(x(1), -5.0, 1e-12);
  EXPECT_NEAR(x(2), -5.0, 1e-12);
}

TEST(EqualityEliminationTest, RankDeficientOrNonFiniteRowsAreRefused) {
  std::mt19937_64 rng(17);
  const Shape shape{/*variables=*/10, /*rows=*/4, /*pinned=*/1, /*general=*/3, /*inequalities=*/0};
  LeastSquaresQp qp = RandomProblem(rng, shape);
  EqualityElimination elimination(10, 4, 1, 3, 0);
  DenseQpProblem reduced = ReducedProblemFor(qp);
  LeastSquaresQp twice = qp;
  twice.eq_matrix.row(2) = twice.eq_matrix.row(1);
  EXPECT_FALSE(elimination.Eliminate(twice, &reduced));
  LeastSquaresQp not_a_number = qp;
  not_a_number.eq_matrix(1, 0) = std::nan("");
  EXPECT_FALSE(elimination.Eliminate(not_a_number, &reduced));
  EXPECT_TRUE(elimination.Eliminate(qp, &reduced));
  LeastSquaresQp out_of_bounds = qp;
  const int fixed = qp.eq_fixes[0];
  out_of_bounds.lower(fixed) = out_of_bounds.upper(fixed) = qp.eq_rhs(0) + 1.0;
  EXPECT_FALSE(elimination.Eliminate(out_of_bounds, &reduced)) << "infeasible: refused";
  DenseQpProblem wrong(9, 0, 3);
  EXPECT_THROW(elimination.Eliminate(qp, &wrong), std::invalid_argument);
}

}  // namespace
}  // namespace lipwalk::qp
