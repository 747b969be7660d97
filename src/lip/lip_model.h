#pragma once
// The linear inverted pendulum (LIP) template: closed-form propagation, the P1 / P2 orbits of a
// commanded walking velocity, the step-to-step map and the linear footstep gains that stabilize
// it. Pure functions on small value types; no state, no allocation.
//
// Conventions (see ../shared/notes/paper-math.md, which corrects the paper's slips):
// - One plane's LIP state is x = (p_m, v_mps): CoM position and velocity RELATIVE TO THE STANCE
//   FOOT, along x (sagittal) or y (frontal, +y to the left).
// - A foot placement u_m is the vector from the current stance foot to the next one. At impact
//   p+ = p- - u, v+ = v-.
// - The step-to-step map acts on PRE-IMPACT states: x_{k+1} = A x_k + B u_k, A = M(T),
//   B = M(T) [-1, 0]^T.

#include <Eigen/Core>

namespace lipwalk::lip {

// Plausible ranges of the template's parameters, shared by every validator (the command line,
// the configuration): outside them the LIP is not a model of a walking biped.
inline constexpr double kMinZ0_m = 0.1;
inline constexpr double kMaxZ0_m = 3.0;
inline constexpr double kMinStepTime_s = 0.05;
inline constexpr double kMaxStepTime_s = 2.0;

struct LipParams {
  double z0_m;         // constant CoM height over the stance foot
  double step_time_s;  // single-support duration T (leg swap is instantaneous)
  double gravity_mps2 = 9.81;

  // sqrt(g / z0), the pendulum's divergence rate [1/s].
  double Lambda_1ps() const;
};

// Which foot is on the ground during a step. The foot that lands at the end of the step is the
// other one.
enum class Side { kLeft, kRight };

constexpr Side Other(Side side) { return side == Side::kLeft ? Side::kRight : Side::kLeft; }

// M(t): x(t) = M(t) x(0) for p'' = lambda^2 p. Valid for any t (negative t runs backwards).
Eigen::Matrix2d Propagator(const LipParams& params, double t_s);

// Slope of the P1 orbital lines v = +-sigma1 p [1/s]: lambda coth(lambda T / 2).
double Sigma1(const LipParams& params);

// Slope of the P2 orbital lines v = +-sigma2 p + d2 [1/s]: lambda tanh(lambda T / 2).
double Sigma2(const LipParams& params);

// Offset of the P2 orbital lines [m/s] for a desired mean lateral velocity vd_y_mps.
double D2(const LipParams& params, double vd_y_mps);

// The step-to-step map of pre-impact states x_{k+1} = A x_k + B u_k.
struct StepToStep {
  Eigen::Matrix2d A;
  Eigen::Vector2d B;
};

StepToStep StepToStepMap(const LipParams& params);

// P1 (sagittal, one-step periodic) orbit of mean velocity vd_x: the pre-impact target and the
// nominal step length that keeps the state on it.
struct P1Target {
  Eigen::Vector2d x_star;  // (p_m, v_mps) just before impact, on v = +sigma1 p
  double u_star_m;         // vd_x T
};

P1Target P1TargetFor(const LipParams& params, double vd_x_mps);

// The pre-impact P2 target before a step of width u_m: [u/2, sigma2 u/2 + d2], on the line
// v = sigma2 p + d2.
Eigen::Vector2d P2PreImpactTarget(const LipParams& params, double vd_y_mps, double u_m);

// P2 (frontal, two-step periodic) orbit of mean lateral velocity vd_y with nominal width w.
// The two widths satisfy u_left + u_right = 2 vd_y T; the nominal width fixes the split:
// u_left = +w + vd_y T is the step on which the LEFT foot lands (right stance), u_right =
// -w + vd_y T the one on which the RIGHT foot lands (left stance). y_star_left / y_star_right are
// the pre-impact targets of those steps.
struct P2Targets {
  double u_left_m;
  double u_right_m;
  Eigen::Vector2d y_star_left;
  Eigen::Vector2d y_star_right;

  // The nominal width and target of the step taken while `stance` is on the ground.
  double WidthForStance(Side stance) const { return stance == Side::kRight ? u_left_m : u_right_m; }
  const Eigen::Vector2d& TargetForStance(Side stance) const {
    return stance == Side::kRight ? y_star_left : y_star_right;
  }
};

P2Targets P2TargetsFor(const LipParams& params, double vd_y_mps, double width_m);

// Footstep gain K in u = u* + K (x - x*). The deadbeat gain [1, coth(lambda T) / lambda] makes
// (A + B K)^2 = 0: any error vanishes in two steps on the exact template.
Eigen::RowVector2d DeadbeatGain(const LipParams& params);

// The gain that places the closed-loop eigenvalues at two real values (inside the unit disc for
// a stable law). Both trace and determinant of A + B K are affine in K, so this is a 2x2 solve;
// GainForPoles(map, 0, 0) is the deadbeat gain.
Eigen::RowVector2d GainForPoles(const StepToStep& map, double pole_a, double pole_b);

Eigen::Matrix2d ClosedLoop(const StepToStep& map, const Eigen::RowVector2d& K);

// Largest eigenvalue modulus of a real 2x2 matrix.
double SpectralRadius(const Eigen::Matrix2d& m);

// Schur stability of A + B K: all eigenvalues strictly inside the unit circle, with a small
// margin so that a gain on the edge (spectral radius 1 - 1e-12) is not called stable.
bool IsSchurStable(const Eigen::Matrix2d& m);
bool IsSchurStable(const StepToStep& map, const Eigen::RowVector2d& K);

// The error that a constant model mismatch xi (x_{k+1} = A x_k + B u_k + xi) leaves when the
// law has no correction: e_inf = (I - A - B K)^{-1} xi, the fixed point of
// e_{k+1} = (A + B K) e_k + xi. For the deadbeat gain (A + B K)^2 = 0, so this is the paper's
// (I + A + B K) xi, reached exactly after two steps. Throws std::domain_error if A + B K is not
// Schur stable (there is no fixed point to converge to).
Eigen::Vector2d PersistentError(const StepToStep& map, const Eigen::RowVector2d& K,
                                const Eigen::Vector2d& xi);

// d e_inf / d phi for a constant correction phi added to u: (I - A - B K)^{-1} B. The one-step
// sensitivity d e_{k+1} / d phi_k is only B. Throws std::domain_error like PersistentError.
Eigen::Vector2d SteadyStateSensitivity(const StepToStep& map, const Eigen::RowVector2d& K);

// The best any constant correction phi can do against a constant xi:
// e_min = min_phi |(I - A - B K)^{-1} (B phi + xi)|, a linear least-squares problem in one
// unknown. One input per step cannot cancel the part of the mismatch outside the span of B.
struct ConstantCorrectionFloor {
  double phi_m;           // the minimizing correction
  Eigen::Vector2d error;  // the steady-state error it leaves
  double error_norm;      // e_min
};

ConstantCorrectionFloor BestConstantCorrection(const StepToStep& map, const Eigen::RowVector2d& K,
                                               const Eigen::Vector2d& xi);

}  // namespace lipwalk::lip
