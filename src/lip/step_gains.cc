#include "lip/step_gains.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/error.h"
#include "lip/range_check.h"

namespace lipwalk::lip {
namespace {

// Newton steps on the DARE; from the deadbeat start the templates converge in under 10.
constexpr int kMaxNewtonSteps = 100;
// Relative tolerances of the input checks (Q's symmetry and semidefiniteness, the reach of a
// mode, Q v != 0) and of the final DARE residual.
constexpr double kInputTol = 1e-12;
constexpr double kResidualTol = 1e-9;

// Smallest eigenvalue of a symmetric 2x2 matrix, in closed form.
double MinEigenvalue(const Eigen::Matrix2d& m) {
  const double mean = (m(0, 0) + m(1, 1)) / 2.0;
  const double radius = std::hypot((m(0, 0) - m(1, 1)) / 2.0, (m(0, 1) + m(1, 0)) / 2.0);
  return mean - radius;
}

void RequireValidWeights(const StepToStep& map, const Eigen::Matrix2d& Q, double R) {
  if (!(std::isfinite(R) && R > 0.0)) {
    std::ostringstream message;
    message << "LqrGain: R = " << R << " must be finite and > 0";
    throw std::invalid_argument(message.str());
  }
  if (!Q.allFinite()) throw std::invalid_argument("LqrGain: Q has a non-finite entry");
  const double q_scale = Q.cwiseAbs().maxCoeff();
  if (std::abs(Q(0, 1) - Q(1, 0)) > kInputTol * q_scale) {
    throw std::invalid_argument("LqrGain: Q must be symmetric");
  }
  const double q_min = MinEigenvalue(Q);
  if (q_min < -kInputTol * q_scale) {
    std::ostringstream message;
    message << "LqrGain: Q must be positive semidefinite (smallest eigenvalue " << q_min << ")";
    throw std::invalid_argument(message.str());
  }
  if (!map.A.allFinite() || !map.B.allFinite()) {
    throw std::invalid_argument("LqrGain: the step-to-step map has a non-finite entry");
  }
}

// The real modes of A (eigenvalue mu, left eigenvector w: w' A = mu w') and how well one input
// reaches each: |w' B| / (|w| |B|), a scale-free PBH test (the determinant of [B, A B] is not: for
// a fast template it is ~1e-17 relative although both modes are well within reach).
struct Mode {
  double mu;
  double reach;
  Eigen::Vector2d w;
};

// At most two modes, held in place: the LQR gain is remade in the control tick when the step time
// changes (the speed schedule), which must not allocate.
struct Modes {
  std::array<Mode, 2> items{};
  int count = 0;
  const Mode* begin() const { return items.data(); }
  const Mode* end() const { return items.data() + count; }
  bool empty() const { return count == 0; }
  void push_back(const Mode& mode) { items[count++] = mode; }
};

// Two real modes, or none for a complex pair (a single nonzero input reaches a complex pair in the
// plane: there is no real invariant line for B to lie in). With A = mu I, the mode with w
// orthogonal to B is unreachable whatever B.
Modes RealModes(const StepToStep& map) {
  const Eigen::Matrix2d& a = map.A;
  const double half_trace = a.trace() / 2.0;
  const double discriminant = half_trace * half_trace - a.determinant();
  if (discriminant < 0.0) return {};
  const double b_norm = map.B.norm();
  Modes modes;
  for (const double mu :
       {half_trace + std::sqrt(discriminant), half_trace - std::sqrt(discriminant)}) {
    const Eigen::Vector2d from_col0(a(1, 0), mu - a(0, 0));
    const Eigen::Vector2d from_col1(mu - a(1, 1), a(0, 1));
    Eigen::Vector2d w = from_col0.norm() >= from_col1.norm() ? from_col0 : from_col1;
    if (w.norm() == 0.0) {  // A = mu I
      if (b_norm == 0.0) {
        w = Eigen::Vector2d(1.0, 0.0);
      } else {
        w = Eigen::Vector2d(-map.B(1), map.B(0));
      }
    }
    const double reach = b_norm == 0.0 ? 0.0 : std::abs(w.dot(map.B)) / (w.norm() * b_norm);
    modes.push_back(Mode{mu, reach, w});
  }
  return modes;
}

bool IsControllable(const StepToStep& map) {
  if (map.B.norm() == 0.0) return false;
  for (const Mode& mode : RealModes(map)) {
    if (!(mode.reach > kInputTol)) return false;
  }
  return true;
}

// Every mode with |eigenvalue| >= 1 must be reachable by the foot placement.
void RequireStabilizable(const StepToStep& map) {
  if (IsControllable(map)) return;
  double worst = 0.0;
  const Modes modes = RealModes(map);
  if (modes.empty()) {
    worst = SpectralRadius(map.A);  // B = 0 with a complex pair
  } else {
    for (const Mode& mode : modes) {
      if (!(mode.reach > kInputTol)) worst = std::max(worst, std::abs(mode.mu));
    }
  }
  if (!(worst < 1.0)) {
    std::ostringstream message;
    message << "LqrGain: (A, B) is not stabilizable: the mode of eigenvalue "
               "modulus "
            << worst << " cannot be moved by the foot placement";
    throw std::domain_error(message.str());
  }
}

// PBH test of (A, Q): every mode of A with |eigenvalue| >= 1 must show in the cost, Q v != 0 for
// its eigenvector v. Otherwise the optimum leaves it alone (Q = 0: do nothing, at zero cost).
void RequireDetectable(const StepToStep& map, const Eigen::Matrix2d& Q) {
  const Eigen::Matrix2d& a = map.A;
  const double q_scale = Q.cwiseAbs().maxCoeff();
  const auto fail = [](double modulus) {
    std::ostringstream message;
    message << "LqrGain: Q does not weigh the unstable mode (eigenvalue modulus " << modulus
            << "): the optimum would let it diverge; (A, Q) must be detectable";
    throw std::domain_error(message.str());
  };
  const double half_trace = a.trace() / 2.0;
  const double discriminant = half_trace * half_trace - a.determinant();
  if (discriminant < 0.0) {
    // A complex pair: its (complex) eigenvector spans the plane, so any Q != 0 sees it.
    const double modulus = std::sqrt(a.determinant());
    if (modulus >= 1.0 && q_scale == 0.0) fail(modulus);
    return;
  }
  for (const double mu :
       {half_trace + std::sqrt(discriminant), half_trace - std::sqrt(discriminant)}) {
    if (std::abs(mu) < 1.0) continue;
    // An eigenvector from either row of A - mu I; with A = mu I every vector is one, and Q must be
    // definite.
    const Eigen::Vector2d from_row0(a(0, 1), mu - a(0, 0));
    const Eigen::Vector2d from_row1(mu - a(1, 1), a(1, 0));
    const Eigen::Vector2d v = from_row0.norm() >= from_row1.norm() ? from_row0 : from_row1;
    if (v.norm() == 0.0) {
      if (!(MinEigenvalue(Q) > kInputTol * q_scale)) fail(std::abs(mu));
    } else if (!((Q * v).norm() > kInputTol * q_scale * v.norm())) {
      fail(std::abs(mu));
    }
  }
}

// A gain that stabilizes a stabilizable map: the deadbeat pole placement if (A, B) is controllable;
// otherwise none if A is stable, or else K = -mu w' / (w' B) for the reachable unstable mode (mu,
// w), which moves it to 0 and leaves the other (stable, unreachable) one.
Eigen::RowVector2d InitialStabilizingGain(const StepToStep& map) {
  if (IsControllable(map)) return GainForPoles(map, 0.0, 0.0);
  if (IsSchurStable(map.A)) return Eigen::RowVector2d::Zero();
  for (const Mode& mode : RealModes(map)) {
    if (std::abs(mode.mu) >= 1.0) return -mode.mu * mode.w.transpose() / mode.w.dot(map.B);
  }
  return Eigen::RowVector2d::Zero();  // not reached: RequireStabilizable has thrown
}

Eigen::Matrix2d Symmetric(const Eigen::Matrix2d& m) { return (m + m.transpose()) / 2.0; }

// The solution P = P' of the Stein (discrete Lyapunov) equation P = F' P F + S for a Schur stable
// F, as a 3x3 linear system in (p00, p01, p11).
Eigen::Matrix2d SolveStein(const Eigen::Matrix2d& F, const Eigen::Matrix2d& S) {
  const auto basis = [](int i) {
    Eigen::Matrix2d e = Eigen::Matrix2d::Zero();
    if (i == 0) e(0, 0) = 1.0;
    if (i == 1) e(0, 1) = e(1, 0) = 1.0;
    if (i == 2) e(1, 1) = 1.0;
    return e;
  };
  Eigen::Matrix3d op;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Matrix2d image = basis(i) - F.transpose() * basis(i) * F;
    op.col(i) = Eigen::Vector3d(image(0, 0), image(0, 1), image(1, 1));
  }
  const Eigen::Vector3d x = op.partialPivLu().solve(Eigen::Vector3d(S(0, 0), S(0, 1), S(1, 1)));
  Eigen::Matrix2d P;
  P << x(0), x(1), x(1), x(2);
  return P;
}

Eigen::RowVector2d OptimalGain(const StepToStep& map, const Eigen::Matrix2d& P, double R) {
  return -(map.B.transpose() * P * map.A) / (R + map.B.dot(P * map.B));
}

Eigen::Matrix2d RiccatiResidual(const StepToStep& map, const Eigen::Matrix2d& Q, double R,
                                const Eigen::Matrix2d& P) {
  const Eigen::RowVector2d bpa = map.B.transpose() * P * map.A;
  return map.A.transpose() * P * map.A - bpa.transpose() * bpa / (R + map.B.dot(P * map.B)) + Q - P;
}

}  // namespace

