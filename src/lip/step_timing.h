#pragma once
// Step-timing adaptation: when the footstep law asks for a step beyond its bounds (after a push),
// end the current step earlier or later instead, so that the placement stays feasible. The
// pre-impact state is the LIP propagated to the chosen end, x_pre(t_end) = M(t_end - t) x(t); the
// law and its orbit are those of the next step (its duration is not changed). Of the ends in the
// allowed window, the one nearest the nominal end that needs no clamp, else the one needing the
// least. Bounded work: a fixed grid, then a fixed number of bisections; no allocation.

#include <Eigen/Core>

#include "lip/footstep_controller.h"
#include "lip/lip_model.h"

namespace lipwalk::lip {

// The steps retiming keeps to: outward only. A step that would cross (narrower than the minimum
// width) is not retimed: the CoM is then moving over the stance foot, and a shorter step only
// brought the swing foot down beside it sooner (Digit v3, and digit_like at 1 m/s, fell).
struct StepBounds {
  double max_length_m;  // |u_x| <= this
  double max_width_m;   // the landing foot at most this far to its side
};

struct StepTimingProblem {
  Eigen::Vector2d x_now = Eigen::Vector2d::Zero();  // sagittal LIP state now
  Eigen::Vector2d y_now = Eigen::Vector2d::Zero();  // frontal
  Side stance = Side::kLeft;
  double time_in_step_s = 0.0;
  double nominal_end_s = 0.3;  // the step's planned duration (from its start)
  double earliest_end_s = 0.2;
  double latest_end_s = 0.4;
  double phi_x_m = 0.0;  // the regulators' corrections, held over the search
  double phi_y_m = 0.0;
};

struct StepTimingChoice {
  double end_s = 0.0;        // the step's end, from its start
  double violation_m = 0.0;  // |clamp| summed over both planes at that end (0: feasible)
};

// How far the placement at `end_s` is beyond `bounds` (sum over the planes, metres).
double PlacementViolation_m(const LipParams& params, const SagittalFootstepLaw& sagittal,
                            const FrontalFootstepLaw& frontal, const StepBounds& bounds,
                            const StepTimingProblem& problem, double end_s);

// The end to use. The nominal end when it is feasible (or the window is empty); `params` gives
// z0 (its step time is not used).
StepTimingChoice ChooseStepEnd(const LipParams& params, const SagittalFootstepLaw& sagittal,
                               const FrontalFootstepLaw& frontal, const StepBounds& bounds,
                               const StepTimingProblem& problem);

}  // namespace lipwalk::lip
