// Timing of the controller tick, WalkingController::Step, in the real closed loop.
//
//   ControllerTick/walking   the demo profile (stand 1 s, step in place 2 s, then 0.1 m/s) run
//                            in closed loop with the MuJoCo robot; ticks from 4 s to 14 s are
//                            timed (single support, swing feed-forward on), then the walk starts
//                            again from the stand pose. Only Step() is timed (manual time): the
//                            physics and the warm-up are not.
//   ControllerTick/standing  the same loop, ticks 0.1-0.95 s: standing in double support.
//
// Counters: tick_median_us / tick_p99_us, the median and 99th percentile of the single ticks
// of one repetition (the benchmark's own time is their mean).
//
// Run: build/bench/controller_bench --benchmark_repetitions=5
//        --benchmark_report_aggregates_only=true   and read the *_median rows.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <random>
#include <vector>

#include "app/walk_setup.h"
#include "config/walk_config.h"
#include "sim/walk_session.h"

namespace lipwalk::control {
namespace {

// One closed-loop walk of the demo profile: the walk session that `lipwalk walk` runs (no
// outputs), so that the timed Step() sees exactly the states of a real walk.
class ClosedLoop {
 public:
  ClosedLoop() : config_(config::DemoConfig()) { Restart(); }

  void Restart() {
    session_ = std::make_unique<sim::WalkSession>(config_, config_, sim::RunOptions{});
  }

  double time_s() const { return session_->time_s(); }

  // One tick; returns the wall time of Step() alone, as the loop measured it.
  double Tick() {
    session_->Tick();
    return session_->loop().last_tick().controller_s;
  }

  bool fell() const { return session_->judge().fell(); }

 private:
  config::WalkConfig config_;
  std::unique_ptr<sim::WalkSession> session_;
};

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t index =
      std::min(values.size() - 1, static_cast<std::size_t>(fraction * (values.size() - 1) + 0.5));
  return values[index];
}

void ControllerTick(benchmark::State& state, double timed_from_s, double timed_to_s) {
  ClosedLoop loop;
  std::vector<double> ticks_s;
  ticks_s.reserve(1 << 20);
  for (auto _ : state) {
    if (loop.time_s() >= timed_to_s - 1e-9 || loop.fell()) loop.Restart();
    while (loop.time_s() < timed_from_s - 1e-9) loop.Tick();
    const double tick_s = loop.Tick();
    state.SetIterationTime(tick_s);
    if (ticks_s.size() < ticks_s.capacity()) ticks_s.push_back(tick_s);
  }
  state.counters["tick_median_us"] = 1e6 * Percentile(ticks_s, 0.5);
  state.counters["tick_p99_us"] = 1e6 * Percentile(ticks_s, 0.99);
  state.counters["fell"] = loop.fell() ? 1.0 : 0.0;
}

void Walking(benchmark::State& state) { ControllerTick(state, 4.0, 14.0); }
void Standing(benchmark::State& state) { ControllerTick(state, 0.1, 0.95); }

BENCHMARK(Walking)
    ->Name("ControllerTick/walking")
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0);
BENCHMARK(Standing)
    ->Name("ControllerTick/standing")
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(1.0);

}  // namespace
}  // namespace lipwalk::control
