// The LIP template checked by its properties: against numerical integration, as a semigroup, by
// orbits that close and the velocity they carry, by nilpotent and stable closed loops.

#include "lip/lip_model.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace lipwalk::lip {
namespace {

// (p, v, s) with s' = v: s is the CoM's travel relative to the (fixed) stance foot, so s / t is
// the mean velocity. Integrated with classical RK4, independently of the closed form.
Eigen::Vector3d IntegrateRk4(const LipParams& params, const Eigen::Vector2d& x0, double t_s,
                             int substeps) {
  const double lambda_sq = params.gravity_mps2 / params.z0_m;
  const auto f = [lambda_sq](const Eigen::Vector3d& s) {
    return Eigen::Vector3d(s(1), lambda_sq * s(0), s(1));
  };
  Eigen::Vector3d s(x0(0), x0(1), 0.0);
  const double h = t_s / substeps;
  for (int i = 0; i < substeps; ++i) {
    const Eigen::Vector3d k1 = f(s);
    const Eigen::Vector3d k2 = f(s + h / 2 * k1);
    const Eigen::Vector3d k3 = f(s + h / 2 * k2);
    const Eigen::Vector3d k4 = f(s + h * k3);
    s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return s;
}

// A spread of templates from a small robot to a tall one, fast and slow steps.
std::vector<LipParams> Templates() {
  return {{0.95, 0.3}, {0.95, 0.4}, {0.5, 0.25}, {1.2, 0.6}, {0.8, 0.35, 9.81}};
}

Eigen::Vector2d Step(const StepToStep& map, const Eigen::Vector2d& x, double u) {
  return map.A * x + map.B * u;
}

TEST(Propagator, MatchesNumericalIntegration) {
  for (const LipParams& params : Templates()) {
    for (const double t_s : {0.0, 0.05, params.step_time_s, 0.9}) {
      const Eigen::Matrix2d m = Propagator(params, t_s);
      for (const Eigen::Vector2d& x0 :
           {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(-0.1, 0.4)}) {
        const Eigen::Vector3d numeric = IntegrateRk4(params, x0, t_s, 20000);
        const Eigen::Vector2d closed_form = m * x0;
        EXPECT_LT((closed_form - numeric.head<2>()).norm(), 1e-9 * (1.0 + closed_form.norm()))
            << "z0 " << params.z0_m << " t " << t_s;
      }
    }
  }
}

TEST(Propagator, IsASemigroupWithIdentityAtZero) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> time_s(-0.6, 0.6);
  for (const LipParams& params : Templates()) {
    EXPECT_TRUE(Propagator(params, 0.0).isApprox(Eigen::Matrix2d::Identity(), 1e-15));
    for (int trial = 0; trial < 20; ++trial) {
      const double t1 = time_s(rng);
      const double t2 = time_s(rng);
      const Eigen::Matrix2d product = Propagator(params, t1) * Propagator(params, t2);
      EXPECT_TRUE(product.isApprox(Propagator(params, t1 + t2), 1e-12));
    }
  }
}

TEST(StepToStep, IsImpactThenOneStepOfFlow) {
  for (const LipParams& params : Templates()) {
    const StepToStep map = StepToStepMap(params);
    const Eigen::Vector2d x(0.07, 0.31);
    const double u = 0.12;
    // p+ = p- - u, v+ = v-, then the LIP runs for T.
    const Eigen::Vector2d after_impact(x(0) - u, x(1));
    EXPECT_TRUE(
        Step(map, x, u).isApprox(Propagator(params, params.step_time_s) * after_impact, 1e-14));
  }
}

TEST(P1Orbit, TargetReturnsToItselfAfterOneNominalStep) {
  for (const LipParams& params : Templates()) {
    const StepToStep map = StepToStepMap(params);
    for (const double vd_x : {-0.3, 0.0, 0.1, 0.25, 0.6}) {
      const P1Target target = P1TargetFor(params, vd_x);
      const Eigen::Vector2d next = Step(map, target.x_star, target.u_star_m);
      EXPECT_LT((next - target.x_star).norm(), 1e-13) << "vd_x " << vd_x;
    }
  }
}

TEST(P1Orbit, MeanVelocityOverTheStepIsTheCommand) {
  for (const LipParams& params : Templates()) {
    for (const double vd_x : {-0.3, 0.1, 0.25, 0.6}) {
      const P1Target target = P1TargetFor(params, vd_x);
      const Eigen::Vector2d post_impact(target.x_star(0) - target.u_star_m, target.x_star(1));
      const Eigen::Vector3d end = IntegrateRk4(params, post_impact, params.step_time_s, 20000);
      EXPECT_NEAR(end(2) / params.step_time_s, vd_x, 1e-9);
      EXPECT_LT((end.head<2>() - target.x_star).norm(), 1e-9);  // the orbit closes numerically
    }
  }
}

TEST(P1Orbit, TargetsLieOnTheOrbitalLines) {
  for (const LipParams& params : Templates()) {
    const double sigma1 = Sigma1(params);
    for (const double vd_x : {-0.3, 0.1, 0.6}) {
      const P1Target target = P1TargetFor(params, vd_x);
      EXPECT_NEAR(target.x_star(1), sigma1 * target.x_star(0), 1e-14);  // pre-impact: +sigma1
      const double p_post = target.x_star(0) - target.u_star_m;
      EXPECT_NEAR(target.x_star(1), -sigma1 * p_post, 1e-14);  // post-impact: -sigma1
    }
  }
}

TEST(P2Orbit, TargetsReturnToThemselvesAfterTwoSteps) {
  for (const LipParams& params : Templates()) {
    const StepToStep map = StepToStepMap(params);
    for (const double vd_y : {-0.2, 0.0, 0.1, 0.3}) {
      for (const double width : {0.1, 0.22, 0.3}) {
        const P2Targets p2 = P2TargetsFor(params, vd_y, width);
        // Right stance: the left foot lands, then the right foot.
        const Eigen::Vector2d after_left = Step(map, p2.y_star_left, p2.u_left_m);
        EXPECT_LT((after_left - p2.y_star_right).norm(), 1e-13);
        const Eigen::Vector2d after_right = Step(map, after_left, p2.u_right_m);
        EXPECT_LT((after_right - p2.y_star_left).norm(), 1e-13);
      }
    }
  }
}

TEST(P2Orbit, MeanVelocityOverTwoStepsIsTheCommand) {
  for (const LipParams& params : Templates()) {
    for (const double vd_y : {-0.2, 0.1, 0.3}) {
      const P2Targets p2 = P2TargetsFor(params, vd_y, 0.22);
      const Eigen::Vector2d post_left(p2.y_star_left(0) - p2.u_left_m, p2.y_star_left(1));
      const Eigen::Vector3d first = IntegrateRk4(params, post_left, params.step_time_s, 20000);
      const Eigen::Vector2d post_right(first(0) - p2.u_right_m, first(1));
      const Eigen::Vector3d second = IntegrateRk4(params, post_right, params.step_time_s, 20000);
      EXPECT_NEAR((first(2) + second(2)) / (2.0 * params.step_time_s), vd_y, 1e-9);
      EXPECT_NEAR(p2.u_left_m + p2.u_right_m, 2.0 * vd_y * params.step_time_s, 1e-15);
    }
  }
}

TEST(P2Orbit, TargetsLieOnTheOrbitalLines) {
  for (const LipParams& params : Templates()) {
    const double sigma2 = Sigma2(params);
    for (const double vd_y : {-0.2, 0.1, 0.3}) {
      const double d2 = D2(params, vd_y);
      const P2Targets p2 = P2TargetsFor(params, vd_y, 0.22);
      for (const auto& [target, u] :
           {std::pair{p2.y_star_left, p2.u_left_m}, std::pair{p2.y_star_right, p2.u_right_m}}) {
        EXPECT_NEAR(target(1), sigma2 * target(0) + d2, 1e-14);         // pre-impact line
        EXPECT_NEAR(target(1), -sigma2 * (target(0) - u) + d2, 1e-14);  // post-impact line
        EXPECT_TRUE(P2PreImpactTarget(params, vd_y, u).isApprox(target, 1e-15));
      }
    }
  }
}

TEST(P2Targets, StanceSideSelectsTheStepOfTheOtherFoot) {
  const P2Targets p2 = P2TargetsFor(LipParams{0.95, 0.3}, 0.0, 0.22);
  EXPECT_GT(p2.u_left_m, 0.0);  // the left foot lands to the left of the right stance foot
  EXPECT_LT(p2.u_right_m, 0.0);
  EXPECT_EQ(p2.WidthForStance(Side::kRight), p2.u_left_m);
  EXPECT_EQ(p2.WidthForStance(Side::kLeft), p2.u_right_m);
  EXPECT_EQ(p2.TargetForStance(Side::kRight), p2.y_star_left);
  EXPECT_EQ(p2.TargetForStance(Side::kLeft), p2.y_star_right);
}

TEST(Deadbeat, ClosedLoopIsNilpotent) {
  for (const LipParams& params : Templates()) {
    const StepToStep map = StepToStepMap(params);
    const Eigen::Matrix2d closed_loop = ClosedLoop(map, DeadbeatGain(params));
    const double scale = map.A.squaredNorm();
    EXPECT_LT((closed_loop * closed_loop).norm(), 1e-13 * scale);
    EXPECT_GT(closed_loop.norm(), 1e-3);  // nilpotent, not zero: it takes two steps
    EXPECT_LT(SpectralRadius(closed_loop), 1e-6);
  }
}

TEST(Deadbeat, IsThePolePlacementAtTheOrigin) {
  for (const LipParams& params : Templates()) {
    const StepToStep map = StepToStepMap(params);
    EXPECT_TRUE(GainForPoles(map, 0.0, 0.0).isApprox(DeadbeatGain(params), 1e-12));
  }
}

TEST(Deadbeat, AnyErrorVanishesInTwoSteps) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 0.1);
  for (const LipParams& params : Templates()) {
    const StepToStep map = StepToStepMap(params);
    const Eigen::Matrix2d closed_loop = ClosedLoop(map, DeadbeatGain(params));
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Vector2d e0(normal(rng), normal(rng));
      EXPECT_LT((closed_loop * (closed_loop * e0)).norm(), 1e-13);
    }
  }
}

