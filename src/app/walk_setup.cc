#include "app/walk_setup.h"

#include <utility>

namespace lipwalk::app {

config::WalkConfig ResolveWalkConfig(const std::string& config_path,
                                     const std::vector<std::string>& overrides, double duration_s) {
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

}  // namespace lipwalk::app
