#include "control/footstep_planner.h"

#include <algorithm>
#include <cmath>

#include "lip/step_gains.h"
#include "lip/step_timing.h"

namespace lipwalk::control {
namespace {

lip::Side ToLipSide(robot::Side side) {
  return side == robot::Side::kLeft ? lip::Side::kLeft : lip::Side::kRight;
}

}  // namespace

FootstepPlanner::FootstepPlanner(const WalkingSettings& settings, std::mt19937_64& rng)
    : gait_(settings.gait),
      footstep_(settings.footstep),
      params_{settings.gait.com_height_m, settings.gait.step_time_s},
      sagittal_law_(lip::SagittalFootstepLaw::Make(params_, 0.0)),
      frontal_law_(lip::FrontalFootstepLaw::Make(
          params_, 0.0, settings.gait.NominalStepWidth_m(0.0, settings.gait.step_time_s))),
      sagittal_{adaptation::NeuralRegulator(settings.regulator, rng), {}, {}, false},
      frontal_{adaptation::NeuralRegulator(settings.regulator, rng), {}, {}, false} {
  const adaptation::Hidden zero = adaptation::Hidden::Zero(settings.regulator.hidden_units);
  for (PlaneRegulator* plane : {&sagittal_, &frontal_}) {
    plane->hidden_this_step = zero;
    plane->hidden_last_step = zero;
  }
  MakeGains();
  plan_.step_end_s = params_.step_time_s;
}

void FootstepPlanner::MakeGains() {
  step_map_ = lip::StepToStepMap(params_);
  sagittal_K_ = lip::MakeGain(params_, footstep_.Gain(footstep_.sagittal_gain));
  frontal_K_ = lip::MakeGain(params_, footstep_.Gain(footstep_.frontal_gain));
}

void FootstepPlanner::SetStepTime(double step_time_s) {
  if (step_time_s == params_.step_time_s) return;
  params_.step_time_s = step_time_s;
  MakeGains();
}

double FootstepPlanner::Regulate(PlaneRegulator* regulator, bool enabled,
                                 const Eigen::Vector2d& x_pre, const WalkCommand& applied,
                                 double mirror) {
  if (!enabled) return 0.0;
  // The frontal plane is mirrored on left stances so that a left/right-symmetric mismatch is one
  // constant correction to learn, not two of opposite sign.
  adaptation::Input input;
  input.x_pre = mirror * x_pre;
  input.vd_x_mps = applied.vx_mps;
  input.vd_y_mps = mirror * applied.vy_mps;
  const adaptation::Output output = regulator->network.Evaluate(input);
  regulator->hidden_this_step = output.hidden;
  return mirror * output.phi_m;
}

void FootstepPlanner::Learn(PlaneRegulator* regulator, const Eigen::Vector2d& error,
                            double mirror) {
  if (regulator->has_last_step) {
    // The one-step sensitivity B: on the robot it measured better than the steady-state
    // direction (I - A - B K)^-1 B that is exact on the template (docs/tuning.md).
    regulator->network.Learn(regulator->hidden_last_step, mirror * error, step_map_.B);
  }
  regulator->hidden_last_step = regulator->hidden_this_step;
  regulator->has_last_step = true;
}

void FootstepPlanner::OnTouchdown(const LipPlaneStates& lip, robot::Side ending_stance) {
  last_error_x_ = sagittal_law_.Error(lip.x);
  last_error_y_ = frontal_law_.Error(lip.y, ToLipSide(ending_stance));
  // The error at the end of this stance was caused by the phi that placed this stance foot, the
  // one evaluated during the previous stance on the other side, mirrored with that stance's
  // sign: d e / d(network output) = mirror_previous * B. (This stance's sign ascends.)
  const double mirror_previous = ending_stance == robot::Side::kLeft ? 1.0 : -1.0;
  if (footstep_.sagittal.adapt) {
    const Eigen::Map<const Eigen::Vector2d> weights(footstep_.sagittal_error_weights.data());
    const Eigen::Vector2d weighted_error =
        weights.cwiseProduct(weights.cwiseProduct(last_error_x_));
    Learn(&sagittal_, weighted_error, 1.0);
  }
  if (footstep_.frontal.adapt) Learn(&frontal_, last_error_y_, mirror_previous);
  frozen_ = false;  // the next step's landing point follows its prediction again
}

void FootstepPlanner::Plan(const LipPlaneStates& lip, robot::Side stance,
                           const WalkCommand& applied, const StepClock& clock) {
  const lip::Side lip_stance = ToLipSide(stance);
  sagittal_law_ = lip::SagittalFootstepLaw::Make(params_, applied.vx_mps, sagittal_K_);
  frontal_law_ = lip::FrontalFootstepLaw::Make(
      params_, applied.vy_mps, gait_.NominalStepWidth_m(applied.vy_mps, params_.step_time_s),
      frontal_K_);
  plan_.x_star = sagittal_law_.x_star;
  plan_.y_star = frontal_law_.Target(lip_stance);

  if (clock.phase() >= gait_.swing_target_freeze_phase) frozen_ = true;
  if (frozen_) return;
  plan_.step_end_s = clock.end_s;
  const double mirror = stance == robot::Side::kLeft ? -1.0 : 1.0;
  plan_.phi_x_m = Regulate(&sagittal_, footstep_.sagittal.adapt, lip.x_pre, applied, 1.0);
  plan_.phi_y_m = Regulate(&frontal_, footstep_.frontal.adapt, lip.y_pre, applied, mirror);
  Eigen::Vector2d x_pre = lip.x_pre;
  Eigen::Vector2d y_pre = lip.y_pre;
  if (gait_.timing.adapt) {
    const double retimed_length_m =
        std::abs(sagittal_law_.u_star_m) + gait_.timing.step_length_margin_m;
    const lip::StepBounds bounds{std::min(retimed_length_m, footstep_.max_step_length_m),
                                 footstep_.max_step_width_m};
    lip::StepTimingProblem problem;
    problem.x_now = lip.x;
    problem.y_now = lip.y;
    problem.stance = lip_stance;
    problem.time_in_step_s = clock.time_in_step_s;
    problem.nominal_end_s = clock.nominal_end_s;
    // Not moved nearer than min_time_to_touchdown_s to now, but an end already that near stays.
    problem.earliest_end_s = std::max(
        gait_.timing.min_step_time_s,
        std::min(clock.time_in_step_s + gait_.timing.min_time_to_touchdown_s, clock.end_s));
    problem.latest_end_s = gait_.timing.max_step_time_s;
    problem.phi_x_m = plan_.phi_x_m;
    problem.phi_y_m = plan_.phi_y_m;
    plan_.step_end_s =
        lip::ChooseStepEnd(params_, sagittal_law_, frontal_law_, bounds, problem).end_s;
    if (plan_.step_end_s != clock.end_s) {  // else lip's prediction is already to that end
      const Eigen::Matrix2d to_end =
          lip::PropagatorToStepEnd(params_, plan_.step_end_s - clock.time_in_step_s);
      x_pre = to_end * lip.x;
      y_pre = to_end * lip.y;
    }
  }
  const double u_x = sagittal_law_.Placement(x_pre, plan_.phi_x_m);
  const double u_y = frontal_law_.Placement(y_pre, lip_stance, plan_.phi_y_m);
  // Within reach, and the left foot lands to the left of the right one and vice versa.
  const double max_len = footstep_.max_step_length_m;
  const double u_x_clamped = std::clamp(u_x, -max_len, max_len);
  const double lateral_sign = stance == robot::Side::kRight ? 1.0 : -1.0;
  const double u_y_clamped =
      lateral_sign *
      std::clamp(lateral_sign * u_y, footstep_.min_step_width_m, footstep_.max_step_width_m);
  if (u_x_clamped != u_x || u_y_clamped != u_y || !std::isfinite(u_x) || !std::isfinite(u_y)) {
    ++clamps_;
  }
  plan_.u_x_m = std::isfinite(u_x_clamped) ? u_x_clamped : 0.0;
  plan_.u_y_m = std::isfinite(u_y_clamped) ? u_y_clamped : lateral_sign * gait_.step_width_m;
}

}  // namespace lipwalk::control
