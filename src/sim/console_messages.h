#pragma once
// What a walk tells the user on stderr while it runs: one warning the first time the command is
// outside the controller's envelope (always), and with `progress`: the fall or the fault stop
// when the judge sees it and a line every 10 simulated seconds.

#include <chrono>

#include "control/walking_controller.h"
#include "sim/walk_judge.h"
#include "sim/walk_loop.h"

namespace lipwalk::sim {

class ConsoleMessages final : public LoopPart {
 public:
  // Runs after `judge` in the loop.
  ConsoleMessages(const control::CommandEnvelope& envelope, const WalkJudge& judge,
                  double duration_s, bool progress);
  void AfterTick(const TickContext& tick) override;

 private:
  void WarnCommandClamped(const TickContext& tick) const;
  void ReportProgress(const TickContext& tick);

  control::CommandEnvelope envelope_;
  const WalkJudge* judge_;
  double duration_s_;
  bool progress_;
  bool warned_command_ = false;
  bool told_fall_ = false;
  bool told_fault_ = false;
  double next_progress_s_ = 10.0;
  std::chrono::steady_clock::time_point wall_start_;
};

}  // namespace lipwalk::sim
