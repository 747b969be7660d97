// The step-to-step LQR checked by its properties: the DARE holds, the gain stabilizes, the closed
// loop's cost is the value e0' P e0 and no other stabilizing gain does better, the known limits of
// the weights (expensive control mirrors the unstable pole, cheap velocity control is deadbeat),
// and the configuration that selects a gain per plane.

#include "lip/step_gains.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/error.h"
#include "lip/hlip.h"
#include "lip/lip_model.h"

namespace lipwalk::lip {
namespace {

std::vector<LipParams> Templates() {
  return {{0.95, 0.3}, {0.95, 0.4}, {0.5, 0.25}, {1.2, 0.6}, {0.8, 0.35, 9.81}};
}

// Step-to-step maps of the LIP and of H-LIPs with a double support.
std::vector<StepToStep> Maps() {
  std::vector<StepToStep> maps;
  for (const LipParams& params : Templates()) {
    maps.push_back(StepToStepMap(params));
    maps.push_back(HlipStepToStepMap(HlipParams{params, 0.1}));
  }
  return maps;
}

struct Weights {
  Eigen::Matrix2d Q;
  double R;
};

std::vector<Weights> WeightSets() {
  Eigen::Matrix2d coupled;
  coupled << 2.0, 0.5, 0.5, 1.0;
  return {{Eigen::Matrix2d::Identity(), 1.0},
          {Eigen::Vector2d(100.0, 1.0).asDiagonal(), 0.1},
          {Eigen::Vector2d(1.0, 0.0).asDiagonal(), 1.0},   // position only (semidefinite)
          {Eigen::Vector2d(0.0, 1.0).asDiagonal(), 10.0},  // velocity only
          {coupled, 0.01},
          {Eigen::Matrix2d::Identity(), 1e4}};
}

Eigen::Matrix2d Residual(const StepToStep& map, const Eigen::Matrix2d& Q, double R,
                         const Eigen::Matrix2d& P) {
  const Eigen::Matrix2d& A = map.A;
  const Eigen::Vector2d& B = map.B;
  const double inverse = 1.0 / (R + B.dot(P * B));
  return A.transpose() * P * A - A.transpose() * P * B * inverse * B.transpose() * P * A + Q - P;
}

// sum_k e_k' Q e_k + R (K e_k)^2 along e_{k+1} = (A + B K) e_k, until the terms vanish.
double SimulatedCost(const StepToStep& map, const Eigen::Matrix2d& Q, double R,
                     const Eigen::RowVector2d& K, Eigen::Vector2d e) {
  const Eigen::Matrix2d closed_loop = ClosedLoop(map, K);
  double cost = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double du = K.dot(e);
    cost += e.dot(Q * e) + R * du * du;
    e = closed_loop * e;
  }
  return cost;
}

double MinEigenvalue(const Eigen::Matrix2d& symmetric) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(symmetric).eigenvalues()(0);
}

TEST(Lqr, SolvesTheRiccatiEquation) {
  for (const StepToStep& map : Maps()) {
    for (const auto& [Q, R] : WeightSets()) {
      const LqrSolution lqr = SolveStepLqr(map, Q, R);
      EXPECT_LT(Residual(map, Q, R, lqr.P).norm(), 1e-10 * (1.0 + lqr.P.norm())) << "R " << R;
      EXPECT_EQ(lqr.P, lqr.P.transpose());
      EXPECT_GT(MinEigenvalue(lqr.P),
                0.0);  // the unstable mode always costs something
      EXPECT_GE(MinEigenvalue(lqr.P - Q),
                -1e-12 * lqr.P.norm());  // at least the first term
      EXPECT_LT(lqr.iterations, 20);     // quadratic convergence
      // K is the minimizer of the one-step Bellman equation.
      EXPECT_TRUE(lqr.K.isApprox(
          -(map.B.transpose() * lqr.P * map.A) / (R + map.B.dot(lqr.P * map.B)), 1e-14));
    }
  }
}

