// Warm start: on a sequence of slowly changing problems (as the IK sees from one tick to the
// next) a warm solve gives the cold solve's answer in no more iterations; a poor or stale warm
// set only costs iterations, never correctness.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "qp/dense_qp.h"
#include "qp_testing.h"

namespace lipwalk::qp {
namespace {

using testing::Gaussian;
using testing::kInf;
using testing::RandomFeasibleProblem;
using testing::RandomProblemShape;

// Two independent solves of the same strictly convex problem end on the same working set or on
// an equivalent one; either way the minimizer is unique and both reach it to rounding.
constexpr double kSameAnswer = 1e-9;

// A problem whose data move smoothly with `phase`: the feasible point, the gradient and the
// constraint rows all drift, like Jacobians and targets along a walking step.
struct DriftingProblem {
  DenseQpProblem base;
  Eigen::VectorXd point;
  Eigen::VectorXd point_drift;
  Eigen::VectorXd gradient_drift;
  Eigen::MatrixXd eq_drift;
  Eigen::MatrixXd row_drift;

  DriftingProblem(std::mt19937_64& rng, const RandomProblemShape& shape) {
    base = RandomFeasibleProblem(rng, shape, &point);
    const int n = shape.num_variables;
    point_drift = 0.3 * Gaussian(rng, n, 1);
    gradient_drift = 0.3 * shape.gradient_scale * Gaussian(rng, n, 1);
    eq_drift = 0.1 * Gaussian(rng, shape.num_equalities, n);
    row_drift = 0.1 * Gaussian(rng, shape.num_inequalities, n);
  }

