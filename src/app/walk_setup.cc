#include "app/walk_setup.h"

#include <utility>

namespace lipwalk::app {

config::WalkConfig ResolveWalkConfig(const std::string& config_path,
                                     const std::vector<std::string>& overrides,
                                     double duration_s) {
  config::WalkConfig walk_config =
      config_path.empty() ? config::DemoConfig() : config::LoadWalkConfig(config_path);
  for (const std::string& assignment : overrides) {
    config::ApplyOverride(walk_config, assignment, "--set " + assignment);
  }
  if (duration_s > 0.0) {
    config::ApplyOverride(walk_config, "sim.duration_s=" + std::to_string(duration_s),
                          "--duration");
  }
  return walk_config;
}

sim::WalkScenario ToScenario(const config::WalkConfig& config) {
  sim::WalkScenario scenario;
  scenario.duration_s = config.sim.duration_s;
  scenario.seed = config.sim.seed;
  scenario.regulator_seed = config.regulator.seed;
  scenario.model_path = config.sim.model;
  scenario.log_rate_hz = config.sim.log_rate_hz;
  scenario.friction = config.sim.friction;
  scenario.stop_at_end_s = config.sim.stop_at_end_s;
  scenario.command.clear();
  for (const config::CommandSegment& segment : config.command) {
    scenario.command.push_back(
        {segment.t_s, segment.vx_mps, segment.vy_mps, segment.yaw_rate_radps});
  }
  if (scenario.command.empty()) scenario.command.push_back({});
  for (const config::Disturbance& push : config.disturbances) {
    scenario.disturbances.push_back(
        {push.t_s, Eigen::Vector3d(push.force_N[0], push.force_N[1], push.force_N[2]),
         push.duration_s});
  }
  return scenario;
}

}  // namespace lipwalk::app
