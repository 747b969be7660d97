#pragma once
// The closed loop, one control tick at a time, over a WalkBackend (control::RobotInterface plus
// the base's state for the judge and the log): Read() -> the parts before the step -> controller
// Step() -> Write() -> the parts after the tick. The loop knows nothing of MuJoCo, schedules, falls
// or logs: those are LoopParts (command_schedule.h, measurement_fault.h, walk_judge.h, walk_log.h,
// ...), called in the order they were added. A hardware backend (Read() waits for the robot's next
// sample, Write() sends the torques) runs in the same loop.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "control/robot_io.h"
#include "control/walking_controller.h"

namespace lipwalk::sim {

// The base (torso) after a tick, for the judge and the log: the simulator's true state; a
// hardware backend would give its state estimate or motion capture.
struct BaseState {
  double time_s = 0.0;
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation_W = Eigen::Quaterniond::Identity();
  Eigen::Vector3d linear_velocity_W = Eigen::Vector3d::Zero();
  std::array<bool, 2> foot_contact{true, true};  // left, right: the feet touch the ground
};

// What the loop needs of a robot: the controller's interface, and the base's state for the
// parts that judge and record the walk.
class WalkBackend : public control::RobotInterface {
 public:
  // After the last Write() (before the first tick: the initial state).
  virtual BaseState base_state() const = 0;
};

// One tick as it goes through the loop. Parts before the step may set the command, add a push
// or replace the measurement the controller gets; parts after it read everything (and may act
// on the controller: the judge's damping mode after a fall).
struct TickContext {
  long index = 0;                                     // ticks since the start, 0-based
  double t_s = 0.0;                                   // the time of the measurement read this tick
  const control::Measurement* measurement = nullptr;  // what the controller gets
  control::WalkCommand command;  // the schedule's command (before the controller's envelope)
  Eigen::Vector3d push_W_N = Eigen::Vector3d::Zero();  // an external force on the torso (sim)
  const control::TorqueCommand* torque = nullptr;      // after the step
  double controller_s = 0.0;                           // wall time of the controller's Step()
  BaseState base;                                      // after Write()
  control::WalkingController* controller = nullptr;
};

class LoopPart {
 public:
  virtual ~LoopPart() = default;
  virtual void BeforeStep(TickContext& /*tick*/) {}
  virtual void AfterTick(const TickContext& /*tick*/) {}
};

// Wall-clock timing of the controller's Step() over the ticks run.
struct LoopTiming {
  double controller_s = 0.0;
  double max_tick_s = 0.0;
  int overruns = 0;  // ticks whose Step() took longer than the control period
};

class WalkLoop {
 public:
  // `control_dt_s`: the controller's period (WalkingSettings::control_dt_s), for the overruns.
  WalkLoop(WalkBackend& robot, control::WalkingController& controller, double control_dt_s);

  // Parts are not owned; they must outlive the loop. Called in the order added.
  void Add(LoopPart* part) { parts_.push_back(part); }
  void Tick();

  long ticks() const { return ticks_; }
  const LoopTiming& timing() const { return timing_; }
  const TickContext& last_tick() const { return tick_; }

 private:
  WalkBackend* robot_;
  control::WalkingController* controller_;
  double control_dt_s_;
  std::vector<LoopPart*> parts_;
  TickContext tick_;
  long ticks_ = 0;
  LoopTiming timing_;
};

}  // namespace lipwalk::sim
