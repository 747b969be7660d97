#include "sim/robustness.h"

#include <atomic>
#include <exception>
#include <iostream>
#include <mutex>
#include <random>
#include <thread>

#include "common/error.h"

namespace lipwalk::sim {

std::vector<PushTrial> MakePushTrials(const PushSweep& sweep, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> offset(0.0, sweep.phase_window_s);
  std::vector<PushTrial> trials;
  for (const std::string& direction : sweep.directions) {
    PushDirection(direction);  // validates
    for (double impulse : sweep.impulses_Ns) {
      for (int i = 0; i < sweep.trials; ++i) {
        trials.push_back(PushTrial{direction, impulse, i, sweep.settle_s + offset(rng)});
      }
    }
  }
  return trials;
}

Eigen::Vector3d PushDirection(const std::string& direction) {
  if (direction == "+x") return Eigen::Vector3d::UnitX();
  if (direction == "-x") return -Eigen::Vector3d::UnitX();
  if (direction == "+y") return Eigen::Vector3d::UnitY();
  if (direction == "-y") return -Eigen::Vector3d::UnitY();
  throw InputError("push direction '" + direction + "': expected +x, -x, +y or -y");
}

WalkConfig PushScenario(const WalkConfig& base, const PushSweep& sweep, const PushTrial& trial) {
  WalkConfig scenario = base;
  const Eigen::Vector3d force_N =
      PushDirection(trial.direction) * (trial.impulse_Ns / sweep.push_duration_s);
  scenario.disturbances = {
      Disturbance{trial.push_time_s, {force_N(0), force_N(1), force_N(2)}, sweep.push_duration_s}};
  scenario.sim.duration_s = trial.push_time_s + sweep.push_duration_s + sweep.survive_s;
  return scenario;
}

std::vector<WalkOutcome> RunWalks(const std::vector<WalkJob>& jobs, int threads, bool progress) {
  std::vector<WalkOutcome> outcomes(jobs.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto worker = [&]() {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= jobs.size()) return;
      try {
        const WalkJob& job = jobs[i];
        WalkOutcome& outcome = outcomes[i];
        const double push_t =
            job.scenario.disturbances.empty() ? -1.0 : job.scenario.disturbances.front().t_s;
        RunOptions options;
        if (push_t >= 0.0) {
          options.on_tick = [&outcome, push_t, &job](const mjData& d,
                                                     const control::ControllerTelemetry& t) {
            // on_tick runs after the physics step: the push began at the tick that ended here.
            if (outcome.push_stance == '?' && d.time >= push_t + 1e-9) {
              outcome.push_phase = t.time_in_step_s / job.settings.gait.step_time_s;
              outcome.push_stance = t.stance == robot::Side::kLeft ? 'L' : 'R';
            }
          };
        }
        outcome.summary = RunWalk(job.scenario, job.settings, options);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next.store(jobs.size());
        return;
      }
      const std::size_t finished = done.fetch_add(1) + 1;
      if (progress && (finished % 10 == 0 || finished == jobs.size())) {
        std::lock_guard<std::mutex> lock(error_mutex);
        std::cerr << "lipwalk: " << finished << " / " << jobs.size() << " walks done\n";
      }
    }
  };
  const int count = std::max(1, threads);
  std::vector<std::thread> pool;
  for (int t = 1; t < count; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& thread : pool) thread.join();
  if (error) std::rethrow_exception(error);
  return outcomes;
}

}  // namespace lipwalk::sim
