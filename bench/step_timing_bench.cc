// Timing of lip::ChooseStepEnd, which the footstep planner calls every control tick while the
// swing target moves (gait.timing.adapt):
//
//   Nominal    the nominal end needs no clamp: one placement evaluated (every tick of a walk).
//   Retimed    a pushed step: the grid and the bisections toward the nominal end.
//   NoFeasible no end in the window avoids the clamp: the grid only.
//
// Run: build/bench/step_timing_bench --benchmark_repetitions=10
// --benchmark_report_aggregates_only=true and read the *_median rows.

#include <benchmark/benchmark.h>

#include "lip/step_timing.h"

namespace lipwalk::lip {
namespace {

void BenchChooseStepEnd(benchmark::State& state, double push_dv_mps) {
  const LipParams params{0.95, 0.3};
  const SagittalFootstepLaw sagittal = SagittalFootstepLaw::Make(params, 0.5);
  const FrontalFootstepLaw frontal = FrontalFootstepLaw::Make(params, 0.0, 0.22);
  const StepBounds bounds{0.4, 0.5};
  StepTimingProblem problem;
  problem.time_in_step_s = 0.15;
  problem.x_now = Propagator(params, -0.15) * sagittal.x_star + Eigen::Vector2d(0.0, push_dv_mps);
  problem.y_now = Propagator(params, -0.15) * frontal.Target(Side::kLeft);
  problem.nominal_end_s = 0.3;
  problem.earliest_end_s = 0.2;
  problem.latest_end_s = 0.4;
  for (auto _ : state) {
    benchmark::DoNotOptimize(problem.x_now);
    const StepTimingChoice choice = ChooseStepEnd(params, sagittal, frontal, bounds, problem);
    benchmark::DoNotOptimize(choice);
  }
  state.counters["end_s"] = ChooseStepEnd(params, sagittal, frontal, bounds, problem).end_s;
}

void BM_ChooseStepEnd_Nominal(benchmark::State& state) { BenchChooseStepEnd(state, 0.0); }
void BM_ChooseStepEnd_Retimed(benchmark::State& state) { BenchChooseStepEnd(state, 0.5); }
void BM_ChooseStepEnd_NoFeasible(benchmark::State& state) { BenchChooseStepEnd(state, 2.0); }

BENCHMARK(BM_ChooseStepEnd_Nominal);
BENCHMARK(BM_ChooseStepEnd_Retimed);
BENCHMARK(BM_ChooseStepEnd_NoFeasible);

}  // namespace
}  // namespace lipwalk::lip
