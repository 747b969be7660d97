#include "lip/hlip.h"

#include <cmath>
#include <sstream>
#include <string>

#include "common/error.h"
#include "lip/range_check.h"

namespace lipwalk::lip {

// The formulas below are written so that at Td = 0 they perform the same floating-point operations
// as their lip_model.cc counterparts (x + 0, x * 1, x / 1 are exact): the H-LIP at Td = 0 IS the
// LIP, not an approximation of it.

void HlipParams::Validate() const {
  RequireInRange("lip.z0_m", lip.z0_m, kMinZ0_m, kMaxZ0_m, "m");
  RequireInRange("lip.step_time_s", lip.step_time_s, kMinStepTime_s, kMaxStepTime_s, "s");
  RequireInRange("lip.gravity_mps2", lip.gravity_mps2, 1.0, 30.0, "m/s^2");
  RequireInRange("dsp_time_s", dsp_time_s, 0.0, kMaxDspTime_s, "s");
}

Eigen::Matrix2d DspFlow(double dsp_time_s) {
  Eigen::Matrix2d d;
  d << 1.0, dsp_time_s, 0.0, 1.0;
  return d;
}

StepToStep HlipStepToStepMap(const HlipParams& params) {
  const Eigen::Matrix2d m = Propagator(params.lip, params.lip.step_time_s);
  return StepToStep{m * DspFlow(params.dsp_time_s), m * Eigen::Vector2d(-1.0, 0.0)};
}

P1Target HlipP1TargetFor(const HlipParams& params, double vd_x_mps) {
  const double sigma1 = Sigma1(params.lip);
  const double u_star_m = vd_x_mps * params.StepPeriod_s();
  // Periodicity with v equal at both ends of the SSP makes it symmetric: it runs from -p* to p*,
  // and -p* = p* + v* Td - u* (DSP then switch), v* = sigma1 p*.
  const double p_star_m = u_star_m / (2.0 + sigma1 * params.dsp_time_s);
  return P1Target{Eigen::Vector2d(p_star_m, sigma1 * p_star_m), u_star_m};
}

double HlipD2(const HlipParams& params, double vd_y_mps) {
  const double lambda = params.lip.Lambda_1ps();
  const double sech = 1.0 / std::cosh(lambda * params.lip.step_time_s / 2.0);
  return lambda * lambda * sech * sech * params.StepPeriod_s() * vd_y_mps /
         (2.0 * Sigma2(params.lip) + lambda * lambda * params.dsp_time_s);
}

Eigen::Vector2d HlipP2PreImpactTarget(const HlipParams& params, double vd_y_mps, double u_m) {
  const double sigma2 = Sigma2(params.lip);
  const double td_s = params.dsp_time_s;
  const double v_mps =
      (sigma2 * u_m / 2.0 + HlipD2(params, vd_y_mps)) / (1.0 + sigma2 * td_s / 2.0);
  return Eigen::Vector2d((u_m - v_mps * td_s) / 2.0, v_mps);
}

P2Targets HlipP2TargetsFor(const HlipParams& params, double vd_y_mps, double width_m) {
  const double drift_m = vd_y_mps * params.StepPeriod_s();
  const double u_left_m = width_m + drift_m;
  const double u_right_m = -width_m + drift_m;
  return P2Targets{u_left_m, u_right_m, HlipP2PreImpactTarget(params, vd_y_mps, u_left_m),
                   HlipP2PreImpactTarget(params, vd_y_mps, u_right_m)};
}

Eigen::RowVector2d HlipDeadbeatGain(const HlipParams& params) {
  // A + B K = M(T) (D(Td) - e1 K): with K = K_lip + [0, Td] this is M(T) (I - e1 K_lip), the LIP's
  // deadbeat closed loop.
  return DeadbeatGain(params.lip) + Eigen::RowVector2d(0.0, params.dsp_time_s);
}

}  // namespace lipwalk::lip
