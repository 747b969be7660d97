#pragma once
// The scenario's inputs in time: the command in force, the pushes on the torso and the clean
// stop at the end. As a loop part it sets each tick's command, asks the controller to stop when
// the stop is due and applies the push (to a simulated torso; a hardware run has no pushes).

#include <Eigen/Core>
#include <vector>

#include "sim/scenario.h"
#include "sim/walk_loop.h"

namespace lipwalk::sim {

// Where the pushes go: the simulated torso.
class PushTarget {
 public:
  virtual ~PushTarget() = default;
  virtual void SetTorsoForce(const Eigen::Vector3d& force_W) = 0;
};

class CommandSchedule final : public LoopPart {
 public:
  // `push_target` may be null only if the scenario has no disturbances (throws InputError).
  CommandSchedule(const WalkConfig& scenario, PushTarget* push_target);

  // The last segment starting at or before t_s (the first one before it starts).
  const CommandSegment& SegmentAt(double t_s) const;
  // The sum of the pushes in force at t_s: [t_s, t_s + duration_s) of each.
  Eigen::Vector3d PushAt(double t_s) const;
  bool StopDue(double t_s) const;

  // Interactive input (the viewer), between ticks: a command from segment.t_s on (after every
  // segment already there), a push.
  void AddCommand(const CommandSegment& segment) { commands_.push_back(segment); }
  void AddPush(const Disturbance& push);

  void BeforeStep(TickContext& tick) override;

 private:
  std::vector<CommandSegment> commands_;
  std::vector<Disturbance> pushes_;
  bool has_stop_;
  double stop_from_s_;  // the clean stop is requested from here on
  PushTarget* push_target_;
};

}  // namespace lipwalk::sim
