// The property of the solver on random IK-size problems: its answer satisfies the KKT conditions
// (which, the problem being strictly convex, make it the unique minimizer) and agrees with an
// independent solver, ALGLIB's dense interior-point method.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "qp/dense_qp.h"
#include "qp_testing.h"

namespace lipwalk::qp {
namespace {

using testing::CheckKkt;
using testing::KktResiduals;
using testing::OracleAnswer;
using testing::RandomFeasibleProblem;
using testing::RandomProblemShape;
using testing::SolveWithAlglib;
using testing::UniformInt;

// Tolerances, and why:
//   - KKT residuals (scaled as in qp_testing.h): our solution comes from a backward-stable
//     factorization of the final working set, so they sit at rounding level times the
//     conditioning (cond H <= 1e4 here, 1e8 in the second test); 1e-8 leaves a wide margin and
//     still fails any wrong working set, whose residuals are O(1).
//   - Objective and solution: ALGLIB's IPM stops at relative primal and dual infeasibility and
//     complementarity gap 1e-11, and converges superlinearly at the end, so its answer is
//     accurate to about that times the conditioning; ours is exact to rounding. The worst
//     differences measured over these problems are about 1e-10 on both: 1e-8 (objective,
//     relative) and 1e-6 (solution, relative to its size) keep two and four orders of margin.
constexpr double kKktTolerance = 1e-8;
constexpr double kObjectiveTolerance = 1e-8;
constexpr double kSolutionTolerance = 1e-6;

struct Statistics {
  int solved = 0;
  double worst_objective = 0.0;
  double worst_solution = 0.0;
  double worst_kkt = 0.0;
  int max_iterations = 0;
  int min_active = 1 << 30;
  int max_active = 0;
};

void CheckAgainstOracle(const DenseQpProblem& problem, DenseQpSolver& solver, QpStart start,
                        Statistics* statistics) {
  const QpResult result = solver.Solve(problem, start);
  ASSERT_EQ(result.status, QpStatus::kSolved) << ToString(result.status);
  const KktResiduals kkt = CheckKkt(problem, solver);
  EXPECT_LE(kkt.primal, kKktTolerance);
  EXPECT_LE(kkt.stationarity, kKktTolerance);
  EXPECT_LE(kkt.complementarity, kKktTolerance);

  const OracleAnswer oracle = SolveWithAlglib(problem);
  ASSERT_GT(oracle.termination_type, 0);
  const double objective_error =
      std::abs(result.objective - oracle.objective) / (1.0 + std::abs(oracle.objective));
  const double solution_error = (solver.solution() - oracle.x).lpNorm<Eigen::Infinity>() /
                                (1.0 + oracle.x.lpNorm<Eigen::Infinity>());
  EXPECT_LE(objective_error, kObjectiveTolerance);
  EXPECT_LE(solution_error, kSolutionTolerance);
  EXPECT_NEAR(result.objective, testing::Objective(problem, solver.solution()),
              1e-12 * (1.0 + std::abs(result.objective)));

  ++statistics->solved;
  statistics->worst_objective = std::max(statistics->worst_objective, objective_error);
  statistics->worst_solution = std::max(statistics->worst_solution, solution_error);
  statistics->worst_kkt =
      std::max({statistics->worst_kkt, kkt.primal, kkt.stationarity, kkt.complementarity});
  statistics->max_iterations = std::max(statistics->max_iterations, result.iterations);
  statistics->min_active = std::min(statistics->min_active, result.active_set_size);
  statistics->max_active = std::max(statistics->max_active, result.active_set_size);
}

void Report(const char* name, const Statistics& statistics) {
  std::printf(
      "%s: %d solved; worst objective %.1e, solution %.1e, KKT %.1e; max iterations %d, "
      "active set %d to %d\n",
      name, statistics.solved, statistics.worst_objective, statistics.worst_solution,
      statistics.worst_kkt, statistics.max_iterations, statistics.min_active,
      statistics.max_active);
}

// `trials` random feasible problems, each of the shape `shape_of(rng, trial)` drawn from one
// engine seeded with `seed`, each solved cold by a solver of its size and checked against the
// oracle; stops at the first failing trial, then prints the statistics under `name`.
template <typename ShapeOf>
void CheckRandomProblemsAgainstOracle(const char* name, std::uint64_t seed, int trials,
                                      ShapeOf shape_of) {
  std::mt19937_64 rng(seed);
  Statistics statistics;
  for (int trial = 0; trial < trials; ++trial) {
    const RandomProblemShape shape = shape_of(rng, trial);
    const DenseQpProblem problem = RandomFeasibleProblem(rng, shape);
    DenseQpSolver solver(shape.num_variables, shape.num_equalities, shape.num_inequalities);
    SCOPED_TRACE(trial);
    CheckAgainstOracle(problem, solver, QpStart::kCold, &statistics);
    if (::testing::Test::HasFailure()) {
      break;
    }
  }
  Report(name, statistics);
}

// 1000 problems of IK size: 30-40 variables, 6-12 equalities, bounds on every variable, 0-20
// general rows; each size gets its own solver, as the IK would have. The scale of g and the
// distance of the constraints from the feasible point vary over two and three decades, so that
// the solutions range from vertices (n active constraints) to about 25 free directions.
TEST(DenseQpOracleTest, RandomIkSizeProblemsAgreeWithAlglibAndSatisfyKkt) {
  CheckRandomProblemsAgainstOracle("random IK-size", 20240603, 1000, [](std::mt19937_64& rng, int) {
    RandomProblemShape shape;
    shape.num_variables = UniformInt(rng, 30, 40);
    shape.num_equalities = UniformInt(rng, 6, 12);
    shape.num_inequalities = UniformInt(rng, 0, 20);
    shape.gradient_scale = std::pow(10.0, testing::Uniform(rng, -2.0, 1.0));
    shape.side_distance = std::pow(10.0, testing::Uniform(rng, -1.0, 1.0));
    return shape;
  });
}

// The same property with the badly conditioned Hessians of weighted IK tasks (cond up to 1e8)
// and, in alternation, small gradients and distant constraints (few of them active), to cover
// both ends.
TEST(DenseQpOracleTest, IllConditionedAndLightlyConstrainedProblemsAgree) {
  CheckRandomProblemsAgainstOracle("conditioning", 77, 100, [](std::mt19937_64& rng, int trial) {
    RandomProblemShape shape;
    shape.num_variables = UniformInt(rng, 30, 40);
    shape.num_equalities = UniformInt(rng, 6, 12);
    shape.num_inequalities = UniformInt(rng, 0, 20);
    const bool ill_conditioned = trial % 2 == 0;
    shape.min_eigenvalue_log10 = ill_conditioned ? -4.0 : -1.0;
    shape.max_eigenvalue_log10 = ill_conditioned ? 4.0 : 1.0;
    shape.gradient_scale = ill_conditioned ? 10.0 : 0.1;
    shape.side_distance = ill_conditioned ? 0.5 : 5.0;
    return shape;
  });
}

}  // namespace
}  // namespace lipwalk::qp
