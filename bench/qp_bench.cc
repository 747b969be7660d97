// Timing of DenseQpSolver::Solve() at the IK's size: n = 32, 6 equalities, bounds on all 32
// variables, 8 general two-sided rows.
//
//   Cold/...            every solve starts from the equality-constrained minimum, cycling
//                       through 16 independent random problems.
//   Warm/...            a periodic sequence of 32 slowly changing problems (the data drift by
//                       about 1 % of their range per solve, as from one 1 ms IK tick to the
//                       next), each warm started from the previous solve.
//   ColdOnSequence/...  the same sequence solved cold, to isolate what the warm start saves.
// The argument is 100x the scale of g against H, which sets how many inequalities are active at
// the solution (the "active" counter adds the 6 equalities): about 1 at 1 (like the IK away from
// its limits), 11 at 30, 24 at 1000 (nearly a vertex: about n active constraints in all).
// The problems are few enough to stay in cache, as the IK's problem is when it has just filled it.
//
// Run: build-qp/bench/qp_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
// and read the *_median rows (time per solve; counters: iterations and active-set size), and
// the *_min rows on a busy machine.

#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "qp/dense_qp.h"

namespace lipwalk::qp {
namespace {

constexpr int kVariables = 32;
constexpr int kEqualities = 6;
constexpr int kRows = 8;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 6.283185307179586;

Eigen::MatrixXd Gaussian(std::mt19937_64& rng, int rows, int cols) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) {
      m(r, c) = normal(rng);
    }
  }
  return m;
}

// The fixed part of a random feasible problem; Instance() moves it along a smooth path.
struct ProblemFamily {
  Eigen::MatrixXd hessian;
  Eigen::MatrixXd eq_matrix;
  Eigen::MatrixXd ineq_matrix;
  Eigen::VectorXd center;    // the feasible point at phase 0
  Eigen::VectorXd drift;     // how the feasible point moves with the phase
  Eigen::VectorXd gradient;  // at phase 0
  Eigen::VectorXd gradient_drift;
  Eigen::VectorXd half_width;  // of each bound around the feasible point
  Eigen::VectorXd row_half_width;

  ProblemFamily(std::mt19937_64& rng, double gradient_scale) {
    const Eigen::MatrixXd factor = Gaussian(rng, kVariables, kVariables);
    hessian = factor * factor.transpose() / kVariables +
              0.01 * Eigen::MatrixXd::Identity(kVariables, kVariables);
    eq_matrix = Gaussian(rng, kEqualities, kVariables);
    ineq_matrix = Gaussian(rng, kRows, kVariables);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    // A feasible point near the origin and bounds of +-0.3..1.3 around it: like the IK's
    // velocity bounds, the box contains small answers, and g decides how far out the
    // unconstrained minimum lies.
    center.resize(kVariables);
    drift.resize(kVariables);
    half_width.resize(kVariables);
    for (int i = 0; i < kVariables; ++i) {
      center(i) = 0.1 * (2.0 * unit(rng) - 1.0);
      drift(i) = 0.02 * (2.0 * unit(rng) - 1.0);
      half_width(i) = 0.3 + unit(rng);
    }
    row_half_width.resize(kRows);
    for (int j = 0; j < kRows; ++j) {
      row_half_width(j) = 0.3 + unit(rng);
    }
    gradient = gradient_scale * Gaussian(rng, kVariables, 1);
    gradient_drift = 0.05 * gradient_scale * Gaussian(rng, kVariables, 1);
  }

  // Periodic in the phase, so that a sequence can wrap around without a jump.
  void Instance(double phase, DenseQpProblem* problem) const {
    const Eigen::VectorXd point = center + std::sin(phase) * drift;
    problem->hessian = hessian;
    problem->gradient = gradient + std::cos(phase) * gradient_drift;
    problem->eq_matrix = eq_matrix;
    problem->eq_rhs = eq_matrix * point;
    problem->lower = point - half_width;
    problem->upper = point + half_width;
    problem->ineq_matrix = ineq_matrix;
    const Eigen::VectorXd row_values = ineq_matrix * point;
    problem->ineq_lower = row_values - row_half_width;
    problem->ineq_upper = row_values + row_half_width;
    // One row one-sided, as a support-polygon or limit row would be.
    problem->ineq_upper(0) = kInf;
  }
};

double GradientScale(const benchmark::State& state) { return 0.01 * state.range(0); }

// The timed loop: the problems in turn from `first`, one solve per iteration; counters: mean
// iterations and active-set size per solve.
void SolveInTurn(benchmark::State& state, const std::vector<DenseQpProblem>& problems,
                 std::size_t first, QpStart start, DenseQpSolver* solver) {
  std::size_t next = first;
  double iterations = 0.0;
  double active = 0.0;
  for (auto _ : state) {
    const QpResult result = solver->Solve(problems[next], start);
    benchmark::DoNotOptimize(result);
    if (result.status != QpStatus::kSolved) {
      state.SkipWithError("not solved");
      break;
    }
    iterations += result.iterations;
    active += result.active_set_size;
    next = (next + 1) % problems.size();
  }
  state.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
  state.counters["active"] = benchmark::Counter(active, benchmark::Counter::kAvgIterations);
}

void Cold(benchmark::State& state) {
  std::mt19937_64 rng(1);
  std::vector<DenseQpProblem> problems;
  for (int k = 0; k < 16; ++k) {
    problems.emplace_back(kVariables, kEqualities, kRows);
    ProblemFamily(rng, GradientScale(state)).Instance(0.0, &problems.back());
  }
  DenseQpSolver solver(kVariables, kEqualities, kRows);
  SolveInTurn(state, problems, 0, QpStart::kCold, &solver);
}

// One period of one family in 32 ticks.
std::vector<DenseQpProblem> Sequence(double gradient_scale) {
  constexpr int kTicks = 32;
  std::mt19937_64 rng(2);
  const ProblemFamily family(rng, gradient_scale);
  std::vector<DenseQpProblem> problems;
  for (int k = 0; k < kTicks; ++k) {
    problems.emplace_back(kVariables, kEqualities, kRows);
    family.Instance(kTwoPi * k / kTicks, &problems.back());
  }
  return problems;
}

void SolveSequence(benchmark::State& state, QpStart start) {
  const std::vector<DenseQpProblem> problems = Sequence(GradientScale(state));
  DenseQpSolver solver(kVariables, kEqualities, kRows);
  solver.Solve(problems.front(), QpStart::kCold);
  SolveInTurn(state, problems, 1, start, &solver);
}

void Warm(benchmark::State& state) { SolveSequence(state, QpStart::kWarm); }
void ColdOnSequence(benchmark::State& state) { SolveSequence(state, QpStart::kCold); }

// With repetitions, the minimum next to the median: on a machine shared with other work the
// minimum is the better estimate of the time on a quiet core.
double Minimum(const std::vector<double>& values) {
  return *std::min_element(values.begin(), values.end());
}

BENCHMARK(Cold)->ArgsProduct({{1, 3, 10, 30, 100, 1000}})->ComputeStatistics("min", Minimum);
BENCHMARK(Warm)->ArgsProduct({{1, 3, 10, 30, 100, 1000}})->ComputeStatistics("min", Minimum);
BENCHMARK(ColdOnSequence)->ArgsProduct({{1, 30, 1000}})->ComputeStatistics("min", Minimum);

}  // namespace
}  // namespace lipwalk::qp
