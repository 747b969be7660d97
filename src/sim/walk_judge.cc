#include "sim/walk_judge.h"

#include <algorithm>
#include <cmath>

#include "robot/kinematics.h"
#include "sim/world.h"

namespace lipwalk::sim {
namespace {

constexpr double kFallTorsoHeight_m = 0.55;
constexpr double kFallTiltCos = 0.6427876;  // torso z axis more than 50 deg from vertical
constexpr double kDampingAfterFall_s = 0.5;
constexpr double kLateralErrorFrom_s = 10.0;  // the mean lateral error skips the start-up
constexpr double kSamplePeriod_s = 0.01;      // of the velocity samples

}  // namespace

bool TorsoFallen(const BaseState& base, const Terrain& terrain) {
  const double tilt_cos = base.orientation_W.toRotationMatrix()(2, 2);
  const double ground_z = ShapeGroundHeight_m(terrain, base.position_W.x(), base.position_W.y());
  return base.position_W.z() - ground_z < kFallTorsoHeight_m || tilt_cos < kFallTiltCos;
}

bool TorsoFallen(const mjData& d, const Terrain& terrain) {
  BaseState base;
  base.position_W = Eigen::Map<const Eigen::Vector3d>(d.qpos);
  base.orientation_W = Eigen::Quaterniond(d.qpos[3], d.qpos[4], d.qpos[5], d.qpos[6]);
  return TorsoFallen(base, terrain);
}

WalkJudge::WalkJudge(const WalkConfig& scenario, const BaseState& start, bool record_velocity,
                     double control_dt_s)
    : command_(scenario.command),
      terrain_(scenario.world.terrain),
      duration_s_(scenario.sim.duration_s),
      stop_at_end_s_(scenario.sim.stop_at_end_s),
      record_velocity_(record_velocity),
      sample_every_(std::max(1, static_cast<int>(std::lround(kSamplePeriod_s / control_dt_s)))),
      start_xy_m_(start.position_W.head<2>()),
      last_time_s_(start.time_s) {
  if (record_velocity_) {
    const long ticks = std::lround(scenario.sim.duration_s / control_dt_s);
    samples_.reserve(static_cast<std::size_t>(std::max(0L, ticks / sample_every_ + 2)));
  }
}

void WalkJudge::AfterTick(const TickContext& tick) {
  last_time_s_ = tick.base.time_s;
  Record(tick);
  DetectFallOrFault(tick);
}

void WalkJudge::Record(const TickContext& tick) {
  const control::ControllerTelemetry& telemetry = tick.controller->telemetry();
  if (telemetry.steps != last_steps_) {
    last_steps_ = telemetry.steps;
    if (tick.t_s >= kLateralErrorFrom_s) {
      lateral_error_sum_ += telemetry.last_error_y.norm();
      ++lateral_error_count_;
    }
  }
  const Eigen::Vector2d base_xy = tick.base.position_W.head<2>();
  max_drift_m_ = std::max(max_drift_m_, (base_xy - start_xy_m_).norm());
  if (!record_velocity_ || tick.index % sample_every_ != 0) return;
  const double base_yaw_rad = robot::YawOf(tick.base.orientation_W.toRotationMatrix());
  double unwrapped = base_yaw_rad;
  if (!samples_.empty()) {
    const double previous = samples_.back().base_yaw_rad;
    unwrapped = previous + std::remainder(base_yaw_rad - previous, 2.0 * EIGEN_PI);
  }
  samples_.push_back(Sample{tick.base.time_s, base_xy, telemetry.heading_rad, unwrapped});
}

// Then the fail-safe: damping only, for a moment, then the run stops (done()).
void WalkJudge::DetectFallOrFault(const TickContext& tick) {
  const double t_s = tick.base.time_s;
  if (!fell_ && TorsoFallen(tick.base, terrain_)) {
    fell_ = true;
    fall_time_s_ = t_s;
    tick.controller->EnterDampingMode();
    damping_until_s_ = t_s + kDampingAfterFall_s;
  }
  if (!fell_ && !fault_stop_ && tick.controller->telemetry().invalid_measurement_fault) {
    fault_stop_ = true;
    fault_time_s_ = t_s;
    damping_until_s_ = t_s + kDampingAfterFall_s;
  }
}

WalkSummary WalkJudge::Verdict(const BaseState& end) const {
  WalkSummary summary;
  summary.fell = fell_;
  summary.fall_time_s = fall_time_s_;
  summary.fault_stop = fault_stop_;
  summary.fault_time_s = fault_time_s_;
  summary.duration_s = end.time_s;
  summary.start_xy_m = start_xy_m_;
  summary.end_xy_m = end.position_W.head<2>();
  summary.max_horizontal_drift_m = max_drift_m_;
  summary.mean_lateral_error =
      lateral_error_count_ > 0 ? lateral_error_sum_ / lateral_error_count_ : 0.0;
  summary.segments = Segments(fell_ ? fall_time_s_ : end.time_s);
  return summary;
}

// Per command segment: mean velocity over its last 10 s (or second half), from displacement.
std::vector<SegmentResult> WalkJudge::Segments(double end_s) const {
  std::vector<SegmentResult> segments;
  // The commanded part of the run ends where the clean stop begins.
  const double walk_end_s = duration_s_ - stop_at_end_s_;
  for (std::size_t i = 0; i < command_.size(); ++i) {
    SegmentResult result;
    result.t_start_s = command_[i].t_s;
    result.t_end_s =
        std::min(walk_end_s, i + 1 < command_.size() ? command_[i + 1].t_s : walk_end_s);
    if (result.t_start_s >= walk_end_s) break;
    result.cmd_vx_mps = command_[i].vx_mps;
    result.cmd_vy_mps = command_[i].vy_mps;
    result.cmd_yaw_rate_radps = command_[i].yaw_rate_radps;
    const double length = result.t_end_s - result.t_start_s;
    result.window_start_s = result.t_end_s - std::min(10.0, 0.5 * length);
    result.complete = !samples_.empty() && end_s >= result.t_end_s - 1e-6;
    if (result.complete) MeasureWindow(&result);
    segments.push_back(result);
  }
  return segments;
}

// The window's displacement, each 10 ms piece rotated into the heading frame of its start.
void WalkJudge::MeasureWindow(SegmentResult* result) const {
  auto index_at = [this](double t_s) {
    std::size_t i = 0;
    while (i + 1 < samples_.size() && samples_[i].t_s < t_s) ++i;
    return i;
  };
  const std::size_t first = index_at(result->window_start_s);
  const std::size_t last = index_at(result->t_end_s - 1e-3);
  Eigen::Vector2d displacement_H = Eigen::Vector2d::Zero();
  for (std::size_t k = first; k < last; ++k) {
    const Eigen::Matrix2d R_HW = Eigen::Rotation2Dd(-samples_[k].heading_rad).toRotationMatrix();
    displacement_H += R_HW * (samples_[k + 1].base_xy - samples_[k].base_xy);
  }
  const double window = samples_[last].t_s - samples_[first].t_s;
  if (window > 0.0) {
    result->mean_vx_mps = displacement_H.x() / window;
    result->mean_vy_mps = displacement_H.y() / window;
    result->mean_yaw_rate_radps =
        (samples_[last].base_yaw_rad - samples_[first].base_yaw_rad) / window;
  }
  result->error_vx_mps = result->mean_vx_mps - result->cmd_vx_mps;
  result->error_vy_mps = result->mean_vy_mps - result->cmd_vy_mps;
  result->error_yaw_rate_radps = result->mean_yaw_rate_radps - result->cmd_yaw_rate_radps;
}

}  // namespace lipwalk::sim
