#pragma once
// Footstep gains K for u = u* + K (x - x*), selectable per plane: the deadbeat gain (the paper's)
// or the infinite-horizon LQR gain of the step-to-step model, for the LIP or the H-LIP.
//
// The LQR problem, on PRE-IMPACT errors e_k = x_k - x*_k and placement deviations du_k = u_k - u*_k
// (the error obeys e_{k+1} = A e_k + B du_k on the exact template):
//   minimize J = sum_{k >= 0} e_k' Q e_k + R du_k^2,
// solved by the stabilizing solution P of the discrete algebraic Riccati equation (DARE)
//   P = A' P A - A' P B (R + B' P B)^{-1} B' P A + Q,
// and K = -(R + B' P B)^{-1} B' P A (the sign fits u = u* + K e: du = K e). The optimal cost from
// e_0 is e_0' P e_0.

#include <Eigen/Core>

#include "common/settings.h"
#include "lip/hlip.h"
#include "lip/lip_model.h"

namespace lipwalk::lip {

struct LqrSolution {
  Eigen::RowVector2d K;  // du = K e
  Eigen::Matrix2d P;     // the DARE's stabilizing solution: J(e_0) = e_0' P e_0
  int iterations = 0;    // Newton steps taken from the initial (deadbeat) gain
};

// Solves the DARE by Newton's method (Hewer's iteration: the cost of the current gain from a
// discrete Lyapunov equation, then the gain optimal for that cost), started from a stabilizing gain
// (deadbeat), and checks the result: residual ~ 0 and A + B K Schur stable. Throws
// std::invalid_argument if Q is not symmetric positive semidefinite, R is not a finite positive
// number, or the map is not finite; std::domain_error if (A, B) is not stabilizable (an unstable
// mode the foot placement cannot move), if (A, Q) is not detectable (Q does not weigh an unstable
// mode, e.g. Q = 0: the optimum would let it fall), or if the iteration does not converge.
LqrSolution SolveStepLqr(const StepToStep& map, const Eigen::Matrix2d& Q, double R);

// SolveStepLqr(map, Q, R).K.
Eigen::RowVector2d LqrGain(const StepToStep& map, const Eigen::Matrix2d& Q, double R);

enum class StepGainKind { kDeadbeat, kLqr };
inline const settings::Names<StepGainKind>& StepGainKindNames() {
  static const settings::Names<StepGainKind> names = {{"deadbeat", StepGainKind::kDeadbeat},
                                                      {"lqr", StepGainKind::kLqr}};
  return names;
}

// The gain of one plane. The LQR weights (ignored by kDeadbeat) are Q = diag(q_position,
// q_velocity) on the pre-impact error and R = r_placement on the placement deviation; only their
// ratios matter. Ranges: q_position [1/m^2] and q_velocity [s^2/m^2] in [0, 1e6], not both 0;
// r_placement [1/m^2] in [1e-6, 1e6].
struct StepGainConfig {
  StepGainKind kind = StepGainKind::kDeadbeat;
  double q_position = 1.0;
  double q_velocity = 1.0;
  double r_placement = 1.0;

  // Throws lipwalk::InputError naming the field, its value and its range.
  void Validate() const;

  Eigen::Matrix2d Q() const;
};

// Validates `config`, then: kDeadbeat -> DeadbeatGain / HlipDeadbeatGain, kLqr -> LqrGain on
// StepToStepMap / HlipStepToStepMap. The H-LIP overload validates `params` too.
Eigen::RowVector2d MakeGain(const LipParams& params, const StepGainConfig& config);
Eigen::RowVector2d MakeGain(const HlipParams& params, const StepGainConfig& config);

}  // namespace lipwalk::lip
