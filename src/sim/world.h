#pragma once
// The simulated world of a walk and the controller's model of it: both loaded from the same
// scene file, then the world (only) given the scenario's friction, payload and terrain.

#include "robot/robot_model.h"
#include "sim/scenario.h"

namespace lipwalk::sim {

// Applies scenario.mismatch and scenario.terrain (with scenario.seed for rough ground) and the
// friction to a loaded world model. Throws InputError if the terrain needs a height field the
// model lacks. Called on the world model only.
void ApplyWorld(const WalkScenario& scenario, robot::RobotModel* world);

// The simulated world and the controller's model are separate: experiments may change one
// (friction, payload) without the controller knowing.
struct WalkModels {
  robot::RobotModel world;       // ApplyWorld applied
  robot::RobotModel controller;  // the scene as loaded
};

// Loads both from scenario.model_path (empty: the shipped scene), one load at a time across
// threads, and applies the world.
WalkModels LoadWalkModels(const WalkScenario& scenario);

}  // namespace lipwalk::sim
