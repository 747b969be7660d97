// DenseQpSolver::Solve() allocates no heap memory, on every path (cold, warm, each failure).
//
// Counting operator new alone would miss Eigen, whose dynamic matrices allocate with malloc: the
// counter of ../common/heap_counter.h interposes the C allocator itself. It defines malloc, so
// this must stay the only file of test_qp that includes it. Under a sanitizer, which interposes
// malloc itself, the tests skip.

#include <gtest/gtest.h>

#include <cstddef>
#include <limits>
#include <memory>
#include <random>

#include "../common/heap_counter.h"
#include "qp/dense_qp.h"
#include "qp/equality_elimination.h"
#include "qp_testing.h"

namespace lipwalk::qp {
namespace {

using test_support::HeapAllocations;
using test_support::HeapCounter;

using testing::RandomFeasibleProblem;
using testing::RandomProblemShape;

// Opaque to the optimizer, so that the allocations of the counter's own test are not elided.
void Escape(const void* pointer) { asm volatile("" : : "g"(pointer) : "memory"); }

long AllocationsDuring(DenseQpSolver& solver, const DenseQpProblem& problem, QpStart start,
                       QpResult* result) {
  const long before = HeapAllocations();
  *result = solver.Solve(problem, start);
  return HeapAllocations() - before;
}

TEST(DenseQpAllocationTest, CounterSeesEigenAndOperatorNew) {
  if (!HeapCounter::Available()) GTEST_SKIP() << "the malloc counter needs glibc and no sanitizer";
  long before = HeapAllocations();
  {
    Eigen::VectorXd vector(64);
    Escape(vector.data());
  }
  EXPECT_GT(HeapAllocations() - before, 0);
  before = HeapAllocations();
  {
    const auto owned = std::make_unique<int>(1);
    Escape(owned.get());
  }
  EXPECT_GT(HeapAllocations() - before, 0);
}

TEST(DenseQpAllocationTest, SolveAllocatesNothingOnAnyPath) {
  if (!HeapCounter::Available()) GTEST_SKIP() << "the malloc counter needs glibc and no sanitizer";
  std::mt19937_64 rng(53);
  RandomProblemShape shape;
  shape.num_variables = 32;
  shape.num_equalities = 6;
  shape.num_inequalities = 8;
  const int n = shape.num_variables;
  const DenseQpProblem problem = RandomFeasibleProblem(rng, shape);
  DenseQpProblem next = problem;
  next.gradient *= 1.01;
  DenseQpProblem infeasible = problem;
  infeasible.eq_matrix.row(1) = infeasible.eq_matrix.row(0);
  DenseQpProblem non_convex = problem;
  non_convex.hessian(0, 0) = -1.0;
  DenseQpProblem invalid = problem;
  invalid.gradient(3) = std::numeric_limits<double>::quiet_NaN();
  DenseQpProblem wrong_size(n + 1, shape.num_equalities, shape.num_inequalities);

  DenseQpSolver solver(n, shape.num_equalities, shape.num_inequalities);
  QpOptions few;
  few.max_iterations = 2;
  DenseQpSolver limited(n, shape.num_equalities, shape.num_inequalities, few);
  QpResult result;

  EXPECT_EQ(AllocationsDuring(solver, problem, QpStart::kCold, &result), 0);
  EXPECT_EQ(result.status, QpStatus::kSolved);
  EXPECT_EQ(AllocationsDuring(solver, next, QpStart::kWarm, &result), 0);
  EXPECT_EQ(result.status, QpStatus::kSolved);
  EXPECT_EQ(AllocationsDuring(solver, infeasible, QpStart::kWarm, &result), 0);
  EXPECT_EQ(result.status, QpStatus::kInfeasible);
  EXPECT_EQ(AllocationsDuring(solver, non_convex, QpStart::kWarm, &result), 0);
  EXPECT_EQ(result.status, QpStatus::kNonConvex);
  EXPECT_EQ(AllocationsDuring(solver, invalid, QpStart::kWarm, &result), 0);
  EXPECT_EQ(result.status, QpStatus::kInvalidInput);
  EXPECT_EQ(AllocationsDuring(solver, wrong_size, QpStart::kWarm, &result), 0);
  EXPECT_EQ(result.status, QpStatus::kInvalidInput);
  EXPECT_EQ(AllocationsDuring(limited, problem, QpStart::kCold, &result), 0);
  EXPECT_EQ(result.status, QpStatus::kIterationLimit);

  // Sizes without equalities or general rows take other branches.
  DenseQpProblem bounds_only(n, 0, 0);
  bounds_only.hessian = problem.hessian;
  bounds_only.gradient = problem.gradient;
  bounds_only.lower = problem.lower;
  bounds_only.upper = problem.upper;
  DenseQpSolver bounds_solver(n, 0, 0);
  EXPECT_EQ(AllocationsDuring(bounds_solver, bounds_only, QpStart::kCold, &result), 0);
  EXPECT_EQ(result.status, QpStatus::kSolved);
  EXPECT_EQ(AllocationsDuring(bounds_solver, bounds_only, QpStart::kWarm, &result), 0);
  EXPECT_EQ(result.status, QpStatus::kSolved);
}

// EqualityElimination in the IK's tick: the first choice, a kept one, a new one after a unit row
// moved (a stance switch), a refused rank-deficient E, and Expand.
TEST(DenseQpAllocationTest, EqualityEliminationAllocatesNothing) {
  if (!HeapCounter::Available()) GTEST_SKIP() << "the malloc counter needs glibc and no sanitizer";
  std::mt19937_64 rng(61);
  const int n = 30, rows = 12, m = 10, general = 4;
  LeastSquaresQp qp;
  qp.Resize(n, rows, m, general);
  qp.row_count = rows;
  qp.rows = testing::Gaussian(rng, rows, n);
  qp.targets = testing::Gaussian(rng, rows, 1);
  qp.diagonal_weight.setConstant(0.1);
  qp.eq_matrix = testing::Gaussian(rng, m, n);
  qp.eq_matrix.row(0).setZero();
  qp.eq_matrix(0, 3) = 1.0;
  qp.eq_fixes[0] = 3;
  qp.ineq_matrix = testing::Gaussian(rng, general, n);
  qp.ineq_upper.setConstant(1.0);
  qp.lower.setConstant(-2.0);
  qp.upper.setConstant(2.0);
  LeastSquaresQp moved = qp;
  moved.eq_matrix.col(3).setZero();
  for (int k = 0; k < n; ++k) moved.eq_matrix(0, k) = 0.0;
  LeastSquaresQp deficient = qp;
  deficient.eq_matrix.row(2) = deficient.eq_matrix.row(1);
  EqualityElimination elimination(n, rows, 1, m - 1, general);
  DenseQpProblem reduced(n - m, 0, general + m - 1);
  Eigen::VectorXd x(n);
  const Eigen::VectorXd z = Eigen::VectorXd::Ones(n - m);
  const long before = HeapAllocations();
  const bool first = elimination.Eliminate(qp, &reduced);
  const bool kept = elimination.Eliminate(qp, &reduced);
  // The fixing row moved to the first coordinate the first choice left independent.
  int free_coordinate = 0;
  while (elimination.variable_of()[free_coordinate] < 0) ++free_coordinate;
  moved.eq_matrix(0, free_coordinate) = 1.0;
  moved.eq_fixes[0] = free_coordinate;
  const bool again = elimination.Eliminate(moved, &reduced);
  const bool refused = elimination.Eliminate(deficient, &reduced);
  elimination.Expand(z, x);
  const long allocations = HeapAllocations() - before;
  EXPECT_TRUE(first);
  EXPECT_TRUE(kept);
  EXPECT_TRUE(again);
  EXPECT_FALSE(refused);
  EXPECT_GE(elimination.choices(), 2);
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace lipwalk::qp
