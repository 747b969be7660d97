#include "sim/command_schedule.h"

#include "common/error.h"

namespace lipwalk::sim {

CommandSchedule::CommandSchedule(const WalkConfig& scenario, PushTarget* push_target)
    : commands_(scenario.command),
      pushes_(scenario.disturbances),
      has_stop_(scenario.sim.stop_at_end_s > 0.0),
      stop_from_s_(scenario.sim.duration_s - scenario.sim.stop_at_end_s),
      push_target_(push_target) {
  if (commands_.empty()) throw InputError("the command schedule is empty");
  if (!pushes_.empty() && push_target_ == nullptr) {
    throw InputError("disturbances need a simulated robot to push");
  }
}

const CommandSegment& CommandSchedule::SegmentAt(double t_s) const {
  std::size_t active = 0;
  for (std::size_t i = 0; i < commands_.size(); ++i) {
    if (commands_[i].t_s <= t_s) active = i;
  }
  return commands_[active];
}

Eigen::Vector3d CommandSchedule::PushAt(double t_s) const {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  for (const Disturbance& push : pushes_) {
    if (t_s >= push.t_s && t_s < push.t_s + push.duration_s)
      force += Eigen::Vector3d(push.force_N[0], push.force_N[1], push.force_N[2]);
  }
  return force;
}

bool CommandSchedule::StopDue(double t_s) const { return has_stop_ && t_s >= stop_from_s_; }

void CommandSchedule::AddPush(const Disturbance& push) {
  if (push_target_ == nullptr) throw InputError("a push needs a simulated robot");
  pushes_.push_back(push);
}

void CommandSchedule::BeforeStep(TickContext& tick) {
  const CommandSegment& segment = SegmentAt(tick.t_s);
  tick.command = control::WalkCommand{segment.vx_mps, segment.vy_mps, segment.yaw_rate_radps};
  if (StopDue(tick.t_s)) tick.controller->RequestStop();
  tick.push_W_N = PushAt(tick.t_s);
  if (push_target_ != nullptr) push_target_->SetTorsoForce(tick.push_W_N);
}

}  // namespace lipwalk::sim
