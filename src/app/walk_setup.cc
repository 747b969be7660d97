#include "app/walk_setup.h"

#include <filesystem>
#include <fstream>
#include <utility>

#include "app/commands.h"
#include "common/error.h"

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

namespace lipwalk::app {

sim::WalkSummary RunWalkToFolder(const config::WalkConfig& walk_config, const std::string& out_dir,
                                 bool progress, const std::string& out_flag) {
  if (!out_dir.empty()) PrepareOutputFolder(out_dir, out_flag);
  sim::RunOptions run_options;
  run_options.out_dir = out_dir;
  run_options.progress = progress;
  const sim::WalkSummary summary = sim::RunWalk(walk_config, walk_config, run_options);
  // Written after the run, beside the summary: a run that failed leaves no outputs behind.
  if (!out_dir.empty()) {
    std::ofstream effective(std::filesystem::path(out_dir) / "config.yaml");
    if (!effective) throw InputError(out_flag + " '" + out_dir + "': folder is not writable");
    effective << "# The effective configuration of this run (defaults filled in).\n"
              << config::ToYaml(walk_config);
  }
  return summary;
}

}  // namespace lipwalk::app
