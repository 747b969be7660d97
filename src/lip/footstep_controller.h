#pragma once
// The per-plane footstep law u = u* + K (x - x*) + phi, where x is the PREDICTED PRE-IMPACT state
// of the current step (the measured CoM state relative to the stance foot, propagated to the end
// of the step). The walking controller re-evaluates it every control tick while the foot swings,
// so everything here is a small value type with inline, allocation-free evaluation; the
// transcendental work (targets, gains) is done once per command change in the Make functions.

#include <Eigen/Core>

#include "lip/lip_model.h"

namespace lipwalk::lip {

// M(max(time_to_end_s, 0)): from now to the step's end; an end already passed (a late touchdown)
// maps the state to itself.
Eigen::Matrix2d PropagatorToStepEnd(const LipParams& params, double time_to_end_s);

// x_pre = M(T - t) x(t): the state at the end of the step if the LIP runs undisturbed from now.
// t_into_step_s beyond T clamps to T - t = 0 (a late touchdown: the current state is the best
// guess of the pre-impact one, and propagating backwards would be meaningless).
Eigen::Vector2d PredictPreImpact(const LipParams& params, const Eigen::Vector2d& x_now,
                                 double t_into_step_s);

// Sagittal plane, P1 orbit: the same target every step.
struct SagittalFootstepLaw {
  Eigen::RowVector2d K;
  Eigen::Vector2d x_star;  // pre-impact target (p_m, v_mps)
  double u_star_m;         // nominal step length

  // For commanded vd_x with gain K (the deadbeat gain unless another is given).
  static SagittalFootstepLaw Make(const LipParams& params, double vd_x_mps);
  static SagittalFootstepLaw Make(const LipParams& params, double vd_x_mps,
                                  const Eigen::RowVector2d& K);

  Eigen::Vector2d Error(const Eigen::Vector2d& x_pre) const { return x_pre - x_star; }
  // Step length [m] from the current stance foot to the next, forward positive.
  double Placement(const Eigen::Vector2d& x_pre, double phi_m = 0.0) const {
    return u_star_m + K.dot(Error(x_pre)) + phi_m;
  }
};

// Frontal plane, P2 orbit: target and nominal width alternate with the stance side.
struct FrontalFootstepLaw {
  Eigen::RowVector2d K;
  P2Targets targets;

  static FrontalFootstepLaw Make(const LipParams& params, double vd_y_mps, double width_m);
  static FrontalFootstepLaw Make(const LipParams& params, double vd_y_mps, double width_m,
                                 const Eigen::RowVector2d& K);

  const Eigen::Vector2d& Target(Side stance) const { return targets.TargetForStance(stance); }
  Eigen::Vector2d Error(const Eigen::Vector2d& y_pre, Side stance) const {
    return y_pre - Target(stance);
  }
  // Lateral placement [m] of the landing foot relative to the stance foot, +y to the left: the
  // LEFT foot lands (positive width) during a RIGHT stance.
  double Placement(const Eigen::Vector2d& y_pre, Side stance, double phi_m = 0.0) const {
    return targets.WidthForStance(stance) + K.dot(Error(y_pre, stance)) + phi_m;
  }
};

}  // namespace lipwalk::lip