// Over the corners of the validated template ranges, H-LIP included: from a 5 cm step of a 3 m
// pendulum to a 2 s step of a 10 cm one (|A| ~ 1e9, where [B, A B] is numerically singular).
TEST(Lqr, SolvesAcrossTheTemplateRanges) {
  for (const double z0 : {kMinZ0_m, 0.95, kMaxZ0_m}) {
    for (const double t : {kMinStepTime_s, 0.4, kMaxStepTime_s}) {
      for (const double td : {0.0, kMaxDspTime_s}) {
        const StepToStep map = HlipStepToStepMap(HlipParams{{z0, t}, td});
        for (const auto& [Q, R] : WeightSets()) {
          const LqrSolution lqr = SolveStepLqr(map, Q, R);
          EXPECT_TRUE(IsSchurStable(map, lqr.K)) << z0 << " " << t << " " << td << " R " << R;
          EXPECT_LT(Residual(map, Q, R, lqr.P).norm(),
                    1e-10 * (Q.norm() + map.A.squaredNorm() * lqr.P.norm()));
        }
      }
    }
  }
}

TEST(Lqr, ClosedLoopIsSchurStable) {
  for (const StepToStep& map : Maps()) {
    EXPECT_GT(SpectralRadius(map.A), 1.0);  // the pendulum alone falls
    for (const auto& [Q, R] : WeightSets()) {
      EXPECT_TRUE(IsSchurStable(map, LqrGain(map, Q, R))) << "R " << R;
    }
  }
}

TEST(Lqr, SimulatedCostIsTheValue) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 0.05);
  for (const StepToStep& map : Maps()) {
    for (const auto& [Q, R] : WeightSets()) {
      const LqrSolution lqr = SolveStepLqr(map, Q, R);
      for (int trial = 0; trial < 5; ++trial) {
        const Eigen::Vector2d e0(normal(rng), normal(rng));
        const double value = e0.dot(lqr.P * e0);
        EXPECT_NEAR(SimulatedCost(map, Q, R, lqr.K, e0), value, 1e-10 * value);
      }
    }
  }
}

TEST(Lqr, NoStabilizingGainCostsLess) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> normal(0.0, 0.05);
  std::uniform_real_distribution<double> pole(-0.9, 0.9);
  for (const LipParams& params : Templates()) {
    const StepToStep map = StepToStepMap(params);
    for (const auto& [Q, R] : WeightSets()) {
      const LqrSolution lqr = SolveStepLqr(map, Q, R);
      std::vector<Eigen::RowVector2d> rivals = {DeadbeatGain(params), lqr.K * 0.9, lqr.K * 1.1};
      for (int i = 0; i < 5; ++i) rivals.push_back(GainForPoles(map, pole(rng), pole(rng)));
      double deadbeat_excess = 0.0;
      for (int trial = 0; trial < 10; ++trial) {
        const Eigen::Vector2d e0(normal(rng), normal(rng));
        const double optimum = SimulatedCost(map, Q, R, lqr.K, e0);
        for (const Eigen::RowVector2d& K : rivals) {
          if (!IsSchurStable(map, K)) continue;  // an unstable rival's cost is infinite
          EXPECT_GE(SimulatedCost(map, Q, R, K, e0), optimum * (1.0 - 1e-12));
        }
        deadbeat_excess += SimulatedCost(map, Q, R, rivals[0], e0) - optimum;
      }
      // Deadbeat is the optimum of no weight set here except the cheap velocity-only limit.
      EXPECT_GT(deadbeat_excess, 0.0) << "R " << R;
    }
  }
}

TEST(Lqr, DependsOnlyOnTheRatioOfTheWeights) {
  const StepToStep map = StepToStepMap(LipParams{0.95, 0.3});
  const Eigen::Matrix2d Q = Eigen::Vector2d(3.0, 0.5).asDiagonal();
  const LqrSolution base = SolveStepLqr(map, Q, 0.2);
  for (const double scale : {1e-3, 7.0, 1e4}) {
    const LqrSolution scaled = SolveStepLqr(map, scale * Q, scale * 0.2);
    EXPECT_TRUE(scaled.K.isApprox(base.K, 1e-12));
    EXPECT_TRUE(scaled.P.isApprox(scale * base.P, 1e-12));
  }
}

TEST(Lqr, CostGrowsWithTheControlWeight) {
  const StepToStep map = StepToStepMap(LipParams{0.95, 0.4});
  const Eigen::Matrix2d Q = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d previous = SolveStepLqr(map, Q, 1e-4).P;
  for (const double R : {1e-2, 1.0, 1e2, 1e4}) {
    const Eigen::Matrix2d P = SolveStepLqr(map, Q, R).P;
    EXPECT_GT(MinEigenvalue(P - previous), 0.0) << "R " << R;
    previous = P;
  }
}

