#pragma once
// Stage 2 of the controller: the gait's clock. Standing for gait.stand_s, then stepping from the
// middle of a left stance (the CoM between the feet is the P2 orbit's mid-step turning point);
// the stance switches on the swing foot's contact after touchdown_min_phase x T (on a contact
// above the planned landing after ground.early_touchdown_min_phase x T), or without one at
// late_touchdown_phase x T (both counted). T is this step's end: its nominal duration, set when
// it starts (gait.timing's speed schedule), which timing adaptation may move while it swings.
// A requested stop ends after three more steps at a zero applied command. Damping is the fail-safe
// and is never left.

#include "control/walking_settings.h"
#include "robot/robot_model.h"

namespace lipwalk::control {

enum class GaitMode { kStanding, kStepping, kDamping };

class GaitPhase {
 public:
  explicit GaitPhase(const GaitSettings& gait, const GroundSettings& ground = {})
      : gait_(gait), early_touchdown_min_phase_(ground.early_touchdown_min_phase) {}

  // Standing -> stepping once gait.stand_s has passed since the start; true on that tick. The
  // first step lasts `nominal_step_time_s` and starts half-way through.
  bool MaybeStartStepping(double time_since_start_s, double nominal_step_time_s);
  // While stepping: the step clock advances `dt_s`; true when the step ends on this tick.
  // `early_contact`: the contact is above the planned landing (higher ground), which ends the
  // step from ground.early_touchdown_min_phase on.
  bool AdvanceStep(bool swing_foot_contact, bool early_contact, double dt_s);
  // The swing foot becomes the stance foot and the step clock restarts; the new step's nominal
  // duration is `nominal_step_time_s`.
  void SwitchStance(double nominal_step_time_s);
  // Timing adaptation: this step ends at `end_s` from its start instead.
  void SetStepEnd(double end_s) { step_end_s_ = end_s; }
  void EnterDamping() { mode_ = GaitMode::kDamping; }

  void RequestStop() { stop_requested_ = true; }
  bool stop_requested() const { return stop_requested_; }
  // After a stop request: stopped once three steps have passed at a zero applied velocity.
  void UpdateStopped(double applied_vx_mps, double applied_vy_mps);
  bool stopped() const { return stopped_; }

  GaitMode mode() const { return mode_; }
  bool stepping() const { return mode_ == GaitMode::kStepping; }
  robot::Side stance() const { return stance_; }
  robot::Side swing() const { return robot::Other(stance_); }
  double time_in_step_s() const { return time_in_step_s_; }
  double phase() const { return time_in_step_s_ / step_end_s_; }
  double nominal_step_time_s() const { return nominal_step_time_s_; }
  double step_end_s() const { return step_end_s_; }
  // Time into this swing, and its planned length (the first swing starts half-way).
  double swing_time_s() const { return time_in_step_s_ - step_start_offset_s_; }
  double swing_duration_s() const { return step_end_s_ - step_start_offset_s_; }
  // How far this swing is, 0 at lift-off, 1 at its planned touchdown. The touchdown window is
  // judged on it: the first swing is half a step long, and the step's own phase would open the
  // window with that foot still high.
  double swing_phase() const { return swing_time_s() / swing_duration_s(); }
  double time_since_touchdown_s() const { return time_since_touchdown_s_; }
  // The planned end of this step, from now (0 once it is due).
  double TimeToTouchdown_s() const;
  int steps() const { return steps_; }
  int late_touchdowns() const { return late_touchdowns_; }
  int early_touchdowns() const { return early_touchdowns_; }
  // Steps that ended at an adapted end (not their nominal one).
  int retimed_steps() const { return retimed_steps_; }

 private:
  GaitSettings gait_;
  GaitMode mode_ = GaitMode::kStanding;
  robot::Side stance_ = robot::Side::kLeft;
  double time_in_step_s_ = 0.0;
  double nominal_step_time_s_ = gait_.step_time_s;
  double step_end_s_ = gait_.step_time_s;
  double step_start_offset_s_ = 0.0;
  double time_since_touchdown_s_ = 0.0;
  int steps_ = 0;
  double early_touchdown_min_phase_;
  int late_touchdowns_ = 0;
  int early_touchdowns_ = 0;
  int retimed_steps_ = 0;
  bool stop_requested_ = false;
  int steps_since_stop_ = 0;
  bool stopped_ = false;
};

}  // namespace lipwalk::control