  // Keeps each bound's and row's offset from the feasible point, so every instance is feasible.
  void Instance(double phase, DenseQpProblem* problem) const {
    const double s = std::sin(phase);
    const Eigen::VectorXd moved = point + s * point_drift;
    *problem = base;
    problem->gradient = base.gradient + std::sin(1.7 * phase) * gradient_drift;
    problem->eq_matrix = base.eq_matrix + s * eq_drift;
    problem->eq_rhs = problem->eq_matrix * moved;
    problem->lower = base.lower - point + moved;
    problem->upper = base.upper - point + moved;
    problem->ineq_matrix = base.ineq_matrix + s * row_drift;
    const Eigen::VectorXd offset = base.ineq_matrix * point;
    const Eigen::VectorXd moved_values = problem->ineq_matrix * moved;
    problem->ineq_lower = base.ineq_lower - offset + moved_values;
    problem->ineq_upper = base.ineq_upper - offset + moved_values;
  }
};

TEST(DenseQpWarmStartTest, SlowlyChangingSequenceSameAnswerInNoMoreIterations) {
  std::mt19937_64 rng(31);
  long warm_total = 0;
  long cold_total = 0;
  int solves = 0;
  for (int sequence = 0; sequence < 8; ++sequence) {
    RandomProblemShape shape;
    shape.num_variables = 32 + sequence;
    shape.num_equalities = 6 + sequence % 4;
    shape.num_inequalities = 8 + 2 * sequence;
    shape.gradient_scale = sequence % 2 == 0 ? 10.0 : 1.0;
    const DriftingProblem drifting(rng, shape);
    DenseQpProblem problem(shape.num_variables, shape.num_equalities, shape.num_inequalities);
    DenseQpSolver warm(shape.num_variables, shape.num_equalities, shape.num_inequalities);
    DenseQpSolver cold(shape.num_variables, shape.num_equalities, shape.num_inequalities);
    for (int tick = 0; tick < 100; ++tick) {
      SCOPED_TRACE(::testing::Message() << "sequence " << sequence << " tick " << tick);
      drifting.Instance(0.005 * tick, &problem);
      const QpResult warm_result = warm.Solve(problem, QpStart::kWarm);
      const QpResult cold_result = cold.Solve(problem, QpStart::kCold);
      ASSERT_EQ(warm_result.status, QpStatus::kSolved);
      ASSERT_EQ(cold_result.status, QpStatus::kSolved);
      EXPECT_LE((warm.solution() - cold.solution()).lpNorm<Eigen::Infinity>(),
                kSameAnswer * (1.0 + cold.solution().lpNorm<Eigen::Infinity>()));
      EXPECT_NEAR(warm_result.objective, cold_result.objective,
                  kSameAnswer * (1.0 + std::abs(cold_result.objective)));
      EXPECT_LE(warm_result.iterations, cold_result.iterations);
      if (tick > 0) {
        warm_total += warm_result.iterations;
        cold_total += cold_result.iterations;
        ++solves;
      }
    }
  }
  std::printf("warm start: %.2f iterations per solve, cold %.2f (%d solves)\n",
              static_cast<double>(warm_total) / solves, static_cast<double>(cold_total) / solves,
              solves);
  EXPECT_LT(warm_total * 4, cold_total);
}

TEST(DenseQpWarmStartTest, UnchangedProblemNeedsNoIteration) {
  std::mt19937_64 rng(37);
  RandomProblemShape shape;
  const DenseQpProblem problem = RandomFeasibleProblem(rng, shape);
  DenseQpSolver solver(shape.num_variables, shape.num_equalities, shape.num_inequalities);
  const QpResult first = solver.Solve(problem);
  ASSERT_EQ(first.status, QpStatus::kSolved);
  ASSERT_GT(first.iterations, 0);
  const Eigen::VectorXd solution = solver.solution();
  const QpResult again = solver.Solve(problem);
  ASSERT_EQ(again.status, QpStatus::kSolved);
  EXPECT_EQ(again.iterations, 0);
  EXPECT_EQ(again.active_set_size, first.active_set_size);
  EXPECT_LE((solver.solution() - solution).lpNorm<Eigen::Infinity>(), kSameAnswer);

  solver.ClearWarmStart();
  EXPECT_EQ(solver.Solve(problem).iterations, first.iterations);
}

// The warm set of one problem used on an unrelated one (a wrong guess, as after a contact
// switch), and on problems where some of its constraints vanished (a side became infinite) or
// turned into equalities (equal sides): same answer as cold.
TEST(DenseQpWarmStartTest, WrongOrStaleWarmSetStillGivesTheColdAnswer) {
  std::mt19937_64 rng(41);
  RandomProblemShape shape;
  shape.num_inequalities = 12;
  DenseQpSolver warm(shape.num_variables, shape.num_equalities, shape.num_inequalities);
  DenseQpSolver cold(shape.num_variables, shape.num_equalities, shape.num_inequalities);
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE(trial);
    Eigen::VectorXd point;
    DenseQpProblem problem = RandomFeasibleProblem(rng, shape, &point);
    if (trial % 3 == 1) {
      // Lower sides made infinite: warm codes of the previous problem that no longer exist.
      problem.lower.head(10).setConstant(-kInf);
      problem.ineq_lower.head(4).setConstant(-kInf);
    } else if (trial % 3 == 2) {
      // Bounds with equal sides: warm codes that are now equalities.
      problem.lower.head(6) = point.head(6);
      problem.upper.head(6) = point.head(6);
    }
    const QpResult warm_result = warm.Solve(problem, QpStart::kWarm);
    const QpResult cold_result = cold.Solve(problem, QpStart::kCold);
    ASSERT_EQ(warm_result.status, QpStatus::kSolved);
    ASSERT_EQ(cold_result.status, QpStatus::kSolved);
    EXPECT_LE((warm.solution() - cold.solution()).lpNorm<Eigen::Infinity>(),
              kSameAnswer * (1.0 + cold.solution().lpNorm<Eigen::Infinity>()));
  }
}

// A failed solve keeps the warm set of the last successful one.
TEST(DenseQpWarmStartTest, FailedSolveDoesNotSpoilTheWarmSet) {
  std::mt19937_64 rng(43);
  RandomProblemShape shape;
  const DenseQpProblem problem = RandomFeasibleProblem(rng, shape);
  DenseQpSolver solver(shape.num_variables, shape.num_equalities, shape.num_inequalities);
  ASSERT_EQ(solver.Solve(problem).status, QpStatus::kSolved);
  DenseQpProblem infeasible = problem;
  infeasible.ineq_matrix.row(0) = problem.eq_matrix.row(0);
  infeasible.ineq_lower(0) = problem.eq_rhs(0) + 1.0;
  infeasible.ineq_upper(0) = kInf;
  ASSERT_EQ(solver.Solve(infeasible).status, QpStatus::kInfeasible);
  const QpResult again = solver.Solve(problem);
  ASSERT_EQ(again.status, QpStatus::kSolved);
  EXPECT_EQ(again.iterations, 0);
}

}  // namespace
}  // namespace lipwalk::qp