// R -> infinity: the least control that stabilizes mirrors the unstable eigenvalue mu of A into the
// unit disc, 1 / mu; A's other eigenvalue 1 / mu (det A = 1) stays. Both closed-loop poles tend to
// 1 / mu.
TEST(Lqr, ExpensiveControlMirrorsTheUnstablePole) {
  for (const StepToStep& map : Maps()) {
    const double mu = SpectralRadius(map.A);
    EXPECT_NEAR(map.A.determinant(), 1.0, 1e-12);
    const Eigen::Matrix2d closed_loop =
        ClosedLoop(map, LqrGain(map, Eigen::Matrix2d::Identity(), 1e8));
    EXPECT_NEAR(closed_loop.trace(), 2.0 / mu, 1e-6);
    EXPECT_NEAR(closed_loop.determinant(), 1.0 / (mu * mu), 1e-6);
  }
}

// R -> 0 with only the velocity weighed: the optimum zeroes the next pre-impact velocity, and then
// the state, which is the deadbeat law (on the LIP and on the H-LIP).
TEST(Lqr, CheapVelocityControlIsDeadbeat) {
  for (const LipParams& lip : Templates()) {
    for (const double td : {0.0, 0.1}) {
      const HlipParams params{lip, td};
      const Eigen::RowVector2d K =
          LqrGain(HlipStepToStepMap(params), Eigen::Vector2d(0.0, 1.0).asDiagonal(), 1e-10);
      EXPECT_LT((K - HlipDeadbeatGain(params)).norm(), 1e-6 * HlipDeadbeatGain(params).norm());
    }
  }
}

// R -> 0 with only the position weighed: the optimum puts the CoM over the foot at every impact,
// p_{k+1} = 0 whatever x_k (the first row of A + B K vanishes).
TEST(Lqr, CheapPositionControlZeroesTheNextPosition) {
  for (const StepToStep& map : Maps()) {
    const Eigen::Matrix2d closed_loop =
        ClosedLoop(map, LqrGain(map, Eigen::Vector2d(1.0, 0.0).asDiagonal(), 1e-10));
    EXPECT_LT(closed_loop.row(0).norm(), 1e-6 * map.A.norm());
    EXPECT_TRUE(IsSchurStable(closed_loop));
  }
}

TEST(Lqr, RejectsBadWeights) {
  const StepToStep map = StepToStepMap(LipParams{0.95, 0.3});
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double R : {0.0, -1.0, nan, inf}) {
    EXPECT_THROW(LqrGain(map, I, R), std::invalid_argument) << "R " << R;
  }
  Eigen::Matrix2d indefinite;
  indefinite << 1.0, 2.0, 2.0, 1.0;  // eigenvalues 3 and -1
  Eigen::Matrix2d asymmetric;
  asymmetric << 1.0, 0.5, 0.0, 1.0;
  Eigen::Matrix2d non_finite = I;
  non_finite(1, 1) = nan;
  for (const Eigen::Matrix2d& Q : {Eigen::Matrix2d(Eigen::Vector2d(-1.0, 1.0).asDiagonal()),
                                   indefinite, asymmetric, non_finite}) {
    EXPECT_THROW(LqrGain(map, Q, 1.0), std::invalid_argument) << Q;
  }
  Eigen::Matrix2d singular;  // rank one, semidefinite: accepted
  singular << 1.0, 1.0, 1.0, 1.0;
  EXPECT_TRUE(IsSchurStable(map, LqrGain(map, singular, 1.0)));
  try {
    LqrGain(map, I, -2.0);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("R = -2"), std::string::npos) << e.what();
  }
}

TEST(Lqr, RejectsAWeightThatIgnoresTheFall) {
  const StepToStep map = StepToStepMap(LipParams{0.95, 0.3});
  EXPECT_THROW(LqrGain(map, Eigen::Matrix2d::Zero(), 1.0), std::domain_error);
}

