#pragma once
// From the user's configuration (src/config) to what the simulation and the controller take.
// The controller never sees YAML: it gets plain settings, as it would on hardware.

#include <string>
#include <vector>

#include "config/walk_config.h"
#include "control/walking_controller.h"
#include "sim/walk_runner.h"

namespace lipwalk::app {

// The configuration a command runs: the file (empty path: the demo profile), then each
// "key=value" override in order, then the duration when positive; each step validated, errors
// naming the flag.
config::WalkConfig ResolveWalkConfig(const std::string& config_path,
                                     const std::vector<std::string>& overrides, double duration_s);

// The walk of `lipwalk walk` (and of the Python binding's walk()): runs walk_config; with an
// out_dir (created first; a folder that cannot be is bad input named by `out_flag`), writes
// log.csv and summary.json, then config.yaml, the effective configuration, beside them.
sim::WalkSummary RunWalkToFolder(const config::WalkConfig& walk_config, const std::string& out_dir,
                                 bool progress, const std::string& out_flag = "--out");

}  // namespace lipwalk::app
