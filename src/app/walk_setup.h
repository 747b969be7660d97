#pragma once
// From the user's configuration (src/config) to what the simulation and the controller take.
// The controller never sees YAML: it gets plain settings, as it would on hardware.

#include "config/walk_config.h"
#include "control/walking_controller.h"
#include "sim/walk_runner.h"

namespace lipwalk::app {

control::WalkingSettings ToWalkingSettings(const config::WalkConfig& config);
sim::WalkScenario ToScenario(const config::WalkConfig& config);

}  // namespace lipwalk::app