TEST(GainForPoles, PlacesTheEigenvalues) {
  const StepToStep map = StepToStepMap(LipParams{0.95, 0.3});
  for (const auto& [a, b] : {std::pair{0.5, -0.3}, std::pair{0.9, 0.9}, std::pair{1.3, 0.1}}) {
    const Eigen::Matrix2d closed_loop = ClosedLoop(map, GainForPoles(map, a, b));
    const Eigen::Vector2cd eigenvalues = closed_loop.eigenvalues();
    EXPECT_NEAR(eigenvalues.real().sum(), a + b, 1e-9);
    EXPECT_NEAR(eigenvalues.prod().real(), a * b, 1e-9);
    EXPECT_NEAR(SpectralRadius(closed_loop), std::max(std::abs(a), std::abs(b)), 1e-6);
  }
}

TEST(Schur, AcceptsStableAndRejectsUnstableGains) {
  const LipParams params{0.95, 0.3};
  const StepToStep map = StepToStepMap(params);
  EXPECT_TRUE(IsSchurStable(map, DeadbeatGain(params)));
  EXPECT_TRUE(IsSchurStable(map, GainForPoles(map, 0.5, -0.3)));
  EXPECT_TRUE(IsSchurStable(map, GainForPoles(map, 0.95, 0.9)));
  EXPECT_FALSE(IsSchurStable(map, Eigen::RowVector2d::Zero()));    // the open pendulum falls
  EXPECT_FALSE(IsSchurStable(map, Eigen::RowVector2d(1.0, 0.0)));  // position-only feedback
  EXPECT_FALSE(IsSchurStable(map, GainForPoles(map, 1.1, 0.2)));
  EXPECT_FALSE(IsSchurStable(map, GainForPoles(map, -1.0, 0.0)));  // on the circle is not inside
  EXPECT_FALSE(IsSchurStable(map, Eigen::RowVector2d(std::nan(""), 0.0)));
}

