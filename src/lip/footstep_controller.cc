#include "lip/footstep_controller.h"

#include <algorithm>

namespace lipwalk::lip {

Eigen::Matrix2d PropagatorToStepEnd(const LipParams& params, double time_to_end_s) {
  return Propagator(params, std::max(time_to_end_s, 0.0));
}

Eigen::Vector2d PredictPreImpact(const LipParams& params, const Eigen::Vector2d& x_now,
                                 double t_into_step_s) {
  return PropagatorToStepEnd(params, params.step_time_s - t_into_step_s) * x_now;
}

SagittalFootstepLaw SagittalFootstepLaw::Make(const LipParams& params, double vd_x_mps) {
  return Make(params, vd_x_mps, DeadbeatGain(params));
}

SagittalFootstepLaw SagittalFootstepLaw::Make(const LipParams& params, double vd_x_mps,
                                              const Eigen::RowVector2d& K) {
  const P1Target target = P1TargetFor(params, vd_x_mps);
  return SagittalFootstepLaw{K, target.x_star, target.u_star_m};
}

FrontalFootstepLaw FrontalFootstepLaw::Make(const LipParams& params, double vd_y_mps,
                                            double width_m) {
  return Make(params, vd_y_mps, width_m, DeadbeatGain(params));
}

FrontalFootstepLaw FrontalFootstepLaw::Make(const LipParams& params, double vd_y_mps,
                                            double width_m, const Eigen::RowVector2d& K) {
  return FrontalFootstepLaw{K, P2TargetsFor(params, vd_y_mps, width_m)};
}

}  // namespace lipwalk::lip
