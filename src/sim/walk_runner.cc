#include "sim/walk_runner.h"

namespace lipwalk::sim {

WalkSummary RunWalk(const WalkConfig& scenario, const control::WalkingSettings& settings,
                    const RunOptions& options) {
  WalkSession session(scenario, settings, options);
  while (!session.done()) session.Tick();
  return session.Finish();
}

}  // namespace lipwalk::sim