TEST(Schur, HandlesComplexEigenvalues) {
  for (const double radius : {0.5, 0.99, 1.01}) {
    Eigen::Matrix2d rotation;
    rotation << std::cos(1.0), -std::sin(1.0), std::sin(1.0), std::cos(1.0);
    const Eigen::Matrix2d m = radius * rotation;
    EXPECT_NEAR(SpectralRadius(m), radius, 1e-12);
    EXPECT_EQ(IsSchurStable(m), radius < 1.0);
  }
}

TEST(PersistentError, IsThePapersFormulaForTheDeadbeatGain) {
  for (const LipParams& params : Templates()) {
    const StepToStep map = StepToStepMap(params);
    const Eigen::RowVector2d K = DeadbeatGain(params);
    const Eigen::Vector2d xi(0.01, 0.03);
    const Eigen::Vector2d paper = (Eigen::Matrix2d::Identity() + ClosedLoop(map, K)) * xi;
    EXPECT_LT((PersistentError(map, K, xi) - paper).norm(), 1e-14);
  }
}

TEST(PersistentError, IsWhereTheErrorRecursionSettlesForAnyStableGain) {
  const StepToStep map = StepToStepMap(LipParams{0.95, 0.3});
  const Eigen::Vector2d xi(-0.02, 0.05);
  for (const Eigen::RowVector2d& K :
       {GainForPoles(map, 0.0, 0.0), GainForPoles(map, 0.5, -0.3), GainForPoles(map, 0.7, 0.6)}) {
    const Eigen::Matrix2d closed_loop = ClosedLoop(map, K);
    Eigen::Vector2d e = Eigen::Vector2d::Zero();
    for (int k = 0; k < 400; ++k) e = closed_loop * e + xi;
    EXPECT_LT((e - PersistentError(map, K, xi)).norm(), 1e-12);
  }
}

