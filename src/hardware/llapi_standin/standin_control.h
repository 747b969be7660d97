#pragma once
// The stand-in's own controls, beside the API's functions (lowlevelapi.h): what a test (or the
// `lipwalk hardware` command of a stand-in build) does to the simulated robot that Agility's
// library has no say over. The simulated robot: models/scene_digit_v3.xml in MuJoCo, started at
// its `stand` keyframe by llapi_init. It runs in lock step with its client: each
// llapi_send_command advances it by one robot period (1 ms, two 0.5 ms physics steps, the
// drives' law torque + damping * (velocity - measured velocity) evaluated at each) and
// publishes one observation, so a slow client sees a slow robot, never a stale one, unless a
// test freezes the stream. Not thread-safe (one client, as the real library).

#include <string>

#include "lowlevelapi.h"
#include "sim/mujoco_robot.h"

namespace lipwalk::hardware::standin {

// The scene llapi_init loads (before it; empty: the shipped models/scene_digit_v3.xml).
void SetScene(const std::string& path);
// The network link drops (no observation arrives, commands are lost, llapi_connected() false)
// or comes back.
void DropConnection(bool dropped);
// The robot keeps running and applying commands, but its observations stop arriving (a stuck
// publisher): llapi_get_observation returns 0 while llapi_connected() stays true.
void FreezeObservations(bool frozen);
// The observation's `error` flag (the robot is degraded).
void SetErrorFlag(bool error);

// The simulated robot, for a test's checks against truth: nullptr before the first llapi_init;
// it stays after llapi_free (a robot outlives its client) until the next llapi_init.
const sim::MujocoRobot* Robot();
// The limits the robot reports at connection.
const llapi_limits_t& Limits();
// The last command received (applied or not), and counts since llapi_init.
const llapi_command_t& LastCommand();
long CommandsReceived();
long CommandsApplied();
// Physics steps per command (the drives' law is evaluated at each).
inline constexpr int kPhysicsStepsPerCommand = 2;
// The drive torques applied at physics step `step` (0 .. kPhysicsStepsPerCommand - 1) of the
// last command, LLAPI motor order, N m joint side.
const double* AppliedTorques(int step);

}  // namespace lipwalk::hardware::standin