LqrSolution SolveStepLqr(const StepToStep& map, const Eigen::Matrix2d& Q, double R) {
  RequireValidWeights(map, Q, R);
  RequireStabilizable(map);
  RequireDetectable(map, Q);

  // Newton's method on the DARE (Hewer's iteration) from a stabilizing gain: the cost P_n of the
  // current gain K_n by a Stein equation, then the gain optimal for that cost, K_{n+1} = -(R + B'
  // P_n B)^{-1} B' P_n A. Every K_n stabilizes, P_n decreases monotonically to the stabilizing
  // solution, and the convergence is quadratic near it. Unlike the Riccati recursion or doubling
  // from P = Q, it never squares A, so it stays accurate for the fastest templates (|A| ~ 1e8 at z0
  // = 0.1 m, T = 2 s) and for R small against B' P B.
  LqrSolution solution;
  solution.K = InitialStabilizingGain(map);
  solution.P = Symmetric(
      SolveStein(ClosedLoop(map, solution.K), Q + R * solution.K.transpose() * solution.K));
  double residual_norm = RiccatiResidual(map, Q, R, solution.P).norm();
  for (int n = 1; n <= kMaxNewtonSteps; ++n) {
    const Eigen::RowVector2d K = OptimalGain(map, solution.P, R);
    if (!IsSchurStable(map, K)) break;  // only rounding can do this, at the solution
    const Eigen::Matrix2d P = Symmetric(SolveStein(ClosedLoop(map, K), Q + R * K.transpose() * K));
    const double next_norm = RiccatiResidual(map, Q, R, P).norm();
    if (!P.allFinite() || !(next_norm < residual_norm)) break;  // converged to rounding
    solution.K = K;
    solution.P = P;
    solution.iterations = n;
    residual_norm = next_norm;
  }
  // The gain optimal for the final P (P is the cost of the previous gain, which differs from it
  // only by rounding once converged).
  const Eigen::RowVector2d K = OptimalGain(map, solution.P, R);
  if (IsSchurStable(map, K)) solution.K = K;

  // Rounding alone leaves a residual of order eps |A|^2 |P| (A' P A and the gain term cancel).
  const double residual_scale = Q.norm() + map.A.squaredNorm() * solution.P.norm();
  if (!(residual_norm <= kResidualTol * residual_scale) || !IsSchurStable(map, solution.K)) {
    std::ostringstream message;
    message << "LqrGain: the Riccati iteration did not converge (residual " << residual_norm
            << " after " << solution.iterations << " Newton steps)";
    throw std::domain_error(message.str());
  }
  return solution;
}

