// The solver's statuses and its behaviour at the edges: infeasible, rank-deficient, degenerate,
// non-convex and invalid problems, the iteration limit, and the sign convention of multipliers.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "qp/dense_qp.h"
#include "qp_testing.h"

namespace lipwalk::qp {
namespace {

using testing::CheckKkt;
using testing::Gaussian;
using testing::kInf;
using testing::KktResiduals;
using testing::OracleAnswer;
using testing::RandomFeasibleProblem;
using testing::RandomProblemShape;
using testing::SolveWithAlglib;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
// As in dense_qp_oracle_test.cc: rounding level times conditioning, with a wide margin.
constexpr double kKktTolerance = 1e-8;

void ExpectKkt(const DenseQpProblem& problem, const DenseQpSolver& solver) {
  const KktResiduals kkt = CheckKkt(problem, solver);
  EXPECT_LE(kkt.primal, kKktTolerance);
  EXPECT_LE(kkt.stationarity, kKktTolerance);
  EXPECT_LE(kkt.complementarity, kKktTolerance);
}

// A cold solve by a solver of the problem's size reports infeasibility and still leaves a finite
// solution.
void ExpectInfeasible(const DenseQpProblem& problem) {
  DenseQpSolver solver(problem.num_variables(), problem.num_equalities(),
                       problem.num_inequalities());
  EXPECT_EQ(solver.Solve(problem).status, QpStatus::kInfeasible);
  EXPECT_TRUE(solver.solution().allFinite());
}

// min 1/2 |x|^2 - 1'x over x in [0, 1]^3 (n = 3), plus whatever a test adds.
DenseQpProblem SmallBoxProblem(int num_equalities, int num_inequalities) {
  DenseQpProblem problem(3, num_equalities, num_inequalities);
  problem.hessian.setIdentity();
  problem.gradient.setConstant(-1.0);
  problem.lower.setZero();
  problem.upper.setOnes();
  return problem;
}

RandomProblemShape IkShape() {
  RandomProblemShape shape;
  shape.num_variables = 34;
  shape.num_equalities = 8;
  shape.num_inequalities = 12;
  return shape;
}

TEST(DenseQpStatusTest, OneDimensionalProblemHasTheHandComputedSolutionAndMultiplierSign) {
  // min 1/2 x^2 - x s.t. x <= 0.5: x = 0.5, and H x + g + y = 0 gives y = +0.5 (upper side).
  DenseQpProblem problem(1, 0, 0);
  problem.hessian(0, 0) = 1.0;
  problem.gradient(0) = -1.0;
  problem.upper(0) = 0.5;
  DenseQpSolver solver(1, 0, 0);
  QpResult result = solver.Solve(problem);
  ASSERT_EQ(result.status, QpStatus::kSolved);
  EXPECT_DOUBLE_EQ(solver.solution()(0), 0.5);
  EXPECT_DOUBLE_EQ(solver.bound_multipliers()(0), 0.5);
  EXPECT_DOUBLE_EQ(result.objective, 0.125 - 0.5);
  EXPECT_EQ(result.active_set_size, 1);

  // The same through a general row -x >= -0.5 (a lower side): y = -0.5 on the row.
  DenseQpProblem as_row(1, 0, 1);
  as_row.hessian(0, 0) = 1.0;
  as_row.gradient(0) = -1.0;
  as_row.ineq_matrix(0, 0) = -1.0;
  as_row.ineq_lower(0) = -0.5;
  DenseQpSolver row_solver(1, 0, 1);
  result = row_solver.Solve(as_row);
  ASSERT_EQ(result.status, QpStatus::kSolved);
  EXPECT_DOUBLE_EQ(row_solver.solution()(0), 0.5);
  EXPECT_DOUBLE_EQ(row_solver.ineq_multipliers()(0), -0.5);
}

TEST(DenseQpStatusTest, UnconstrainedProblemIsTheNewtonStep) {
  std::mt19937_64 rng(1);
  DenseQpProblem problem(30, 0, 0);
  problem.hessian = testing::RandomSpd(rng, 30, -1.0, 1.0);
  problem.gradient = Gaussian(rng, 30, 1);
  DenseQpSolver solver(30, 0, 0);
  const QpResult result = solver.Solve(problem);
  ASSERT_EQ(result.status, QpStatus::kSolved);
  EXPECT_EQ(result.iterations, 0);
  EXPECT_EQ(result.active_set_size, 0);
  const Eigen::VectorXd newton = -problem.hessian.llt().solve(problem.gradient);
  EXPECT_LE((solver.solution() - newton).lpNorm<Eigen::Infinity>(), 1e-12);
}

TEST(DenseQpStatusTest, EmptyProblemSolves) {
  DenseQpProblem problem(0, 0, 0);
  DenseQpSolver solver(0, 0, 0);
  const QpResult result = solver.Solve(problem);
  EXPECT_EQ(result.status, QpStatus::kSolved);
  EXPECT_EQ(result.objective, 0.0);
}

TEST(DenseQpStatusTest, ContradictoryBoundsAndRowAreInfeasible) {
  // x in [0, 1]^3 and x0 + x1 + x2 >= 4.
  DenseQpProblem problem = SmallBoxProblem(0, 1);
  problem.ineq_matrix.setOnes();
  problem.ineq_lower(0) = 4.0;
  ExpectInfeasible(problem);
}

TEST(DenseQpStatusTest, ContradictoryRowsAreInfeasible) {
  // x0 + x1 <= 1 and 2 x0 + 2 x1 >= 3 (parallel rows), on a free problem.
  DenseQpProblem problem(3, 0, 2);
  problem.hessian.setIdentity();
  problem.ineq_matrix.row(0) << 1.0, 1.0, 0.0;
  problem.ineq_upper(0) = 1.0;
  problem.ineq_matrix.row(1) << 2.0, 2.0, 0.0;
  problem.ineq_lower(1) = 3.0;
  ExpectInfeasible(problem);
}

TEST(DenseQpStatusTest, EqualityOutsideTheBoundsIsInfeasible) {
  DenseQpProblem problem = SmallBoxProblem(1, 0);
  problem.eq_matrix.row(0) << 1.0, 0.0, 0.0;
  problem.eq_rhs(0) = 2.0;
  ExpectInfeasible(problem);
}

TEST(DenseQpStatusTest, InconsistentEqualitiesAreInfeasible) {
  // x0 + x1 = 1 and 2 x0 + 2 x1 = 3.
  DenseQpProblem problem = SmallBoxProblem(2, 0);
  problem.eq_matrix.row(0) << 1.0, 1.0, 0.0;
  problem.eq_rhs(0) = 1.0;
  problem.eq_matrix.row(1) << 2.0, 2.0, 0.0;
  problem.eq_rhs(1) = 3.0;
  ExpectInfeasible(problem);
}

TEST(DenseQpStatusTest, EqualBoundsContradictingAnEqualityAreInfeasible) {
  // x0 = 0.5 by an equality row and x0 in [0.7, 0.7] by its bounds.
  DenseQpProblem problem = SmallBoxProblem(1, 0);
  problem.eq_matrix.row(0) << 1.0, 0.0, 0.0;
  problem.eq_rhs(0) = 0.5;
  problem.lower(0) = problem.upper(0) = 0.7;
  DenseQpSolver solver(3, 1, 0);
  EXPECT_EQ(solver.Solve(problem).status, QpStatus::kInfeasible);
}

TEST(DenseQpStatusTest, ZeroRowsAreRedundantOrContradictory) {
  // 0' x = 0 and an infinite general row are no constraints; 0' x = 1 has no solution.
  DenseQpProblem problem = SmallBoxProblem(1, 1);
  DenseQpSolver solver(3, 1, 1);
  ASSERT_EQ(solver.Solve(problem).status, QpStatus::kSolved);
  EXPECT_LE((solver.solution() - Eigen::Vector3d::Ones()).norm(), 1e-12);
  problem.eq_rhs(0) = 1.0;
  EXPECT_EQ(solver.Solve(problem).status, QpStatus::kInfeasible);
  problem.eq_rhs(0) = 0.0;
  problem.ineq_lower(0) = 1.0;  // 0' x >= 1
  EXPECT_EQ(solver.Solve(problem).status, QpStatus::kInfeasible);
}

// Random IK-size problems made infeasible in three ways; ALGLIB must not find a solution either.
TEST(DenseQpStatusTest, RandomInfeasibleProblemsAreInfeasibleForBothSolvers) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 60; ++trial) {
    SCOPED_TRACE(trial);
    const RandomProblemShape shape = IkShape();
    DenseQpProblem problem = RandomFeasibleProblem(rng, shape);
    const int n = shape.num_variables;
    switch (trial % 3) {
      case 0: {
        // A general row that asks an equality row to be larger than it is.
        problem.ineq_matrix.row(0) = 3.0 * problem.eq_matrix.row(1);
        problem.ineq_lower(0) = 3.0 * problem.eq_rhs(1) + 0.1;
        problem.ineq_upper(0) = kInf;
        break;
      }
      case 1: {
        // A second copy of an equality row, rescaled, with a different right-hand side.
        problem.eq_matrix.row(0) = -2.0 * problem.eq_matrix.row(3);
        problem.eq_rhs(0) = -2.0 * problem.eq_rhs(3) + 0.05;
        break;
      }
      default: {
        // A row whose lower side is above its largest value over the box.
        const Eigen::VectorXd row = Gaussian(rng, n, 1);
        problem.lower = problem.lower.cwiseMax(-1.0);
        problem.upper = problem.upper.cwiseMin(1.0);
        problem.lower = problem.lower.cwiseMin(problem.upper);
        problem.ineq_matrix.row(1) = row.transpose();
        problem.ineq_lower(1) = row.cwiseAbs().sum() + 0.1;
        problem.ineq_upper(1) = kInf;
        break;
      }
    }
    DenseQpSolver solver(n, shape.num_equalities, shape.num_inequalities);
    const QpResult result = solver.Solve(problem);
    EXPECT_EQ(result.status, QpStatus::kInfeasible) << ToString(result.status);
    EXPECT_TRUE(solver.solution().allFinite());
    const OracleAnswer oracle = SolveWithAlglib(problem);
    EXPECT_LE(oracle.termination_type, 0);
  }
}

