#include "sim/console_messages.h"

#include <algorithm>
#include <iomanip>
#include <iostream>

namespace lipwalk::sim {

ConsoleMessages::ConsoleMessages(const control::CommandEnvelope& envelope, const WalkJudge& judge,
                                 double duration_s, bool progress)
    : envelope_(envelope),
      judge_(&judge),
      duration_s_(duration_s),
      progress_(progress),
      wall_start_(std::chrono::steady_clock::now()) {}

void ConsoleMessages::AfterTick(const TickContext& tick) {
  if (!warned_command_ && tick.controller->telemetry().command_clamps > 0) {
    warned_command_ = true;
    WarnCommandClamped(tick);
  }
  if (!progress_) return;
  if (judge_->fell() && !told_fall_) {
    told_fall_ = true;
    std::cerr << "lipwalk: fell at t = " << judge_->fall_time_s() << " s\n";
  }
  if (judge_->fault_stop() && !told_fault_) {
    told_fault_ = true;
    std::cerr << "lipwalk: " << control::kMaxConsecutiveInvalidMeasurements
              << " invalid measurements in a row at t = " << judge_->fault_time_s()
              << " s: damping mode, stopping\n";
  }
  ReportProgress(tick);
}

void ConsoleMessages::WarnCommandClamped(const TickContext& tick) const {
  const control::WalkCommand& requested = tick.controller->telemetry().command_requested;
  std::cerr << "lipwalk: warning: t = " << tick.t_s << " s: command vx " << requested.vx_mps
            << " m/s, vy " << requested.vy_mps << " m/s, yaw rate " << requested.yaw_rate_radps
            << " rad/s is outside the controller's envelope vx in [" << -envelope_.max_backward_mps
            << ", " << envelope_.max_forward_mps << "], |vy| <= " << envelope_.max_lateral_mps
            << " m/s, |yaw rate| <= " << envelope_.max_yaw_rate_radps
            << " rad/s: clamped to it (every such tick is counted in summary.json "
               "safety.command_clamps)\n";
}

void ConsoleMessages::ReportProgress(const TickContext& tick) {
  const double t_s = tick.base.time_s;
  if (t_s < next_progress_s_) return;
  next_progress_s_ += 10.0;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  std::cerr << "lipwalk: t = " << std::fixed << std::setprecision(0) << t_s << " / " << duration_s_
            << " s, " << tick.controller->telemetry().steps
            << " steps, x = " << std::setprecision(2) << tick.base.position_W.x() << " m, "
            << std::setprecision(1) << t_s / std::max(wall, 1e-9) << "x real time\n"
            << std::defaultfloat;
}

}  // namespace lipwalk::sim
