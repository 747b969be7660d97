#include "lip/lip_model.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lipwalk::lip {
namespace {

// Spectral radius below which a closed loop is called Schur stable. A margin rather than a plain
// "< 1" so that rounding cannot turn a marginal gain into a stable one.
constexpr double kSchurMargin = 1e-9;

Eigen::Matrix2d RequireStableResolvent(const StepToStep& map, const Eigen::RowVector2d& K) {
  const Eigen::Matrix2d closed_loop = ClosedLoop(map, K);
  if (!IsSchurStable(closed_loop)) {
    throw std::domain_error("A + B K is not Schur stable: the error has no fixed point");
  }
  return (Eigen::Matrix2d::Identity() - closed_loop).inverse();
}

}  // namespace

double LipParams::Lambda_1ps() const { return std::sqrt(gravity_mps2 / z0_m); }

Eigen::Matrix2d Propagator(const LipParams& params, double t_s) {
  const double lambda = params.Lambda_1ps();
  const double c = std::cosh(lambda * t_s);
  const double s = std::sinh(lambda * t_s);
  Eigen::Matrix2d m;
  m << c, s / lambda, lambda * s, c;
  return m;
}

double Sigma1(const LipParams& params) {
  const double lambda = params.Lambda_1ps();
  return lambda / std::tanh(lambda * params.step_time_s / 2.0);
}

double Sigma2(const LipParams& params) {
  const double lambda = params.Lambda_1ps();
  return lambda * std::tanh(lambda * params.step_time_s / 2.0);
}

double D2(const LipParams& params, double vd_y_mps) {
  const double lambda = params.Lambda_1ps();
  const double sech = 1.0 / std::cosh(lambda * params.step_time_s / 2.0);
  return lambda * lambda * sech * sech * params.step_time_s * vd_y_mps / (2.0 * Sigma2(params));
}

StepToStep StepToStepMap(const LipParams& params) {
  const Eigen::Matrix2d m = Propagator(params, params.step_time_s);
  return StepToStep{m, m * Eigen::Vector2d(-1.0, 0.0)};
}

P1Target P1TargetFor(const LipParams& params, double vd_x_mps) {
  const double half_step_m = vd_x_mps * params.step_time_s / 2.0;
  return P1Target{Eigen::Vector2d(1.0, Sigma1(params)) * half_step_m,
                  vd_x_mps * params.step_time_s};
}

Eigen::Vector2d P2PreImpactTarget(const LipParams& params, double vd_y_mps, double u_m) {
  return Eigen::Vector2d(u_m / 2.0, Sigma2(params) * u_m / 2.0 + D2(params, vd_y_mps));
}

P2Targets P2TargetsFor(const LipParams& params, double vd_y_mps, double width_m) {
  const double drift_m = vd_y_mps * params.step_time_s;
  const double u_left_m = width_m + drift_m;
  const double u_right_m = -width_m + drift_m;
  return P2Targets{u_left_m, u_right_m, P2PreImpactTarget(params, vd_y_mps, u_left_m),
                   P2PreImpactTarget(params, vd_y_mps, u_right_m)};
}

Eigen::RowVector2d DeadbeatGain(const LipParams& params) {
  const double lambda = params.Lambda_1ps();
  return Eigen::RowVector2d(1.0, 1.0 / (std::tanh(lambda * params.step_time_s) * lambda));
}

Eigen::RowVector2d GainForPoles(const StepToStep& map, double pole_a, double pole_b) {
  // tr(A + B K) = tr A + K B and det(A + B K) = det A + K adj(A) B (matrix determinant lemma).
  const Eigen::Matrix2d& a = map.A;
  Eigen::Matrix2d adjugate;
  adjugate << a(1, 1), -a(0, 1), -a(1, 0), a(0, 0);
  Eigen::Matrix2d rows;
  rows.row(0) = map.B.transpose();
  rows.row(1) = (adjugate * map.B).transpose();
  const Eigen::Vector2d rhs(pole_a + pole_b - a.trace(), pole_a * pole_b - a.determinant());
  return rows.partialPivLu().solve(rhs).transpose();
}

Eigen::Matrix2d ClosedLoop(const StepToStep& map, const Eigen::RowVector2d& K) {
  return map.A + map.B * K;
}

double SpectralRadius(const Eigen::Matrix2d& m) {
  const double half_trace = m.trace() / 2.0;
  const double det = m.determinant();
  const double discriminant = half_trace * half_trace - det;
  if (discriminant >= 0.0) {
    const double root = std::sqrt(discriminant);
    return std::max(std::abs(half_trace + root), std::abs(half_trace - root));
  }
  return std::sqrt(det);  // complex pair: |z|^2 = det
}

bool IsSchurStable(const Eigen::Matrix2d& m) {
  return m.allFinite() && SpectralRadius(m) < 1.0 - kSchurMargin;
}

bool IsSchurStable(const StepToStep& map, const Eigen::RowVector2d& K) {
  return IsSchurStable(ClosedLoop(map, K));
}

Eigen::Vector2d PersistentError(const StepToStep& map, const Eigen::RowVector2d& K,
                                const Eigen::Vector2d& xi) {
  return RequireStableResolvent(map, K) * xi;
}

Eigen::Vector2d SteadyStateSensitivity(const StepToStep& map, const Eigen::RowVector2d& K) {
  return RequireStableResolvent(map, K) * map.B;
}

ConstantCorrectionFloor BestConstantCorrection(const StepToStep& map, const Eigen::RowVector2d& K,
                                               const Eigen::Vector2d& xi) {
  const Eigen::Matrix2d resolvent = RequireStableResolvent(map, K);
  const Eigen::Vector2d g = resolvent * map.B;
  const Eigen::Vector2d e_uncorrected = resolvent * xi;
  // min over phi of |e_uncorrected + g phi|: the projection of -e_uncorrected on g.
  const double phi_m = -g.dot(e_uncorrected) / g.squaredNorm();
  const Eigen::Vector2d error = e_uncorrected + g * phi_m;
  return ConstantCorrectionFloor{phi_m, error, error.norm()};
}

}  // namespace lipwalk::lip