// Redundant but consistent equality rows (a duplicate, a scaled copy, a combination of two) give
// the solution of the problem without them; a slightly inconsistent right-hand side on any of
// them makes the problem infeasible.
TEST(DenseQpStatusTest, RedundantEqualitiesSolveAndInconsistentOnesAreInfeasible) {
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 30; ++trial) {
    SCOPED_TRACE(trial);
    const RandomProblemShape shape = IkShape();
    const DenseQpProblem reduced = RandomFeasibleProblem(rng, shape);
    const int n = shape.num_variables;
    const int m = shape.num_equalities;
    DenseQpProblem redundant(n, m + 3, shape.num_inequalities);
    redundant.hessian = reduced.hessian;
    redundant.gradient = reduced.gradient;
    redundant.lower = reduced.lower;
    redundant.upper = reduced.upper;
    redundant.ineq_matrix = reduced.ineq_matrix;
    redundant.ineq_lower = reduced.ineq_lower;
    redundant.ineq_upper = reduced.ineq_upper;
    redundant.eq_matrix.topRows(m) = reduced.eq_matrix;
    redundant.eq_rhs.head(m) = reduced.eq_rhs;
    redundant.eq_matrix.row(m) = reduced.eq_matrix.row(0);
    redundant.eq_rhs(m) = reduced.eq_rhs(0);
    redundant.eq_matrix.row(m + 1) = -7.0 * reduced.eq_matrix.row(1);
    redundant.eq_rhs(m + 1) = -7.0 * reduced.eq_rhs(1);
    redundant.eq_matrix.row(m + 2) = reduced.eq_matrix.row(2) + 0.5 * reduced.eq_matrix.row(3);
    redundant.eq_rhs(m + 2) = reduced.eq_rhs(2) + 0.5 * reduced.eq_rhs(3);

    DenseQpSolver reduced_solver(n, m, shape.num_inequalities);
    ASSERT_EQ(reduced_solver.Solve(reduced).status, QpStatus::kSolved);
    DenseQpSolver solver(n, m + 3, shape.num_inequalities);
    const QpResult result = solver.Solve(redundant);
    ASSERT_EQ(result.status, QpStatus::kSolved);
    ExpectKkt(redundant, solver);
    EXPECT_LE((solver.solution() - reduced_solver.solution()).lpNorm<Eigen::Infinity>(), 1e-9);
    const OracleAnswer oracle = SolveWithAlglib(reduced);
    EXPECT_LE((solver.solution() - oracle.x).lpNorm<Eigen::Infinity>(), 1e-6);

    for (int extra = 0; extra < 3; ++extra) {
      DenseQpProblem inconsistent = redundant;
      inconsistent.eq_rhs(m + extra) += 1e-3;
      EXPECT_EQ(solver.Solve(inconsistent).status, QpStatus::kInfeasible) << extra;
      EXPECT_TRUE(solver.solution().allFinite());
    }
  }
}

