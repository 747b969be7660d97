#pragma once
// Digit v3 (models/digit_v3.xml): the public model's nominal standing pose, and the stand
// keyframe solve built on robot/loop_closure.h. Looked up by the public model's joint names.

#include <mujoco/mujoco.h>

#include <vector>

#include "robot/loop_closure.h"

namespace lipwalk::robot {

// The public model's nominal (reset) pose in `m`'s qpos layout: roadrunner's reset_qpos, base at
// (0, 0, 1) upright. Throws lipwalk::InputError naming a joint the model lacks.
std::vector<double> DigitV3NominalQpos(const mjModel* m);

// The two foot collision boxes ("left-foot", "right-foot"); throws InputError if missing.
std::vector<int> DigitV3FootGeoms(const mjModel* m);

struct StandSolve {
  std::vector<double> qpos;        // the keyframe
  ClosureSolveResult closure;      // the loop-closure solve from the nominal pose
  double floor_shift_m = 0;        // how far the base moved down/up to put the feet on the floor
  double max_toe_motor_change_rad = 0;  // level_feet: largest toe A/B move from the nominal
};

// Nominal pose -> closures solved over the passive dofs but the springs (motors and the shin and
// heel springs kept at the nominal) -> lowest
// foot-box corner on the floor. The public nominal pose has the feet pitched 1.5 deg toe-up
// (sole centre 3.3 mm above the heel edge); with level_feet the toe A/B motors join the solve
// with two more rows per foot (the foot box's z axis vertical), so the whole sole is on the floor.
StandSolve SolveDigitV3Stand(const mjModel* m, bool level_feet = true);

// PD gains per actuator (joint side) that hold the stand: the stiff set that stood the public
// model (hip roll / pitch 600/60, hip yaw 300/20, knee 1400/120, toes 400/60, arms 400/40).
void DigitV3HoldGains(const mjModel* m, std::vector<double>* kp, std::vector<double>* kd);

}  // namespace lipwalk::robot
