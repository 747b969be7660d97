#pragma once
// The robustness sweeps of `lipwalk experiment robustness`: push-recovery trials (impulses on the
// torso at random gait phases, seeded) and a runner for many walks on up to a few threads whose
// results do not depend on the number of threads.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "control/walking_controller.h"
#include "sim/walk_runner.h"

namespace lipwalk::sim {

// One push trial: walk at the command of the base scenario, push the torso for duration_s with
// impulse_Ns / duration_s newtons along `direction` at push_time_s, survive survive_s more.
struct PushTrial {
  std::string direction;  // "+x", "-x", "+y", "-y"
  double impulse_Ns = 0.0;
  int index = 0;  // trial number within its (direction, impulse) cell
  double push_time_s = 0.0;
};

struct PushSweep {
  std::vector<std::string> directions{"+x", "-x", "+y"};
  std::vector<double> impulses_Ns{5, 10, 15, 20, 25};
  int trials = 20;
  double settle_s = 6.0;        // walking before the push window
  double phase_window_s = 0.6;  // the push starts uniformly in [settle_s, settle_s + window)
  double push_duration_s = 0.1;
  double survive_s = 4.0;  // after the end of the push
};

// The trials in a fixed order (direction, impulse, trial), push times drawn from `rng` in that
// order: the same rng state gives the same trials.
std::vector<PushTrial> MakePushTrials(const PushSweep& sweep, std::mt19937_64& rng);

// Unit vector of "+x", "-x", "+y", "-y"; throws InputError otherwise.
Eigen::Vector3d PushDirection(const std::string& direction);

// The base scenario with the trial's push and duration.
WalkConfig PushScenario(const WalkConfig& base, const PushSweep& sweep, const PushTrial& trial);

struct WalkJob {
  WalkConfig scenario;
  control::WalkingSettings settings;
};

struct WalkOutcome {
  WalkSummary summary;
  // The controller's gait phase (time in step / step time, and stance 'L' / 'R') at the first
  // tick of the scenario's first disturbance; -1 / '?' without one.
  double push_phase = -1.0;
  char push_stance = '?';
};

// Runs the jobs on `threads` threads (at least 1; each walk loads its own models and data), in
// any order; outcome i belongs to job i, the same for any thread count. `progress` prints one
// line per finished job to stderr.
std::vector<WalkOutcome> RunWalks(const std::vector<WalkJob>& jobs, int threads,
                                  bool progress = false);

}  // namespace lipwalk::sim
