#pragma once
// The H-LIP (Xiong & Ames, "3-D underactuated bipedal walking via H-LIP based gait synthesis and
// stepping stabilization"): the LIP of lip_model.h with a double-support phase (DSP) of duration
// Td between single-support phases (SSP) of duration T. During the DSP the horizontal CoM
// velocity is constant. At Td = 0 everything here reduces exactly (bit for bit) to lip_model.h.
//
// One step of the model, from the pre-impact state x_k = (p_m, v_mps) at the end of an SSP, with
// p relative to the stance foot of that SSP:
//   1. touchdown of the swing foot at u_m (from the old stance foot); DSP of Td with constant
//      velocity: p += v Td, v unchanged (p still measured from the old stance foot);
//   2. end of the DSP, the old stance foot lifts off: the reference switches, p -= u;
//   3. SSP of duration T on the new stance foot: x_{k+1} = M(T) x.
// So x_{k+1} = A x_k + B u_k with A = M(T) D(Td), D(Td) = [[1, Td], [0, 1]], B = M(T) [-1, 0]^T.
// A step lasts T + Td; mean velocities are over that period. The placement u is decided by the
// end of the SSP (the foot lands then), i.e. from the same pre-impact state x_k as in the LIP.

#include <Eigen/Core>

#include "lip/lip_model.h"

namespace lipwalk::lip {

// Longest double support accepted by HlipParams::Validate.
inline constexpr double kMaxDspTime_s = 1.0;

struct HlipParams {
  LipParams lip;            // z0, the SSP duration T (lip.step_time_s), g
  double dsp_time_s = 0.0;  // Td >= 0, constant-velocity double support after each SSP

  // T + Td [s], the duration of one step.
  double StepPeriod_s() const { return lip.step_time_s + dsp_time_s; }

  // Throws lipwalk::InputError naming the field, its value and its range: lip.z0_m in
  // [kMinZ0_m, kMaxZ0_m], lip.step_time_s in [kMinStepTime_s, kMaxStepTime_s], lip.gravity_mps2
  // in [1, 30], dsp_time_s in [0, kMaxDspTime_s].
  void Validate() const;
};

// D(Td) = [[1, Td], [0, 1]]: the constant-velocity flow of the DSP.
Eigen::Matrix2d DspFlow(double dsp_time_s);

// The H-LIP step-to-step map of pre-impact states: A = M(T) D(Td), B = M(T) [-1, 0]^T.
// Any gain K of the LIP becomes K + [0, Td] on the H-LIP with the SAME closed loop A + B K (the
// placement simply absorbs the DSP's travel v Td).
StepToStep HlipStepToStepMap(const HlipParams& params);

// P1 (one-step periodic) orbit of mean velocity vd_x over a step of T + Td: u* = vd_x (T + Td),
// pre-impact target x* = (p*, sigma1 p*) with p* = u* / (2 + sigma1 Td) (sigma1 of the SSP as in
// lip_model.h). The SSP is symmetric: it starts at -p* (after the DSP and the switch) and ends at
// +p* with the same velocity.
P1Target HlipP1TargetFor(const HlipParams& params, double vd_x_mps);

// Offset of the H-LIP's P2 orbital lines [m/s]:
// d2 = lambda^2 sech^2(lambda T / 2) (T + Td) vd_y / (2 sigma2 + lambda^2 Td).
double HlipD2(const HlipParams& params, double vd_y_mps);

// The pre-impact P2 target before a step of width u_m: the point of the line v = sigma2 p + d2
// with p = (u - v Td) / 2 (the SSP that ends there starts at -p after the DSP and the switch),
// i.e. v = (sigma2 u / 2 + d2) / (1 + sigma2 Td / 2). Post-switch states lie on
// v = -sigma2 p + d2.
Eigen::Vector2d HlipP2PreImpactTarget(const HlipParams& params, double vd_y_mps, double u_m);

// P2 (two-step periodic) orbit of mean lateral velocity vd_y over two steps of T + Td, nominal
// width w: u_left = +w + vd_y (T + Td), u_right = -w + vd_y (T + Td) (their sum is
// 2 vd_y (T + Td)); sides and targets as in P2TargetsFor.
P2Targets HlipP2TargetsFor(const HlipParams& params, double vd_y_mps, double width_m);

// The deadbeat gain of the H-LIP, [1, Td + coth(lambda T) / lambda]: (A + B K)^2 = 0, and A + B K
// equals the LIP's deadbeat closed loop.
Eigen::RowVector2d HlipDeadbeatGain(const HlipParams& params);

}  // namespace lipwalk::lip