// Degenerate problems: duplicated general rows, rows that repeat a bound, and a solution at a
// vertex where more than n constraints are active (some with zero multipliers).
TEST(DenseQpStatusTest, DuplicatedConstraintsSolveLikeTheOriginal) {
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 50; ++trial) {
    SCOPED_TRACE(trial);
    RandomProblemShape shape = IkShape();
    shape.num_inequalities = 6;
    const DenseQpProblem original = RandomFeasibleProblem(rng, shape);
    const int n = shape.num_variables;
    DenseQpProblem duplicated(n, shape.num_equalities, 6 + 6 + 4);
    duplicated.hessian = original.hessian;
    duplicated.gradient = original.gradient;
    duplicated.eq_matrix = original.eq_matrix;
    duplicated.eq_rhs = original.eq_rhs;
    duplicated.lower = original.lower;
    duplicated.upper = original.upper;
    for (int copy = 0; copy < 2; ++copy) {
      // The second copy is scaled by 2: the same constraint, another row.
      const double scale = copy == 0 ? 1.0 : 2.0;
      duplicated.ineq_matrix.middleRows(6 * copy, 6) = scale * original.ineq_matrix;
      duplicated.ineq_lower.segment(6 * copy, 6) = scale * original.ineq_lower;
      duplicated.ineq_upper.segment(6 * copy, 6) = scale * original.ineq_upper;
    }
    for (int k = 0; k < 4; ++k) {
      // Rows e_i' x in [lower_i, upper_i]: the bounds of the first four variables again.
      duplicated.ineq_matrix.row(12 + k).setZero();
      duplicated.ineq_matrix(12 + k, k) = 1.0;
      duplicated.ineq_lower(12 + k) = original.lower(k);
      duplicated.ineq_upper(12 + k) = original.upper(k);
    }
    DenseQpSolver original_solver(n, shape.num_equalities, 6);
    ASSERT_EQ(original_solver.Solve(original).status, QpStatus::kSolved);
    DenseQpSolver solver(n, shape.num_equalities, 16);
    const QpResult result = solver.Solve(duplicated);
    ASSERT_EQ(result.status, QpStatus::kSolved);
    ExpectKkt(duplicated, solver);
    EXPECT_LE((solver.solution() - original_solver.solution()).lpNorm<Eigen::Infinity>(), 1e-8);
    const OracleAnswer oracle = SolveWithAlglib(duplicated);
    ASSERT_GT(oracle.termination_type, 0);
    EXPECT_LE((solver.solution() - oracle.x).lpNorm<Eigen::Infinity>(), 1e-6);
  }
}

