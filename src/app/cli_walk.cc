// `lipwalk walk`: the main job. Loads the configuration (or the demo profile), runs the robot in
// MuJoCo under the walking controller, writes log.csv, summary.json and the effective
// config.yaml to the output folder.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/walk_setup.h"
#include "common/error.h"
#include "config/walk_config.h"
#include "sim/walk_runner.h"

namespace lipwalk::app {
namespace {

struct WalkOptions {
  std::string config_path;
  std::string out_dir = "out/walk";
  std::vector<std::string> overrides;
  double duration_s = 0.0;  // 0: as configured
  bool quiet = false;
};

int RunWalkCommand(const WalkOptions& options) {
  const config::WalkConfig walk_config =
      ResolveWalkConfig(options.config_path, options.overrides, options.duration_s);
  const sim::WalkSummary summary =
      RunWalkToFolder(walk_config, options.out_dir, !options.quiet, "--out");
  std::cout << sim::SummaryJson(summary) << "\n";
  if (!options.quiet) {
    std::cerr << "lipwalk: wrote " << options.out_dir << "/{log.csv,summary.json,config.yaml}"
              << (summary.fell ? "; the robot FELL" : "; no fall") << "\n";
  }
  return summary.fell ? 3 : 0;
}

}  // namespace

void RegisterWalkCommand(CLI::App& app) {
  auto options = std::make_shared<WalkOptions>();
  CLI::App* walk = app.add_subcommand(
      "walk",
      "Walk the Digit-like robot in MuJoCo (default: the demo profile). Exit code 3 if "
      "it fell.");
  walk->add_option("--config", options->config_path, "YAML configuration (see configs/)")
      ->check(CLI::ExistingFile);
  walk->add_option("--out", options->out_dir, "output folder")->capture_default_str();
  walk->add_option("--set", options->overrides,
                   "override one key, e.g. --set gait.step_time_s=0.32 (repeatable)");
  walk->add_option("--duration", options->duration_s,
                   "simulated seconds (overrides sim.duration_s)")
      ->check(PositiveNumber());
  walk->add_flag("--quiet", options->quiet, "no progress lines");
  walk->callback([options]() {
    const int code = RunWalkCommand(*options);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace lipwalk::app