TEST(Lqr, RejectsAnUnstabilizableMap) {
  // The unstable mode (eigenvalue 2) is out of the foot's reach.
  const StepToStep blind{Eigen::Vector2d(2.0, 0.5).asDiagonal(), Eigen::Vector2d(0.0, 1.0)};
  EXPECT_THROW(LqrGain(blind, Eigen::Matrix2d::Identity(), 1.0), std::domain_error);
  const StepToStep no_input{StepToStepMap(LipParams{0.95, 0.3}).A, Eigen::Vector2d::Zero()};
  EXPECT_THROW(LqrGain(no_input, Eigen::Matrix2d::Identity(), 1.0), std::domain_error);
  StepToStep non_finite = StepToStepMap(LipParams{0.95, 0.3});
  non_finite.A(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(LqrGain(non_finite, Eigen::Matrix2d::Identity(), 1.0), std::invalid_argument);
}

TEST(Lqr, AcceptsAStabilizableButUncontrollableMap) {
  // Only the stable mode (eigenvalue 0.5) is out of reach: the gain moves the other one.
  const StepToStep map{Eigen::Vector2d(2.0, 0.5).asDiagonal(), Eigen::Vector2d(1.0, 0.0)};
  const Eigen::Matrix2d Q = Eigen::Matrix2d::Identity();
  const LqrSolution lqr = SolveStepLqr(map, Q, 1.0);
  EXPECT_TRUE(IsSchurStable(map, lqr.K));
  EXPECT_LT(Residual(map, Q, 1.0, lqr.P).norm(), 1e-10 * lqr.P.norm());
  EXPECT_EQ(lqr.K(1), 0.0);
}

TEST(StepGainConfig, DefaultsAreValidAndDeadbeat) {
  const StepGainConfig config;
  EXPECT_NO_THROW(config.Validate());
  EXPECT_EQ(config.kind, StepGainKind::kDeadbeat);
}

TEST(StepGainConfig, ValidateNamesTheFieldAndItsRange) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto expect_rejected = [](const StepGainConfig& config, const std::string& field,
                                  const std::string& range) {
    try {
      config.Validate();
      ADD_FAILURE() << field << ": no throw";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(field), std::string::npos) << message;
      EXPECT_NE(message.find(range), std::string::npos) << message;
    }
  };
  StepGainConfig config;
  config.kind = StepGainKind::kLqr;
  for (const double bad : {-1.0, 2e6, nan}) {
    StepGainConfig c = config;
    c.q_position = bad;
    expect_rejected(c, "q_position", "[0, 1e+06]");
    c = config;
    c.q_velocity = bad;
    expect_rejected(c, "q_velocity", "[0, 1e+06]");
  }
  for (const double bad : {0.0, -1.0, 1e-7, 2e6, nan}) {
    StepGainConfig c = config;
    c.r_placement = bad;
    expect_rejected(c, "r_placement", "[1e-06, 1e+06]");
  }
  StepGainConfig zero = config;
  zero.q_position = 0.0;
  zero.q_velocity = 0.0;
  expect_rejected(zero, "q_position and q_velocity", "(0, 1e6]");
  StepGainConfig unknown = config;
  unknown.kind = static_cast<StepGainKind>(7);
  expect_rejected(unknown, "kind", "deadbeat or lqr");
}

TEST(MakeGain, SelectsTheKind) {
  for (const LipParams& lip : Templates()) {
    StepGainConfig config;
    EXPECT_EQ(MakeGain(lip, config), DeadbeatGain(lip));
    const HlipParams hlip{lip, 0.12};
    EXPECT_EQ(MakeGain(hlip, config), HlipDeadbeatGain(hlip));
    config.kind = StepGainKind::kLqr;
    config.q_position = 4.0;
    config.q_velocity = 0.5;
    config.r_placement = 0.3;
    const Eigen::Matrix2d Q = Eigen::Vector2d(4.0, 0.5).asDiagonal();
    EXPECT_EQ(config.Q(), Q);
    EXPECT_EQ(MakeGain(lip, config), LqrGain(StepToStepMap(lip), Q, 0.3));
    EXPECT_EQ(MakeGain(hlip, config), LqrGain(HlipStepToStepMap(hlip), Q, 0.3));
    EXPECT_TRUE(IsSchurStable(HlipStepToStepMap(hlip), MakeGain(hlip, config)));
  }
}

TEST(MakeGain, ValidatesItsInputs) {
  StepGainConfig config;
  config.r_placement = -1.0;  // checked even for the deadbeat kind: a typo is caught early
  EXPECT_THROW(MakeGain(LipParams{0.95, 0.3}, config), InputError);
  EXPECT_THROW(MakeGain(HlipParams{{0.95, 0.3}, -0.1}, StepGainConfig{}), InputError);
}

}  // namespace
}  // namespace lipwalk::lip