TEST(DenseQpStatusTest, OverdeterminedVertexSolves) {
  // The solution is the point x0 at which every lower bound is active with a positive
  // multiplier (g = -H x0 + mu, mu > 0), and 10 general rows also pass through x0: 6 with a
  // lower side there (weakly active, zero multiplier at the solution), 4 with an upper side
  // there, so n + 10 constraints hold with equality at the solution.
  std::mt19937_64 rng(21);
  const int n = 32;
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE(trial);
    DenseQpProblem problem(n, 0, 10);
    problem.hessian = testing::RandomSpd(rng, n, -1.0, 1.0);
    Eigen::VectorXd x0(n);
    Eigen::VectorXd mu(n);
    for (int i = 0; i < n; ++i) {
      x0(i) = testing::Uniform(rng, -1.0, 1.0);
      mu(i) = testing::Uniform(rng, 0.5, 2.0);
    }
    problem.gradient = -problem.hessian * x0 + mu;
    problem.lower = x0;
    problem.upper = x0.array() + 1.0;
    // Rows with non-negative coefficients grow into the box, so lower sides through x0 hold
    // there and upper sides through x0 are cut by the box only at x0 itself.
    problem.ineq_matrix = Gaussian(rng, 10, n).cwiseAbs();
    const Eigen::VectorXd at_vertex = problem.ineq_matrix * x0;
    for (int j = 0; j < 10; ++j) {
      if (j < 6) {
        problem.ineq_lower(j) = at_vertex(j);
      } else {
        problem.ineq_upper(j) = at_vertex(j);
      }
    }
    DenseQpSolver solver(n, 0, 10);
    const QpResult result = solver.Solve(problem);
    ASSERT_EQ(result.status, QpStatus::kSolved);
    ExpectKkt(problem, solver);
    EXPECT_LE((solver.solution() - x0).lpNorm<Eigen::Infinity>(), 1e-9);
    EXPECT_LE(result.active_set_size, n);
    const OracleAnswer oracle = SolveWithAlglib(problem);
    ASSERT_GT(oracle.termination_type, 0);
    EXPECT_LE((solver.solution() - oracle.x).lpNorm<Eigen::Infinity>(), 1e-6);
  }
}

