#pragma once
// Runs one walking scenario in closed loop, start to end: a WalkSession ticked until done. The
// pieces: scenario.h (what is asked), walk_session.h (the simulated walk, a tick at a time),
// walk_loop.h (the loop over the robot interface), command_schedule.h, measurement_fault.h,
// walk_judge.h, walk_log.h (its parts), walk_summary.h (the result), world.h (the world).
// Outputs are written under temporary names and renamed at the end, so an interrupted run never
// leaves a log that looks complete.

#include "control/walking_controller.h"
#include "sim/scenario.h"
#include "sim/walk_judge.h"
#include "sim/walk_session.h"
#include "sim/walk_summary.h"
#include "sim/world.h"

namespace lipwalk::sim {

WalkSummary RunWalk(const WalkConfig& scenario, const control::WalkingSettings& settings,
                    const RunOptions& options);

}  // namespace lipwalk::sim
