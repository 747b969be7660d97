#pragma once
// The judge of a walk: watches every tick's base state and the controller's telemetry, detects
// a fall (and puts the controller in damping mode) or a fault stop, says when the run is over
// (0.5 s of damping after either), and makes the verdict: drift, lateral error, per-segment mean
// velocities (WalkSummary). Backend-independent: it reads BaseState (truth in simulation).

#include <Eigen/Core>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/scenario.h"
#include "sim/walk_loop.h"
#include "sim/walk_summary.h"

namespace lipwalk::sim {

// The fall criterion: torso less than 0.55 m above the ground under it (the terrain's shape,
// ShapeGroundHeight_m; walking 3 m down a 10 deg slope is not a fall) or tilted more than 50 deg.
bool TorsoFallen(const BaseState& base, const Terrain& terrain = Terrain());
bool TorsoFallen(const mjData& d, const Terrain& terrain = Terrain());

class WalkJudge final : public LoopPart {
 public:
  // `start`: the base before the first tick. `record_velocity`: keep the samples (every 10 ms)
  // the segment means need, room for them reserved here from the scenario's duration and
  // `control_dt_s` (false: an endless interactive run, nothing kept).
  WalkJudge(const WalkConfig& scenario, const BaseState& start, bool record_velocity,
            double control_dt_s);

  void AfterTick(const TickContext& tick) override;

  bool fell() const { return fell_; }
  double fall_time_s() const { return fall_time_s_; }
  bool fault_stop() const { return fault_stop_; }
  double fault_time_s() const { return fault_time_s_; }
  // Fell or stopped for a fault, and the damping time after it is over.
  bool done() const { return (fell_ || fault_stop_) && last_time_s_ >= damping_until_s_; }

  // The verdict at `end` (the base after the last tick): the fall and fault fields, duration,
  // start and end, drift, lateral error and segments of WalkSummary (the rest is not the judge's).
  WalkSummary Verdict(const BaseState& end) const;

  // One sample every 10 ms (a whole number of ticks), for the segment means.
  struct Sample {
    double t_s;
    Eigen::Vector2d base_xy;
    double heading_rad;   // the controller's commanded heading
    double base_yaw_rad;  // unwrapped
  };

 private:
  void Record(const TickContext& tick);
  void DetectFallOrFault(const TickContext& tick);
  std::vector<SegmentResult> Segments(double end_s) const;
  void MeasureWindow(SegmentResult* result) const;

  std::vector<CommandSegment> command_;
  Terrain terrain_;  // the ground the fall criterion measures the torso from
  double duration_s_;
  double stop_at_end_s_;
  bool record_velocity_;
  int sample_every_;  // ticks between samples (10 ms)
  Eigen::Vector2d start_xy_m_;
  std::vector<Sample> samples_;
  double max_drift_m_ = 0.0;
  double lateral_error_sum_ = 0.0;
  int lateral_error_count_ = 0;
  int last_steps_ = 0;
  bool fell_ = false;
  double fall_time_s_ = -1.0;
  bool fault_stop_ = false;
  double fault_time_s_ = -1.0;
  double damping_until_s_ = -1.0;
  double last_time_s_ = 0.0;
};

}  // namespace lipwalk::sim
