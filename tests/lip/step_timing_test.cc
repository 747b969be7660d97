// Step-timing adaptation (lip/step_timing.h): the nominal end when it needs no clamp, else the
// feasible end nearest it (checked against a dense scan), else the least clamp; and on the exact
// LIP template, a walker that retimes its steps recovers larger pushes than one that cannot.

#include "lip/step_timing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace lipwalk::lip {
namespace {

const LipParams kParams{0.95, 0.3};
const StepBounds kBounds{0.6, 0.5};

struct Laws {
  SagittalFootstepLaw sagittal;
  FrontalFootstepLaw frontal;
};

Laws LawsFor(double vx_mps) {
  return {SagittalFootstepLaw::Make(kParams, vx_mps), FrontalFootstepLaw::Make(kParams, 0.0, 0.22)};
}

// Mid-step on the P1 / P2 orbits of `vx_mps` (left stance), then `push_dv_mps` added to v_x.
StepTimingProblem PushedMidStep(double vx_mps, double push_dv_mps) {
  const Laws laws = LawsFor(vx_mps);
  StepTimingProblem problem;
  problem.time_in_step_s = 0.15;
  const Eigen::Matrix2d back = Propagator(kParams, -0.15);
  problem.x_now = back * laws.sagittal.x_star + Eigen::Vector2d(0.0, push_dv_mps);
  problem.y_now = back * laws.frontal.Target(Side::kLeft);
  problem.stance = Side::kLeft;
  problem.nominal_end_s = 0.3;
  problem.earliest_end_s = 0.2;
  problem.latest_end_s = 0.4;
  return problem;
}

double Violation(const Laws& laws, const StepTimingProblem& problem, double end_s) {
  return PlacementViolation_m(kParams, laws.sagittal, laws.frontal, kBounds, problem, end_s);
}

TEST(StepTimingTest, TheNominalEndIsKeptWhenItNeedsNoClamp) {
  const Laws laws = LawsFor(0.5);
  const StepTimingProblem problem = PushedMidStep(0.5, 0.2);
  ASSERT_EQ(Violation(laws, problem, 0.3), 0.0);
  const StepTimingChoice choice =
      ChooseStepEnd(kParams, laws.sagittal, laws.frontal, kBounds, problem);
  EXPECT_EQ(choice.end_s, 0.3);
  EXPECT_EQ(choice.violation_m, 0.0);
}

TEST(StepTimingTest, APushForwardEndsTheStepAtTheNearestFeasibleEnd) {
  for (const double push_dv_mps : {0.75, 0.85, 0.92}) {
    SCOPED_TRACE(push_dv_mps);
    const Laws laws = LawsFor(0.5);
    const StepTimingProblem problem = PushedMidStep(0.5, push_dv_mps);
    ASSERT_GT(Violation(laws, problem, 0.3), 0.0);  // the fixed-time step would be clamped
    const StepTimingChoice choice =
        ChooseStepEnd(kParams, laws.sagittal, laws.frontal, kBounds, problem);
    EXPECT_EQ(choice.violation_m, 0.0);
    EXPECT_LT(choice.end_s, 0.3);  // earlier: less time for the pendulum to run away
    // The oracle: a dense scan of the window for the feasible end nearest the nominal one.
    double nearest = NAN;
    for (int i = 0; i <= 200000; ++i) {
      const double end_s = 0.2 + 0.2 * i / 200000.0;
      if (Violation(laws, problem, end_s) == 0.0 &&
          !(std::abs(end_s - 0.3) >= std::abs(nearest - 0.3))) {
        nearest = end_s;
      }
    }
    ASSERT_TRUE(std::isfinite(nearest));
    EXPECT_NEAR(choice.end_s, nearest, 2e-6);
  }
}

TEST(StepTimingTest, AStepThatWouldCrossIsNotRetimed) {
  const Laws laws = LawsFor(0.5);
  StepTimingProblem problem = PushedMidStep(0.5, 0.0);
  problem.y_now.y() += 0.5;  // pushed toward the stance foot's side: the law asks for a crossing
  const double lateral_sign = -1.0;  // the right foot lands on a left stance
  const Eigen::Vector2d y_pre = Propagator(kParams, 0.15) * problem.y_now;
  ASSERT_LT(lateral_sign * laws.frontal.Placement(y_pre, Side::kLeft), 0.0);
  EXPECT_EQ(Violation(laws, problem, 0.3), 0.0);
  EXPECT_EQ(ChooseStepEnd(kParams, laws.sagittal, laws.frontal, kBounds, problem).end_s, 0.3);
}

TEST(StepTimingTest, WithNoFeasibleEndTheLeastClampIsChosen) {
  const Laws laws = LawsFor(0.5);
  const StepTimingProblem problem = PushedMidStep(0.5, 4.0);
  const StepTimingChoice choice =
      ChooseStepEnd(kParams, laws.sagittal, laws.frontal, kBounds, problem);
  ASSERT_GT(choice.violation_m, 0.0);
  double least = INFINITY;
  for (int i = 0; i <= 2000; ++i) least = std::min(least, Violation(laws, problem, 0.2 + 1e-4 * i));
  EXPECT_LE(choice.violation_m, least + 1e-3);
  EXPECT_LT(choice.violation_m, Violation(laws, problem, 0.3));
  EXPECT_EQ(choice.violation_m, Violation(laws, problem, choice.end_s));
}

TEST(StepTimingTest, AnEmptyWindowKeepsTheNominalEnd) {
  const Laws laws = LawsFor(0.5);
  StepTimingProblem problem = PushedMidStep(0.5, 1.5);
  problem.time_in_step_s = 0.45;  // past the latest end
  const StepTimingChoice choice =
      ChooseStepEnd(kParams, laws.sagittal, laws.frontal, kBounds, problem);
  EXPECT_EQ(choice.end_s, 0.3);
}

// Walks the exact two-plane template at 0.5 m/s with 1 ms ticks (the placement replanned every
// tick, clamped to the bounds, the step ending at its planned end), pushes v_x by `push_dv_mps` in
// the middle of step 10, and says whether the walker is back on its orbits 15 steps later.
bool Recovers(double push_dv_mps, bool adapt) {
  const Laws laws = LawsFor(0.5);
  Eigen::Vector2d x = Propagator(kParams, -0.3) * laws.sagittal.x_star;
  Eigen::Vector2d y = Propagator(kParams, -0.3) * laws.frontal.Target(Side::kLeft);
  Side stance = Side::kLeft;
  const Eigen::Matrix2d tick = Propagator(kParams, 0.001);
  for (int step = 0; step < 25; ++step) {
    double t_s = 0.0;
    double end_s = 0.3;
    while (t_s < end_s - 1e-9) {
      if (step == 10 && std::abs(t_s - 0.15) < 5e-4) x.y() += push_dv_mps;
      if (adapt) {
        StepTimingProblem problem;
        problem.x_now = x;
        problem.y_now = y;
        problem.stance = stance;
        problem.time_in_step_s = t_s;
        problem.nominal_end_s = 0.3;
        problem.earliest_end_s = std::max(0.2, std::min(t_s + 0.05, end_s));
        problem.latest_end_s = 0.4;
        end_s = ChooseStepEnd(kParams, laws.sagittal, laws.frontal, kBounds, problem).end_s;
      }
      x = tick * x;
      y = tick * y;
      t_s += 0.001;
    }
    const double lateral_sign = stance == Side::kRight ? 1.0 : -1.0;
    const double u_x =
        std::clamp(laws.sagittal.Placement(x), -kBounds.max_length_m, kBounds.max_length_m);
    const double u_y = lateral_sign * std::clamp(lateral_sign * laws.frontal.Placement(y, stance),
                                                 0.08, kBounds.max_width_m);
    if (step == 24) {
      return (x - laws.sagittal.x_star).norm() < 0.02 &&
             (y - laws.frontal.Target(stance)).norm() < 0.02;
    }
    x.x() -= u_x;
    y.x() -= u_y;
    stance = Other(stance);
    if (!x.allFinite() || std::abs(x.x()) > 2.0) return false;
  }
  return false;
}

TEST(StepTimingTest, RetimingRecoversLargerPushesOnTheTemplate) {
  // Every push the fixed-time walker survives, the retiming one survives; and more.
  double fixed_largest = 0.0;
  double adapted_largest = 0.0;
  for (double dv = 0.0; dv <= 3.0; dv += 0.05) {
    const bool fixed = Recovers(dv, false);
    const bool adapted = Recovers(dv, true);
    if (fixed) EXPECT_TRUE(adapted) << dv;
    if (fixed) fixed_largest = dv;
    if (adapted) adapted_largest = dv;
  }
  ASSERT_GT(fixed_largest, 0.3);  // the walker itself is sound
  EXPECT_GT(adapted_largest, fixed_largest + 0.1);
  std::printf("largest push recovered (dv, m/s): fixed time %.2f, retimed %.2f\n", fixed_largest,
              adapted_largest);
}

}  // namespace
}  // namespace lipwalk::lip
