// The footstep stage on the LIP step-to-step plant (exact model, seeded regulators): deadbeat
// placement reaches the P2 orbit, and with a width mismatch the frontal regulator learns with
// the right sign (it was wrong once: phi ran to its bound) and cuts the persistent error.

#include "control/footstep_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

#include "lip/footstep_controller.h"

namespace lipwalk::control {
namespace {

using robot::Side;

// The clock at `phase` of a nominal 0.3 s step (the default T).
StepClock AtPhase(double phase) {
  const double step_time_s = GaitSettings{}.step_time_s;
  return StepClock{phase * step_time_s, step_time_s, step_time_s};
}

struct ClosedLoopResult {
  double mean_error_y = 0.0;  // mean ||e_y|| over the last steps
  double max_abs_phi_y_m = 0.0;
  int clamps = 0;
};

// Each step: plan from the predicted pre-impact state, land the foot `narrower_m` closer to the
// stance foot than planned (a symmetric mismatch, like a leg that under-reaches sideways), learn
// at touchdown. The plant is the LIP itself, so without mismatch the error vanishes.
ClosedLoopResult RunFrontal(bool adapt, double narrower_m, int steps) {
  WalkingSettings settings;
  settings.footstep.frontal.adapt = adapt;
  settings.footstep.sagittal.adapt = false;
  std::mt19937_64 rng(7);
  FootstepPlanner planner(settings, rng);
  const lip::LipParams params{settings.gait.com_height_m, settings.gait.step_time_s};
  LipPlaneStates lip;
  lip.y = Eigen::Vector2d(-0.11, 0.0);  // left stance, the CoM half a width to its right
  Side stance = Side::kLeft;
  ClosedLoopResult result;
  int counted = 0;
  for (int step = 0; step < steps; ++step) {
    lip.y_pre = lip::PredictPreImpact(params, lip.y, 0.0);
    lip.x_pre = lip::PredictPreImpact(params, lip.x, 0.0);
    planner.Plan(lip, stance, WalkCommand{}, AtPhase(0.0));
    const double lateral_sign = stance == Side::kRight ? 1.0 : -1.0;  // where the swing foot lands
    const double landed_y_m = planner.plan().u_y_m - lateral_sign * narrower_m;
    // The step ends at the predicted state (exact model); learn, then switch.
    lip.y = lip.y_pre;
    lip.x = lip.x_pre;
    planner.OnTouchdown(lip, stance);
    if (step >= steps - 20) {
      result.mean_error_y += planner.last_error_y().norm();
      ++counted;
    }
    result.max_abs_phi_y_m = std::max(result.max_abs_phi_y_m, std::abs(planner.plan().phi_y_m));
    lip.y = Eigen::Vector2d(lip.y.x() - landed_y_m, lip.y.y());
    lip.x = Eigen::Vector2d(lip.x.x() - planner.plan().u_x_m, lip.x.y());
    stance = robot::Other(stance);
  }
  result.mean_error_y /= counted;
  result.clamps = planner.clamps();
  return result;
}

TEST(FootstepPlannerTest, DeadbeatReachesTheOrbitWithoutMismatch) {
  const ClosedLoopResult result = RunFrontal(false, 0.0, 40);
  EXPECT_LT(result.mean_error_y, 1e-9);
  EXPECT_EQ(result.clamps, 0);
}

TEST(FootstepPlannerTest, FrontalRegulatorLearnsWithTheRightSign) {
  const ClosedLoopResult off = RunFrontal(false, 0.03, 200);
  const ClosedLoopResult on = RunFrontal(true, 0.03, 200);
  ASSERT_GT(off.mean_error_y, 0.01);  // the mismatch leaves a persistent error
  EXPECT_LT(on.mean_error_y, 0.5 * off.mean_error_y);
  // The correction stays well inside its bound (a wrong sign drives it to the bound).
  WalkingSettings settings;
  EXPECT_LT(on.max_abs_phi_y_m, 0.9 * settings.regulator.phi_max_m);
  EXPECT_EQ(on.clamps, 0);
}

TEST(FootstepPlannerTest, TheLandingPointHoldsAfterTheFreezePhase) {
  WalkingSettings settings;
  std::mt19937_64 rng(7);
  FootstepPlanner planner(settings, rng);
  LipPlaneStates lip;
  lip.x_pre = Eigen::Vector2d(0.05, 0.2);
  lip.y_pre = Eigen::Vector2d(-0.1, 0.1);
  planner.Plan(lip, Side::kLeft, WalkCommand{0.2, 0.0, 0.0}, AtPhase(0.5));
  const FootstepPlan before = planner.plan();
  lip.x_pre.x() += 0.05;  // the prediction moves after the freeze: the landing point does not
  planner.Plan(lip, Side::kLeft, WalkCommand{0.2, 0.0, 0.0},
               AtPhase(settings.gait.swing_target_freeze_phase));
  EXPECT_EQ(planner.plan().u_x_m, before.u_x_m);
  EXPECT_EQ(planner.plan().u_y_m, before.u_y_m);
  // The next step's landing point follows its prediction again.
  planner.OnTouchdown(lip, Side::kLeft);
  planner.Plan(lip, Side::kRight, WalkCommand{0.2, 0.0, 0.0}, AtPhase(0.1));
  EXPECT_NE(planner.plan().u_x_m, before.u_x_m);
}

TEST(FootstepPlannerTest, StepsNeverCrossAndClampsAreCounted) {
  WalkingSettings settings;
  std::mt19937_64 rng(7);
  FootstepPlanner planner(settings, rng);
  LipPlaneStates lip;
  lip.y_pre = Eigen::Vector2d(0.3, 2.0);  // falling far to the left on a left stance
  planner.Plan(lip, Side::kLeft, WalkCommand{}, AtPhase(0.1));
  // The right foot lands to the right of the left one, at least the minimum width.
  EXPECT_LE(planner.plan().u_y_m, -settings.footstep.min_step_width_m);
  EXPECT_EQ(planner.clamps(), 1);
}

// On the frontal orbit (the pre-impact state at its target), the step the planner takes on each
// stance at lateral speed vy: the two add up to 2 vy T whatever the width.
std::pair<double, double> OrbitStepsY(const WalkingSettings& settings, double vy_mps) {
  std::mt19937_64 rng(7);
  FootstepPlanner planner(settings, rng);
  std::pair<double, double> steps;
  for (const Side stance : {Side::kLeft, Side::kRight}) {
    LipPlaneStates lip;
    planner.Plan(lip, stance, WalkCommand{0.0, vy_mps, 0.0}, AtPhase(0.1));
    lip.y_pre = planner.plan().y_star;
    planner.Plan(lip, stance, WalkCommand{0.0, vy_mps, 0.0}, AtPhase(0.1));
    (stance == Side::kLeft ? steps.first : steps.second) = planner.plan().u_y_m;
  }
  return steps;
}

TEST(FootstepPlannerTest, WalkingSidewaysTheNarrowStepKeepsItsWidth) {
  WalkingSettings settings;
  settings.footstep.frontal.adapt = false;
  settings.footstep.sagittal.adapt = false;
  const double T = settings.gait.step_time_s;
  WalkingSettings kept = settings;
  kept.gait.min_narrow_step_width_m = 0.12;
  for (const double vy : {0.0, 0.1, 0.3, 0.5, -0.5}) {
    SCOPED_TRACE(vy);
    const auto [fixed_on_left, fixed_on_right] = OrbitStepsY(settings, vy);
    const auto [on_left, on_right] = OrbitStepsY(kept, vy);
    // The kept orbit walks vy (the right foot lands on a left stance, the left on a right one),
    // its narrow step at least the kept width.
    EXPECT_NEAR(on_left + on_right, 2.0 * vy * T, 1e-9);
    EXPECT_GE(std::min(-on_left, on_right), kept.gait.min_narrow_step_width_m - 1e-9);
    if (settings.gait.step_width_m - std::abs(vy) * T >= kept.gait.min_narrow_step_width_m) {
      // The fixed width already leaves the narrow step that wide: nothing changes.
      EXPECT_EQ(on_left, fixed_on_left);
      EXPECT_EQ(on_right, fixed_on_right);
    } else {
      // At 0.5 m/s the fixed width's narrow step is 0.07 m, clamped at the feet's 0.08 bound:
      // that orbit no longer walks vy.
      EXPECT_LT(std::min(-fixed_on_left, fixed_on_right), kept.gait.min_narrow_step_width_m);
      EXPECT_GT(std::abs(fixed_on_left + fixed_on_right - 2.0 * vy * T), 1e-3);
    }
  }
}

TEST(FootstepPlannerTest, APushedStepIsRetimedInsteadOfClampedWithTimingAdaptation) {
  for (const bool adapt : {false, true}) {
    SCOPED_TRACE(adapt);
    WalkingSettings settings;
    settings.gait.timing.adapt = adapt;
    std::mt19937_64 rng(7);
    FootstepPlanner planner(settings, rng);
    const lip::LipParams params{settings.gait.com_height_m, settings.gait.step_time_s};
    const WalkCommand command{0.5, 0.0, 0.0};
    const lip::SagittalFootstepLaw law = lip::SagittalFootstepLaw::Make(params, 0.5);
    const lip::FrontalFootstepLaw frontal =
        lip::FrontalFootstepLaw::Make(params, 0.0, settings.gait.step_width_m);
    // Mid-step on the orbits, then pushed forward by 0.85 m/s.
    LipPlaneStates lip;
    lip.x = lip::Propagator(params, -0.15) * law.x_star + Eigen::Vector2d(0.0, 0.85);
    lip.y = lip::Propagator(params, -0.15) * frontal.Target(lip::Side::kLeft);
    lip.x_pre = lip::PredictPreImpact(params, lip.x, 0.15);
    lip.y_pre = lip::PredictPreImpact(params, lip.y, 0.15);
    planner.Plan(lip, Side::kLeft, command, AtPhase(0.5));
    if (adapt) {
      EXPECT_LT(planner.plan().step_end_s, settings.gait.step_time_s);
      EXPECT_GE(planner.plan().step_end_s, settings.gait.timing.min_step_time_s);
      EXPECT_EQ(planner.clamps(), 0);
      EXPECT_LE(planner.plan().u_x_m, settings.footstep.max_step_length_m);
      // The placement is the law's at the state predicted to the new end.
      const double to_end_s = planner.plan().step_end_s - 0.15;
      EXPECT_NEAR(planner.plan().u_x_m, law.Placement(lip::Propagator(params, to_end_s) * lip.x),
                  1e-12);
    } else {
      EXPECT_EQ(planner.plan().step_end_s, settings.gait.step_time_s);
      EXPECT_EQ(planner.clamps(), 1);
      EXPECT_EQ(planner.plan().u_x_m, settings.footstep.max_step_length_m);
    }
  }
}

}  // namespace
}  // namespace lipwalk::control
