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

}  // namespace lipwalk::app
