#pragma once
// Stage 4 of the controller: where the swing foot lands. Per plane the footstep law
// u = u* + K (x_pre - x*) + phi (deadbeat or LQR K, P1 sagittal and P2 frontal orbits), phi the
// neural regulator's correction, the step kept within reach and uncrossed (clamps counted). With
// gait.timing.adapt a step that would be clamped ends earlier or later instead (lip/step_timing.h).
// The landing point (and the end) move with the prediction until gait.swing_target_freeze_phase,
// then hold. At touchdown each regulator learns from the measured pre-impact error of the step
// that ended. The orbits and gains are those of the step's nominal duration (SetStepTime).

#include <Eigen/Core>
#include <random>

#include "adaptation/neural_regulator.h"
#include "control/command_shaper.h"
#include "control/lip_state.h"
#include "control/walking_settings.h"
#include "lip/footstep_controller.h"
#include "lip/lip_model.h"

namespace lipwalk::control {

// The placement, relative to the stance foot in the planning heading frame.
struct FootstepPlan {
  double u_x_m = 0.0;
  double u_y_m = 0.0;
  double phi_x_m = 0.0;  // the regulators' share of it
  double phi_y_m = 0.0;
  Eigen::Vector2d x_star = Eigen::Vector2d::Zero();  // the orbits' pre-impact targets
  Eigen::Vector2d y_star = Eigen::Vector2d::Zero();
  double step_end_s = 0.0;  // when this step ends, from its start (timing adaptation moves it)
};

// Where the step is: time into it, its nominal duration and its current planned end.
struct StepClock {
  double time_in_step_s = 0.0;
  double nominal_end_s = 0.3;
  double end_s = 0.3;

  double phase() const { return time_in_step_s / end_s; }
};

class FootstepPlanner {
 public:
  // `rng` draws the regulators' fixed input weights; it is not kept.
  FootstepPlanner(const WalkingSettings& settings, std::mt19937_64& rng);

  // At the start of each step: the template's step time for its orbits and gains (recomputed
  // only when it changes).
  void SetStepTime(double step_time_s);
  // Every stepping tick, after the LIP state (predicted to `clock.end_s`).
  void Plan(const LipPlaneStates& lip, robot::Side stance, const WalkCommand& applied,
            const StepClock& clock);
  // When a step ends, before the stance switches: `lip` is the last state of the ending step
  // (its measured pre-impact state), `ending_stance` its stance side.
  void OnTouchdown(const LipPlaneStates& lip, robot::Side ending_stance);

  const FootstepPlan& plan() const { return plan_; }
  // Pre-impact errors measured at the last touchdown (the paper's ||e||).
  const Eigen::Vector2d& last_error_x() const { return last_error_x_; }
  const Eigen::Vector2d& last_error_y() const { return last_error_y_; }
  int clamps() const { return clamps_; }

 private:
  struct PlaneRegulator {
    adaptation::NeuralRegulator network;
    adaptation::Hidden hidden_this_step;  // from the last Evaluate of the running step
    adaptation::Hidden hidden_last_step;  // the one whose phi placed the foot last touchdown
    bool has_last_step = false;
  };

  double Regulate(PlaneRegulator* regulator, bool enabled, const Eigen::Vector2d& x_pre,
                  const WalkCommand& applied, double mirror);
  void Learn(PlaneRegulator* regulator, const Eigen::Vector2d& error, double mirror);

  void MakeGains();

  GaitSettings gait_;
  FootstepSettings footstep_;
  lip::LipParams params_;
  lip::StepToStep step_map_;
  Eigen::RowVector2d sagittal_K_;
  Eigen::RowVector2d frontal_K_;
  lip::SagittalFootstepLaw sagittal_law_;
  lip::FrontalFootstepLaw frontal_law_;
  PlaneRegulator sagittal_;
  PlaneRegulator frontal_;
  bool frozen_ = false;
  FootstepPlan plan_;
  Eigen::Vector2d last_error_x_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_error_y_ = Eigen::Vector2d::Zero();
  int clamps_ = 0;
};

}  // namespace lipwalk::control
