#pragma once
// The walks of the sweep experiments (`lipwalk experiment robustness` and `envelope`): which
// scenarios they run, built once here for the command line (which runs them on threads,
// cli_experiment.cc) and for the Python binding (which runs them on Dask). Every walk's scenario
// is its settings too (WalkJob::settings is the scenario's controller part).

#include <string>
#include <utility>
#include <vector>

#include "config/config_cases.h"
#include "config/walk_config.h"
#include "sim/robustness.h"

namespace lipwalk::app {

// Reads an experiment's configuration (configs/experiments/...), then the user's "key=value"
// overrides (errors name "--set key=value"). RunError if the shipped file is missing.
config::WalkConfig LoadExperimentConfig(const std::string& path,
                                        const std::vector<std::string>& overrides);

// An experiment's case applied to `walk_config` (config::ApplyCase), then the robot's own
// terrain scene: the shipped files name digit_like's (models/scene_terrain.xml), and a Digit v3
// walk gets models/scene_terrain_digit_v3.xml instead. LoadExperimentConfig does the same.
void ApplyExperimentCase(const config::ConfigCase& spec, const std::string& cases_path,
                         config::WalkConfig& walk_config);

struct RobustnessPlan {
  config::WalkConfig push_base;  // robustness-push.yaml with the overrides
  sim::PushSweep sweep;
  std::vector<sim::PushTrial> trials;  // jobs[0, trials.size())
  std::vector<config::ConfigCase> cases;
  struct CaseRun {
    std::size_t case_index;  // into cases
    bool regulator;          // footstep.frontal.adapt
  };
  std::vector<CaseRun> case_runs;  // jobs[trials.size(), ...)
  std::vector<sim::WalkJob> jobs;
  // Cases not run: their scene holds another robot than the configuration's (a user's scene),
  // with the reason.
  std::vector<std::pair<std::size_t, std::string>> skipped_cases;
};

// Why `base` with the case `spec` (of the file `cases_path`) applied has a scene its robot cannot
// walk (the scene holds another one), or "" when it can. Loads the scene.
std::string CaseSceneRobotMismatch(const config::WalkConfig& base, const config::ConfigCase& spec,
                                   const std::string& cases_path);

// Push trials (push times drawn from push_base.sim.seed), then each mismatch / terrain case of
// robustness-cases.yaml with the frontal regulator on and off. `quick`: 1 trial at 5 and 30 N*s,
// 12 s cases. From the data folder's configs/experiments/.
RobustnessPlan PlanRobustness(const std::vector<std::string>& overrides, bool quick);

struct EnvelopeDirection {
  std::string name;
  std::string label;
  config::CommandSegment unit;  // the command per unit of level
  config::CommandSegment base;  // plus this (turning while walking)
  std::vector<double> levels;   // increasing
};

struct EnvelopePlan {
  config::WalkConfig base;  // envelope.yaml with the overrides
  double hold_s = 0.0;      // at the command, after the ramp
  int trials = 1;           // walks per level
  std::vector<EnvelopeDirection> directions;
  struct Run {
    std::size_t direction_index;  // into directions
    double level;
    config::CommandSegment command;  // its t_s: when this trial's command starts
    int trial;                       // 0 .. trials - 1
  };
  std::vector<Run> runs;  // one per job
  std::vector<sim::WalkJob> jobs;
};

// Per direction and level, `trials` walks: stand, then the command from the end of stepping in
// place, ramped at the acceleration limit and held `hold_s` (20 s; `quick`: the first level
// only, 4 s, one trial). Trial k's command starts k / trials of a step later and its world is
// seeded sim.seed + k: an edge case's outcome hangs on the gait phase the command meets.
EnvelopePlan PlanEnvelope(const std::vector<std::string>& overrides, bool quick, int trials);
inline constexpr int kEnvelopeTrials = 3;  // `lipwalk experiment envelope`'s default

}  // namespace lipwalk::app
