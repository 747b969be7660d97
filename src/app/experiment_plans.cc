#include "app/experiment_plans.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "common/data_dir.h"
#include "common/error.h"
#include "robot/robot_model.h"
#include "sim/world.h"

namespace lipwalk::app {
namespace {

namespace fs = std::filesystem;

fs::path ExperimentConfigDir() { return DataDir() / "configs" / "experiments"; }

std::vector<EnvelopeDirection> EnvelopeDirections(bool quick) {
  auto range = [quick](double first, double step, int count) {
    std::vector<double> levels;
    for (int i = 0; i < (quick ? 1 : count); ++i) {
      levels.push_back(std::round((first + step * i) * 1000.0) / 1000.0);  // 0.9, not 0.90000001
    }
    return levels;
  };
  using Segment = config::CommandSegment;
  return {
      {"forward", "vx > 0", Segment{0, 1, 0, 0}, Segment{}, range(0.2, 0.1, 15)},
      {"backward", "vx < 0", Segment{0, -1, 0, 0}, Segment{}, range(0.2, 0.1, 14)},
      {"left", "vy > 0", Segment{0, 0, 1, 0}, Segment{}, range(0.1, 0.1, 6)},
      {"right", "vy < 0", Segment{0, 0, -1, 0}, Segment{}, range(0.1, 0.1, 6)},
      {"turn-left", "yaw rate > 0 in place", Segment{0, 0, 0, 1}, Segment{}, range(0.25, 0.25, 4)},
      {"turn-right", "yaw rate < 0 in place", Segment{0, 0, 0, -1}, Segment{},
       range(0.25, 0.25, 4)},
      {"turn-left-walking", "yaw rate > 0 at vx 0.5", Segment{0, 0, 0, 1}, Segment{0, 0.5, 0, 0},
       range(0.25, 0.25, 4)},
      {"turn-right-walking", "yaw rate < 0 at vx 0.5", Segment{0, 0, 0, -1}, Segment{0, 0.5, 0, 0},
       range(0.25, 0.25, 4)},
  };
}

// The shipped experiment files name digit_like's terrain scene; a Digit v3 walk gets its own.
void UseTheRobotsTerrainScene(config::WalkConfig& walk_config) {
  if (walk_config.robot != robot::RobotKind::kDigitV3 || walk_config.sim.model.empty()) return;
  std::error_code error;
  if (fs::equivalent(walk_config.sim.model, DataDir() / "models" / "scene_terrain.xml", error)) {
    walk_config.sim.model = (DataDir() / "models" / "scene_terrain_digit_v3.xml").string();
  }
}

}  // namespace

void ApplyExperimentCase(const config::ConfigCase& spec, const std::string& cases_path,
                         config::WalkConfig& walk_config) {
  config::ApplyCase(spec, cases_path, walk_config);
  UseTheRobotsTerrainScene(walk_config);
}

config::WalkConfig LoadExperimentConfig(const std::string& path,
                                        const std::vector<std::string>& overrides) {
  if (!fs::is_regular_file(path)) {
    throw RunError("the experiment's configuration " + path + " is missing");
  }
  config::WalkConfig walk_config = config::LoadWalkConfig(path);
  // The shipped experiment files name their scenes relative to the data folder (as the case
  // files do); a --set sim.model is the user's path, as written.
  if (!walk_config.sim.model.empty() && fs::path(walk_config.sim.model).is_relative()) {
    walk_config.sim.model = (DataDir() / walk_config.sim.model).string();
  }
  const std::string shipped_model = walk_config.sim.model;
  for (const std::string& assignment : overrides) {
    config::ApplyOverride(walk_config, assignment, "--set " + assignment);
  }
  if (walk_config.sim.model == shipped_model) {  // a scene the user named is kept
    UseTheRobotsTerrainScene(walk_config);
  }
  return walk_config;
}

std::string CaseSceneRobotMismatch(const config::WalkConfig& base, const config::ConfigCase& spec,
                                   const std::string& cases_path) {
  config::WalkConfig walk_config = base;
  ApplyExperimentCase(spec, cases_path, walk_config);
  if (walk_config.sim.model.empty()) return "";  // the robot's own shipped scene
  const std::string path = sim::ScenePath(walk_config);
  const robot::RobotKind scene_robot = robot::RobotModel::Load(path).kind();
  if (scene_robot == walk_config.robot) return "";
  return path + " holds the robot " + robot::RobotKindName(scene_robot) + ", not " +
         robot::RobotKindName(walk_config.robot);
}

RobustnessPlan PlanRobustness(const std::vector<std::string>& overrides, bool quick) {
  const fs::path config_dir = ExperimentConfigDir();
  RobustnessPlan plan;
  plan.push_base = LoadExperimentConfig((config_dir / "robustness-push.yaml").string(), overrides);
  const config::WalkConfig case_config =
      LoadExperimentConfig((config_dir / "robustness.yaml").string(), overrides);
  // The mismatch and terrain cases: each a set of keys on top of robustness.yaml.
  const fs::path cases_path = config_dir / "robustness-cases.yaml";
  if (!fs::is_regular_file(cases_path)) {
    throw RunError("the experiment's configuration " + cases_path.string() + " is missing");
  }
  plan.cases = config::LoadConfigCases(cases_path.string(), DataDir().string());

  // Push recovery.
  if (quick) {
    plan.sweep.impulses_Ns = {5.0, 30.0};
    plan.sweep.trials = 1;
  } else {
    plan.sweep.impulses_Ns = {5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0};
    plan.sweep.trials = 20;
  }
  const control::WalkingSettings push_settings = plan.push_base;
  std::mt19937_64 push_rng(plan.push_base.sim.seed);
  plan.trials = sim::MakePushTrials(plan.sweep, push_rng);
  for (const sim::PushTrial& trial : plan.trials) {
    plan.jobs.push_back({sim::PushScenario(plan.push_base, plan.sweep, trial), push_settings});
  }
  // Mismatch and terrain, frontal regulator on and off; a case whose scene holds another robot
  // is left out before anything runs (it would end the experiment when its walk loads).
  for (std::size_t k = 0; k < plan.cases.size(); ++k) {
    const std::string mismatch =
        CaseSceneRobotMismatch(case_config, plan.cases[k], cases_path.string());
    if (!mismatch.empty()) {
      plan.skipped_cases.emplace_back(k, mismatch);
      continue;
    }
    for (bool regulator : {true, false}) {
      config::WalkConfig walk_config = case_config;
      config::ApplyOverride(walk_config,
                            std::string("footstep.frontal.adapt=") + (regulator ? "true" : "false"),
                            "experiment robustness");
      if (quick) {
        config::ApplyOverride(walk_config, "sim.duration_s=12", "experiment robustness --quick");
      }
      ApplyExperimentCase(plan.cases[k], cases_path.string(), walk_config);
      plan.jobs.push_back({walk_config, walk_config});
      plan.case_runs.push_back({k, regulator});
    }
  }
  return plan;
}

EnvelopePlan PlanEnvelope(const std::vector<std::string>& overrides, bool quick, int trials) {
  if (trials < 1) throw InputError("--trials " + std::to_string(trials) + ": expected at least 1");
  EnvelopePlan plan;
  plan.base = LoadExperimentConfig((ExperimentConfigDir() / "envelope.yaml").string(), overrides);
  plan.hold_s = quick ? 4.0 : 20.0;
  plan.trials = quick ? 1 : trials;
  plan.directions = EnvelopeDirections(quick);
  const double start_s = plan.base.gait.stand_s + plan.base.gait.step_in_place_s;
  for (std::size_t d = 0; d < plan.directions.size(); ++d) {
    const EnvelopeDirection& direction = plan.directions[d];
    for (double level : direction.levels) {
      for (int trial = 0; trial < plan.trials; ++trial) {
        config::CommandSegment command;
        command.t_s = start_s + plan.base.gait.step_time_s * trial / plan.trials;
        command.vx_mps = direction.base.vx_mps + level * direction.unit.vx_mps;
        command.vy_mps = direction.base.vy_mps + level * direction.unit.vy_mps;
        command.yaw_rate_radps =
            direction.base.yaw_rate_radps + level * direction.unit.yaw_rate_radps;
        config::WalkConfig walk_config = plan.base;
        walk_config.command = {config::CommandSegment{}, command};
        walk_config.sim.seed = plan.base.sim.seed + static_cast<std::uint64_t>(trial);
        const double ramp_s = std::max(
            {std::abs(command.vx_mps) / walk_config.envelope.acceleration_mps2,
             std::abs(command.vy_mps) / walk_config.envelope.acceleration_mps2,
             std::abs(command.yaw_rate_radps) / walk_config.envelope.yaw_acceleration_radps2});
        walk_config.sim.duration_s = command.t_s + ramp_s + plan.hold_s;
        walk_config.sim.stop_at_end_s = 0.0;
        config::ValidateWalkConfig(walk_config, "experiment envelope, run " + direction.name);
        plan.jobs.push_back({walk_config, walk_config});
        plan.runs.push_back({d, level, command, trial});
      }
    }
  }
  return plan;
}

}  // namespace lipwalk::app
