#include "lip/step_timing.h"

#include <algorithm>
#include <cmath>

namespace lipwalk::lip {
namespace {

constexpr int kGridPoints = 17;
constexpr int kBisections = 20;  // the window (< 1 s) to under 1 us

double Excess(double value, double hi) { return value > hi ? value - hi : 0.0; }

}  // namespace

double PlacementViolation_m(const LipParams& params, const SagittalFootstepLaw& sagittal,
                            const FrontalFootstepLaw& frontal, const StepBounds& bounds,
                            const StepTimingProblem& problem, double end_s) {
  const Eigen::Matrix2d m = PropagatorToStepEnd(params, end_s - problem.time_in_step_s);
  const double u_x = sagittal.Placement(m * problem.x_now, problem.phi_x_m);
  const double u_y = frontal.Placement(m * problem.y_now, problem.stance, problem.phi_y_m);
  // The landing foot's side: +y (left) on a right stance.
  const double lateral_sign = problem.stance == Side::kRight ? 1.0 : -1.0;
  const double violation =
      Excess(std::abs(u_x), bounds.max_length_m) + Excess(lateral_sign * u_y, bounds.max_width_m);
  return std::isfinite(violation) ? violation : INFINITY;
}

StepTimingChoice ChooseStepEnd(const LipParams& params, const SagittalFootstepLaw& sagittal,
                               const FrontalFootstepLaw& frontal, const StepBounds& bounds,
                               const StepTimingProblem& problem) {
  auto violation = [&](double end_s) {
    return PlacementViolation_m(params, sagittal, frontal, bounds, problem, end_s);
  };
  const double nominal_violation = violation(problem.nominal_end_s);
  const double lo = std::max(problem.earliest_end_s, problem.time_in_step_s);
  const double hi = problem.latest_end_s;
  if (nominal_violation == 0.0 || !(hi > lo)) {
    return {problem.nominal_end_s, nominal_violation};
  }
  // The grid's best: feasible and nearest the nominal end, else the least violation (ties to
  // the nearer end).
  double best_end = problem.nominal_end_s;
  double best_violation = nominal_violation;
  for (int i = 0; i < kGridPoints; ++i) {
    const double end_s = lo + (hi - lo) * i / (kGridPoints - 1);
    const double v = violation(end_s);
    const bool nearer =
        std::abs(end_s - problem.nominal_end_s) < std::abs(best_end - problem.nominal_end_s);
    if (v < best_violation || (v == best_violation && nearer)) {
      best_end = end_s;
      best_violation = v;
    }
  }
  if (best_violation > 0.0) return {best_end, best_violation};
  // Feasible at best_end, not at the nominal end: bisect toward the nominal end for the feasible
  // end nearest it (the boundary between them, on the feasible side).
  double feasible = best_end;
  double infeasible = std::clamp(problem.nominal_end_s, lo, hi);
  if (violation(infeasible) == 0.0) return {infeasible, 0.0};
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (feasible + infeasible);
    (violation(mid) == 0.0 ? feasible : infeasible) = mid;
  }
  return {feasible, 0.0};
}

}  // namespace lipwalk::lip
