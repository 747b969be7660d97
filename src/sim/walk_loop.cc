#include "sim/walk_loop.h"

#include <algorithm>
#include <chrono>

namespace lipwalk::sim {

WalkLoop::WalkLoop(WalkBackend& robot, control::WalkingController& controller, double control_dt_s)
    : robot_(&robot), controller_(&controller), control_dt_s_(control_dt_s) {
  parts_.reserve(8);
  tick_.base = robot.base_state();
}

void WalkLoop::Tick() {
  using Clock = std::chrono::steady_clock;
  TickContext& tick = tick_;
  const control::Measurement& read = robot_->Read();
  tick.index = ticks_;
  tick.t_s = read.time_s;
  tick.measurement = &read;
  tick.command = control::WalkCommand{};
  tick.push_W_N.setZero();
  tick.controller = controller_;
  for (LoopPart* part : parts_) part->BeforeStep(tick);

  const Clock::time_point control_start = Clock::now();
  tick.torque = &controller_->Step(*tick.measurement, tick.command);
  tick.controller_s = std::chrono::duration<double>(Clock::now() - control_start).count();
  timing_.controller_s += tick.controller_s;
  timing_.max_tick_s = std::max(timing_.max_tick_s, tick.controller_s);
  if (tick.controller_s > control_dt_s_) ++timing_.overruns;

  robot_->Write(*tick.torque);
  tick.base = robot_->base_state();
  for (LoopPart* part : parts_) part->AfterTick(tick);
  ++ticks_;
}

}  // namespace lipwalk::sim