TEST(DenseQpStatusTest, EqualSidesActAsEqualities) {
  // Bounds [0.25, 0.25] on x0 and a row x1 + x2 in [0.5, 0.5]: the multipliers take either sign.
  DenseQpProblem problem = SmallBoxProblem(0, 1);
  problem.lower(0) = problem.upper(0) = 0.25;
  problem.ineq_matrix.row(0) << 0.0, 1.0, 1.0;
  problem.ineq_lower(0) = problem.ineq_upper(0) = 0.5;
  DenseQpSolver solver(3, 0, 1);
  const QpResult result = solver.Solve(problem);
  ASSERT_EQ(result.status, QpStatus::kSolved);
  EXPECT_NEAR(solver.solution()(0), 0.25, 1e-14);
  EXPECT_NEAR(solver.solution()(1), 0.25, 1e-14);
  EXPECT_NEAR(solver.solution()(2), 0.25, 1e-14);
  EXPECT_NEAR(solver.bound_multipliers()(0), 0.75, 1e-14);
  EXPECT_NEAR(solver.ineq_multipliers()(0), 0.75, 1e-14);
  EXPECT_EQ(result.active_set_size, 2);
  ExpectKkt(problem, solver);
}

TEST(DenseQpStatusTest, SingularHessianIsNonConvexByDefaultAndSolvesWithRegularization) {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE(trial);
    RandomProblemShape shape = IkShape();
    DenseQpProblem problem = RandomFeasibleProblem(rng, shape);
    const int n = shape.num_variables;
    // PSD with a null space of dimension 3; every bound finite so that the problem is bounded.
    const Eigen::MatrixXd factor = Gaussian(rng, n, n - 3);
    problem.hessian = factor * factor.transpose();
    problem.lower = problem.lower.cwiseMax(-2.0);
    problem.upper = problem.upper.cwiseMin(2.0);
    problem.lower = problem.lower.cwiseMin(problem.upper);

    DenseQpSolver solver(n, shape.num_equalities, shape.num_inequalities);
    const Eigen::VectorXd before = solver.solution();
    EXPECT_EQ(solver.Solve(problem).status, QpStatus::kNonConvex);
    EXPECT_EQ(solver.solution(), before);

    // With H + 1e-9 I the answer is within O(1e-9 |x|^2) of the true optimum in objective.
    QpOptions options;
    options.regularization = 1e-9;
    solver.set_options(options);
    const QpResult result = solver.Solve(problem);
    ASSERT_EQ(result.status, QpStatus::kSolved);
    const KktResiduals kkt = CheckKkt(problem, solver);
    EXPECT_LE(kkt.primal, kKktTolerance);
    EXPECT_LE(kkt.complementarity, kKktTolerance);
    EXPECT_LE(kkt.stationarity, 1e-7);  // the regularization's own term, 1e-9 |x|
    const OracleAnswer oracle = SolveWithAlglib(problem);
    ASSERT_GT(oracle.termination_type, 0);
    EXPECT_LE(result.objective - oracle.objective, 1e-6 * (1.0 + std::abs(oracle.objective)));
  }
}

TEST(DenseQpStatusTest, IndefiniteOrZeroHessianIsNonConvex) {
  DenseQpProblem problem = SmallBoxProblem(0, 0);
  DenseQpSolver solver(3, 0, 0);
  QpOptions regularized;
  regularized.regularization = 1e-6;
  for (const QpOptions& options : {QpOptions(), regularized}) {
    solver.set_options(options);
    problem.hessian = Eigen::Vector3d(1.0, -0.5, 1.0).asDiagonal();
    EXPECT_EQ(solver.Solve(problem).status, QpStatus::kNonConvex);
    problem.hessian = -Eigen::Matrix3d::Identity();
    EXPECT_EQ(solver.Solve(problem).status, QpStatus::kNonConvex);
    problem.hessian << 1.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0;  // eigenvalues 3, 1, -1
    EXPECT_EQ(solver.Solve(problem).status, QpStatus::kNonConvex);
  }
  solver.set_options(QpOptions());
  problem.hessian.setZero();
  EXPECT_EQ(solver.Solve(problem).status, QpStatus::kNonConvex);
  EXPECT_TRUE(solver.solution().allFinite());
}

