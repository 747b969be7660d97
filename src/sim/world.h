#pragma once
// The simulated world of a walk and the controller's model of it: both loaded from the same
// scene file, then the world (only) given the configuration's world section (friction, payload,
// terrain).

#include <string>

#include "robot/robot_model.h"
#include "sim/scenario.h"

namespace lipwalk::sim {

// Applies config.world's friction, payload and terrain (bumps seeded by config.sim.seed) to a
// loaded world model. Throws InputError if the terrain needs a height field the
// model lacks. Called on the world model only.
void ApplyWorld(const WalkConfig& config, robot::RobotModel* world);

// The ground's height (m, in W) at (x, y) for the terrain's shapes flat, slope, cross slope and
// step; bumps count as level here (their cells rise at most height_m).
double ShapeGroundHeight_m(const Terrain& terrain, double x, double y);

// The simulated world and the controller's model are separate: experiments may change one
// (friction, payload) without the controller knowing.
struct WalkModels {
  robot::RobotModel world;       // ApplyWorld applied
  robot::RobotModel controller;  // the scene as loaded
};

// The scene a configuration walks: config.sim.model, or the shipped scene of config.robot.
std::string ScenePath(const WalkConfig& config);

// Loads both from config.sim.model (empty: the shipped scene), one load at a time across
// threads, and applies the world.
WalkModels LoadWalkModels(const WalkConfig& config);

}  // namespace lipwalk::sim
