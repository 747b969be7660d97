// The footstep laws: the nominal placements at the targets, the error feedback, two-step deadbeat
// convergence on the exact template, the pre-impact prediction, and no allocation in the tick.

#include "lip/footstep_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "../common/heap_counter.h"
#include "lip/lip_model.h"
#include "lip/template_plant.h"

namespace lipwalk::lip {
namespace {

const LipParams kRobot{0.95, 0.3};

TEST(PredictPreImpact, PropagatesToTheEndOfTheStep) {
  const Eigen::Vector2d x0(-0.05, 0.3);
  const Eigen::Vector2d end = Propagator(kRobot, kRobot.step_time_s) * x0;
  for (const double t_s : {0.0, 0.1, 0.2999, 0.3}) {
    const Eigen::Vector2d x_now = Propagator(kRobot, t_s) * x0;
    EXPECT_LT((PredictPreImpact(kRobot, x_now, t_s) - end).norm(), 1e-13) << t_s;
  }
}

TEST(PredictPreImpact, ALateStepPredictsTheCurrentState) {
  const Eigen::Vector2d x_now(0.04, 0.2);
  EXPECT_EQ(PredictPreImpact(kRobot, x_now, kRobot.step_time_s + 0.05), x_now);
}

TEST(SagittalLaw, NominalPlacementAtTheTargetAndFeedbackOffIt) {
  const SagittalFootstepLaw law = SagittalFootstepLaw::Make(kRobot, 0.2);
  const P1Target target = P1TargetFor(kRobot, 0.2);
  EXPECT_EQ(law.Placement(target.x_star), target.u_star_m);
  EXPECT_DOUBLE_EQ(law.Placement(target.x_star, 0.01), target.u_star_m + 0.01);
  const Eigen::Vector2d error(0.02, -0.05);
  EXPECT_NEAR(law.Placement(target.x_star + error) - target.u_star_m,
              DeadbeatGain(kRobot).dot(error), 1e-15);
  // A CoM ahead of the target or faster than it makes the robot step further.
  EXPECT_GT(law.Placement(target.x_star + Eigen::Vector2d(0.01, 0.0)), target.u_star_m);
  EXPECT_GT(law.Placement(target.x_star + Eigen::Vector2d(0.0, 0.01)), target.u_star_m);
}

TEST(FrontalLaw, AlternatesTargetsAndWidthsWithTheStance) {
  const FrontalFootstepLaw law = FrontalFootstepLaw::Make(kRobot, 0.1, 0.22);
  const P2Targets p2 = P2TargetsFor(kRobot, 0.1, 0.22);
  EXPECT_EQ(law.Placement(p2.y_star_left, Side::kRight), p2.u_left_m);
  EXPECT_EQ(law.Placement(p2.y_star_right, Side::kLeft), p2.u_right_m);
  EXPECT_EQ(law.Target(Side::kRight), p2.y_star_left);
  const Eigen::Vector2d error(-0.01, 0.04);
  EXPECT_NEAR(law.Placement(p2.y_star_right + error, Side::kLeft) - p2.u_right_m,
              DeadbeatGain(kRobot).dot(error), 1e-15);
}

TEST(FootstepLaws, AnyInitialErrorVanishesInTwoStepsOnTheExactPlant) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 0.05);
  for (const LipParams& params : {kRobot, LipParams{0.95, 0.4}, LipParams{0.6, 0.25}}) {
    const SagittalFootstepLaw sagittal = SagittalFootstepLaw::Make(params, 0.25);
    const FrontalFootstepLaw frontal = FrontalFootstepLaw::Make(params, -0.1, 0.2);
    TemplatePlant plant(TemplatePlantConfig{params});
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::Vector2d x = sagittal.x_star + Eigen::Vector2d(normal(rng), normal(rng));
      Side stance = trial % 2 == 0 ? Side::kLeft : Side::kRight;
      Eigen::Vector2d y = frontal.Target(stance) + Eigen::Vector2d(normal(rng), normal(rng));
      for (int step = 0; step < 2; ++step) {
        x = plant.Step(Plane::kSagittal, x, sagittal.Placement(x), nullptr);
        y = plant.Step(Plane::kFrontal, y, frontal.Placement(y, stance), nullptr);
        stance = Other(stance);
      }
      EXPECT_LT(sagittal.Error(x).norm(), 1e-12);
      EXPECT_LT(frontal.Error(y, stance).norm(), 1e-12);
    }
  }
}

TEST(FootstepLaws, AnotherStableGainConvergesToo) {
  const StepToStep map = StepToStepMap(kRobot);
  const Eigen::RowVector2d K = GainForPoles(map, 0.5, 0.2);
  ASSERT_TRUE(IsSchurStable(map, K));
  const SagittalFootstepLaw law = SagittalFootstepLaw::Make(kRobot, 0.1, K);
  TemplatePlant plant(TemplatePlantConfig{kRobot});
  Eigen::Vector2d x = law.x_star + Eigen::Vector2d(0.05, -0.1);
  for (int step = 0; step < 80; ++step)
    x = plant.Step(Plane::kSagittal, x, law.Placement(x), nullptr);
  EXPECT_LT(law.Error(x).norm(), 1e-12);
}

TEST(HeapCounter, SeesAnAllocation) {
  if (!test_support::HeapCounter::Available())
    GTEST_SKIP() << "allocation counting off under sanitizers";
  test_support::HeapCounter::Start();
  const std::vector<double> buffer(100, 1.0);
  const Eigen::VectorXd dynamic = Eigen::VectorXd::Ones(100);
  EXPECT_GE(test_support::HeapCounter::Stop(), 2);
  EXPECT_EQ(buffer.size() + dynamic.size(), 200u);
}

TEST(FootstepLaws, TheTickDoesNotAllocate) {
  if (!test_support::HeapCounter::Available())
    GTEST_SKIP() << "allocation counting off under sanitizers";
  const SagittalFootstepLaw sagittal = SagittalFootstepLaw::Make(kRobot, 0.2);
  const FrontalFootstepLaw frontal = FrontalFootstepLaw::Make(kRobot, 0.0, 0.22);
  double sink = 0.0;
  test_support::HeapCounter::Start();
  for (int tick = 0; tick < 300; ++tick) {
    const double t_s = tick * 1e-3;
    const Eigen::Vector2d x = PredictPreImpact(kRobot, Eigen::Vector2d(0.01, 0.2), t_s);
    const Eigen::Vector2d y = PredictPreImpact(kRobot, Eigen::Vector2d(-0.1, 0.3), t_s);
    sink += sagittal.Placement(x, 0.001) + frontal.Placement(y, Side::kLeft, -0.002);
  }
  EXPECT_EQ(test_support::HeapCounter::Stop(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace lipwalk::lip