TEST(DenseQpStatusTest, InvalidInputIsRejectedAndLeavesTheSolutionUnchanged) {
  DenseQpProblem valid = SmallBoxProblem(1, 1);
  valid.eq_matrix.row(0) << 1.0, -1.0, 0.0;
  valid.ineq_matrix.row(0) << 1.0, 1.0, 1.0;
  valid.ineq_upper(0) = 2.0;
  DenseQpSolver solver(3, 1, 1);
  ASSERT_EQ(solver.Solve(valid).status, QpStatus::kSolved);
  const Eigen::VectorXd solved = solver.solution();

  const auto expect_invalid = [&](const DenseQpProblem& problem, const char* what) {
    EXPECT_EQ(solver.Solve(problem).status, QpStatus::kInvalidInput) << what;
    EXPECT_EQ(solver.solution(), solved) << what;
  };
  for (const double bad : {kNan, kInf, -kInf}) {
    DenseQpProblem p = valid;
    p.hessian(1, 0) = bad;
    expect_invalid(p, "H");
    p = valid;
    p.gradient(2) = bad;
    expect_invalid(p, "g");
    p = valid;
    p.eq_matrix(0, 1) = bad;
    expect_invalid(p, "A_eq");
    p = valid;
    p.eq_rhs(0) = bad;
    expect_invalid(p, "b_eq");
    p = valid;
    p.ineq_matrix(0, 2) = bad;
    expect_invalid(p, "C");
  }
  DenseQpProblem p = valid;
  p.lower(0) = kNan;
  expect_invalid(p, "lower NaN");
  p = valid;
  p.upper(1) = kNan;
  expect_invalid(p, "upper NaN");
  p = valid;
  p.ineq_lower(0) = kNan;
  expect_invalid(p, "c_lower NaN");
  p = valid;
  p.ineq_upper(0) = kNan;
  expect_invalid(p, "c_upper NaN");
  p = valid;
  p.lower(2) = 0.6;
  p.upper(2) = 0.5;
  expect_invalid(p, "lower > upper");
  p = valid;
  p.ineq_lower(0) = 3.0;
  expect_invalid(p, "c_lower > c_upper");
  p = valid;
  p.lower(0) = kInf;
  p.upper(0) = kInf;
  expect_invalid(p, "lower = +inf");
  p = valid;
  p.ineq_lower(0) = -kInf;
  p.ineq_upper(0) = -kInf;
  expect_invalid(p, "c_upper = -inf");
  expect_invalid(DenseQpProblem(3, 1, 2), "more rows than the solver");
  expect_invalid(DenseQpProblem(4, 1, 1), "more variables than the solver");
  p = valid;
  p.hessian.resize(3, 2);
  expect_invalid(p, "H not square");
}

TEST(DenseQpStatusTest, ConstructorRejectsNegativeSizesAndBadOptions) {
  EXPECT_THROW(DenseQpSolver(-1, 0, 0), std::invalid_argument);
  QpOptions options;
  options.feasibility_tolerance = kNan;
  EXPECT_THROW(DenseQpSolver(3, 0, 0, options), std::invalid_argument);
  options = QpOptions();
  options.max_iterations = -1;
  EXPECT_THROW(DenseQpSolver(3, 0, 0, options), std::invalid_argument);
  EXPECT_THROW(DenseQpProblem(2, -1, 0), std::invalid_argument);
}

