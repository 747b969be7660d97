#include "control/gait_phase.h"

#include <algorithm>
#include <cmath>

namespace lipwalk::control {

bool GaitPhase::MaybeStartStepping(double time_since_start_s, double nominal_step_time_s) {
  if (mode_ != GaitMode::kStanding || time_since_start_s < gait_.stand_s) return false;
  mode_ = GaitMode::kStepping;
  stance_ = robot::Side::kLeft;
  nominal_step_time_s_ = nominal_step_time_s;
  step_end_s_ = nominal_step_time_s;
  step_start_offset_s_ = 0.5 * nominal_step_time_s;
  time_in_step_s_ = step_start_offset_s_;
  time_since_touchdown_s_ = 1.0;  // the stance leg is already loaded: no Kd ramp
  return true;
}

bool GaitPhase::AdvanceStep(bool swing_foot_contact, bool early_contact, double dt_s) {
  time_in_step_s_ += dt_s;
  time_since_touchdown_s_ += dt_s;
  const double phase_now = swing_phase();
  const bool on_time = swing_foot_contact && phase_now >= gait_.touchdown_min_phase;
  const bool early = swing_foot_contact && early_contact && phase_now >= early_touchdown_min_phase_;
  const bool ends = on_time || early || phase_now >= gait_.late_touchdown_phase;
  if (ends && !swing_foot_contact) ++late_touchdowns_;
  if (early && !on_time) ++early_touchdowns_;
  return ends;
}

void GaitPhase::SwitchStance(double nominal_step_time_s) {
  if (step_end_s_ != nominal_step_time_s_) ++retimed_steps_;
  nominal_step_time_s_ = nominal_step_time_s;
  step_end_s_ = nominal_step_time_s;
  stance_ = robot::Other(stance_);
  ++steps_;
  time_in_step_s_ = 0.0;
  step_start_offset_s_ = 0.0;
  time_since_touchdown_s_ = 0.0;
  if (stop_requested_) ++steps_since_stop_;
}

void GaitPhase::UpdateStopped(double applied_vx_mps, double applied_vy_mps) {
  if (stop_requested_ && steps_since_stop_ >= 3 && std::abs(applied_vx_mps) < 1e-9 &&
      std::abs(applied_vy_mps) < 1e-9) {
    stopped_ = true;
  }
}

double GaitPhase::TimeToTouchdown_s() const { return std::max(0.0, step_end_s_ - time_in_step_s_); }

}  // namespace lipwalk::control