TEST(PersistentError, RefusesAnUnstableLoop) {
  const StepToStep map = StepToStepMap(LipParams{0.95, 0.3});
  EXPECT_THROW(PersistentError(map, Eigen::RowVector2d::Zero(), Eigen::Vector2d(0.01, 0.0)),
               std::domain_error);
  EXPECT_THROW(SteadyStateSensitivity(map, Eigen::RowVector2d::Zero()), std::domain_error);
}

TEST(SteadyStateSensitivity, IsTheShiftOfTheFixedPointPerUnitCorrection) {
  const StepToStep map = StepToStepMap(LipParams{0.95, 0.3});
  const Eigen::RowVector2d K = GainForPoles(map, 0.4, 0.2);
  const Eigen::Vector2d xi(0.01, 0.03);
  const double phi = 0.02;
  const Eigen::Vector2d shifted = PersistentError(map, K, xi + map.B * phi);
  EXPECT_LT((shifted - PersistentError(map, K, xi) - SteadyStateSensitivity(map, K) * phi).norm(),
            1e-14);
}

TEST(BestConstantCorrection, NoConstantCorrectionDoesBetter) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> offset(-0.05, 0.05);
  for (const LipParams& params : Templates()) {
    const StepToStep map = StepToStepMap(params);
    const Eigen::RowVector2d K = DeadbeatGain(params);
    for (const Eigen::Vector2d& xi : {Eigen::Vector2d(0.01, 0.03), Eigen::Vector2d(0.03, 0.0)}) {
      const ConstantCorrectionFloor floor = BestConstantCorrection(map, K, xi);
      EXPECT_LE(floor.error_norm, PersistentError(map, K, xi).norm() + 1e-15);
      EXPECT_LT((PersistentError(map, K, xi + map.B * floor.phi_m) - floor.error).norm(), 1e-15);
      for (int trial = 0; trial < 50; ++trial) {
        const double phi = floor.phi_m + offset(rng);
        EXPECT_GE(PersistentError(map, K, xi + map.B * phi).norm(), floor.error_norm - 1e-15);
      }
    }
  }
}

TEST(BestConstantCorrection, CancelsAMismatchInTheSpanOfB) {
  const StepToStep map = StepToStepMap(LipParams{0.95, 0.3});
  const Eigen::RowVector2d K = DeadbeatGain(LipParams{0.95, 0.3});
  const ConstantCorrectionFloor floor = BestConstantCorrection(map, K, map.B * 0.02);
  EXPECT_NEAR(floor.phi_m, -0.02, 1e-15);
  EXPECT_LT(floor.error_norm, 1e-15);
}

}  // namespace
}  // namespace lipwalk::lip