TEST(DenseQpStatusTest, IterationLimitStopsWithAFiniteIterate) {
  std::mt19937_64 rng(3);
  const RandomProblemShape shape = IkShape();
  const DenseQpProblem problem = RandomFeasibleProblem(rng, shape);
  DenseQpSolver solver(shape.num_variables, shape.num_equalities, shape.num_inequalities);
  const QpResult full = solver.Solve(problem, QpStart::kCold);
  ASSERT_EQ(full.status, QpStatus::kSolved);
  ASSERT_GT(full.iterations, 4);
  for (const int limit : {0, 1, 4, full.iterations - 1}) {
    QpOptions options;
    options.max_iterations = limit;
    DenseQpSolver limited(shape.num_variables, shape.num_equalities, shape.num_inequalities,
                          options);
    const QpResult result = limited.Solve(problem);
    EXPECT_EQ(result.status, QpStatus::kIterationLimit) << limit;
    EXPECT_EQ(result.iterations, limit);
    EXPECT_TRUE(limited.solution().allFinite());
    EXPECT_TRUE(std::isfinite(result.objective));
    // The last iterate satisfies the equalities, which entered the working set first.
    EXPECT_LE((problem.eq_matrix * limited.solution() - problem.eq_rhs).lpNorm<Eigen::Infinity>(),
              1e-9);
  }
  QpOptions enough;
  enough.max_iterations = full.iterations;
  DenseQpSolver exact(shape.num_variables, shape.num_equalities, shape.num_inequalities, enough);
  EXPECT_EQ(exact.Solve(problem).status, QpStatus::kSolved);
}

// The dual method starts at the unconstrained minimum -H^{-1} g; the documented range is up to
// 1e10 times farther out than the feasible region (the header's note on scaling). Through that
// range the answer still satisfies the KKT conditions.
TEST(DenseQpStatusTest, SolvesWhenTheUnconstrainedMinimumIsFarOutside) {
  std::mt19937_64 rng(73);
  for (int trial = 0; trial < 60; ++trial) {
    SCOPED_TRACE(trial);
    const RandomProblemShape shape = IkShape();
    DenseQpProblem problem = RandomFeasibleProblem(rng, shape);
    problem.gradient *= std::pow(10.0, (trial % 6) * 2.0);  // |g| up to 1e11, H ~ 1e-2..1e2
    DenseQpSolver solver(shape.num_variables, shape.num_equalities, shape.num_inequalities);
    ASSERT_EQ(solver.Solve(problem).status, QpStatus::kSolved);
    ExpectKkt(problem, solver);
  }
}

// Whatever the data (badly scaled by up to 1e+-100, contradictory, singular, wrong-signed), every
// status comes with a finite x, objective and multipliers.
TEST(DenseQpStatusTest, NeverReturnsNaNOnWildlyScaledProblems) {
  std::mt19937_64 rng(71);
  int solved = 0;
  for (int trial = 0; trial < 300; ++trial) {
    SCOPED_TRACE(trial);
    const RandomProblemShape shape = IkShape();
    DenseQpProblem problem = RandomFeasibleProblem(rng, shape);
    const auto scale = [&] { return std::pow(10.0, testing::Uniform(rng, -100.0, 100.0)); };
    problem.hessian *= scale();
    problem.gradient *= scale();
    const double eq_scale = scale();
    problem.eq_matrix *= eq_scale;
    problem.eq_rhs *= eq_scale;
    for (int j = 0; j < shape.num_inequalities; ++j) {
      const double row_scale = scale();
      problem.ineq_matrix.row(j) *= row_scale;
      problem.ineq_lower(j) *= row_scale;
      problem.ineq_upper(j) *= row_scale;
    }
    if (trial % 4 == 1) {
      problem.hessian(0, 0) = -problem.hessian(0, 0);
    } else if (trial % 4 == 2) {
      problem.ineq_matrix.row(0) = problem.eq_matrix.row(0);
      problem.ineq_lower(0) = problem.eq_rhs(0) + 1.0 + std::abs(problem.eq_rhs(0));
      problem.ineq_upper(0) = kInf;
    }
    DenseQpSolver solver(shape.num_variables, shape.num_equalities, shape.num_inequalities);
    for (const QpStart start : {QpStart::kCold, QpStart::kWarm}) {
      const QpResult result = solver.Solve(problem, start);
      solved += result.status == QpStatus::kSolved;
      EXPECT_TRUE(solver.solution().allFinite()) << ToString(result.status);
      EXPECT_TRUE(std::isfinite(result.objective)) << ToString(result.status);
      EXPECT_TRUE(solver.eq_multipliers().allFinite());
      EXPECT_TRUE(solver.bound_multipliers().allFinite());
      EXPECT_TRUE(solver.ineq_multipliers().allFinite());
    }
  }
  std::printf("wild scaling: %d of 600 solves kSolved\n", solved);
}

}  // namespace
}  // namespace lipwalk::qp