Eigen::RowVector2d LqrGain(const StepToStep& map, const Eigen::Matrix2d& Q, double R) {
  return SolveStepLqr(map, Q, R).K;
}

void StepGainConfig::Validate() const {
  if (kind != StepGainKind::kDeadbeat && kind != StepGainKind::kLqr) {
    throw InputError("kind = " + std::to_string(static_cast<int>(kind)) +
                     " is not a step gain kind: must be deadbeat or lqr");
  }
  RequireInRange("q_position", q_position, 0.0, 1e6, "1/m^2");
  RequireInRange("q_velocity", q_velocity, 0.0, 1e6, "s^2/m^2");
  if (q_position == 0.0 && q_velocity == 0.0) {
    throw InputError(
        "q_position and q_velocity are both 0: at least one must be in (0, "
        "1e6] "
        "(an LQR that does not weigh the error does not stabilize)");
  }
  RequireInRange("r_placement", r_placement, 1e-6, 1e6, "1/m^2");
}

Eigen::Matrix2d StepGainConfig::Q() const {
  return Eigen::Vector2d(q_position, q_velocity).asDiagonal();
}

Eigen::RowVector2d MakeGain(const LipParams& params, const StepGainConfig& config) {
  config.Validate();
  if (config.kind == StepGainKind::kDeadbeat) return DeadbeatGain(params);
  return LqrGain(StepToStepMap(params), config.Q(), config.r_placement);
}

Eigen::RowVector2d MakeGain(const HlipParams& params, const StepGainConfig& config) {
  params.Validate();
  config.Validate();
  if (config.kind == StepGainKind::kDeadbeat) return HlipDeadbeatGain(params);
  return LqrGain(HlipStepToStepMap(params), config.Q(), config.r_placement);
}

}  // namespace lipwalk::lip
