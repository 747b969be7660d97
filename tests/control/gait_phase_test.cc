// The gait's clock: the start-up, the contact-triggered stance switch window, the late switch,
// and the clean stop.

#include "control/gait_phase.h"

#include <gtest/gtest.h>

namespace lipwalk::control {
namespace {

constexpr double kPeriod_s = 0.001;
using robot::Side;

GaitPhase SteppingGait(const GaitSettings& gait) {
  GaitPhase phase(gait);
  EXPECT_FALSE(phase.MaybeStartStepping(gait.stand_s - kPeriod_s, gait.step_time_s));
  EXPECT_EQ(phase.mode(), GaitMode::kStanding);
  EXPECT_TRUE(phase.MaybeStartStepping(gait.stand_s, gait.step_time_s));
  EXPECT_FALSE(phase.MaybeStartStepping(gait.stand_s + 1.0, gait.step_time_s));  // once
  return phase;
}

TEST(GaitPhaseTest, SteppingStartsHalfWayThroughALeftStance) {
  const GaitSettings gait;
  const GaitPhase phase = SteppingGait(gait);
  EXPECT_TRUE(phase.stepping());
  EXPECT_EQ(phase.stance(), Side::kLeft);
  EXPECT_EQ(phase.swing(), Side::kRight);
  EXPECT_DOUBLE_EQ(phase.phase(), 0.5);
  EXPECT_DOUBLE_EQ(phase.swing_time_s(), 0.0);
  EXPECT_DOUBLE_EQ(phase.swing_duration_s(), 0.5 * gait.step_time_s);
  EXPECT_DOUBLE_EQ(phase.TimeToTouchdown_s(), 0.5 * gait.step_time_s);
}

TEST(GaitPhaseTest, ContactSwitchesOnlyInsideTheTouchdownWindow) {
  const GaitSettings gait;
  GaitPhase phase = SteppingGait(gait);
  // A contact before touchdown_min_phase of the swing does not end the step.
  const double swing_tick = kPeriod_s / phase.swing_duration_s();
  int ticks = 0;
  while (phase.swing_phase() + swing_tick < gait.touchdown_min_phase - 1e-9) {
    ASSERT_FALSE(phase.AdvanceStep(true, false, kPeriod_s)) << phase.swing_phase();
    ++ticks;
  }
  bool ended = false;
  for (int i = 0; i < 5 && !ended; ++i) ended = phase.AdvanceStep(true, false, kPeriod_s);
  EXPECT_TRUE(ended);
  EXPECT_GE(phase.swing_phase(), gait.touchdown_min_phase);
  EXPECT_EQ(phase.late_touchdowns(), 0);
  phase.SwitchStance(gait.step_time_s);
  EXPECT_EQ(phase.stance(), Side::kRight);
  EXPECT_EQ(phase.steps(), 1);
  EXPECT_EQ(phase.time_in_step_s(), 0.0);
  EXPECT_EQ(phase.time_since_touchdown_s(), 0.0);
  EXPECT_DOUBLE_EQ(phase.swing_duration_s(), gait.step_time_s);
}

// The first swing is half a step long (stepping starts mid-stance): its touchdown window opens
// at touchdown_min_phase of that swing. On the step's own clock it would open with the foot still
// high (0.85 of the step is 0.7 of the first swing): a noisy contact estimate then ended Digit
// v3's first step with the new stance foot 5 cm in the air.
TEST(GaitPhaseTest, TheFirstSwingsTouchdownWindowIsJudgedOnThatSwing) {
  GaitSettings gait;
  gait.touchdown_min_phase = 0.85;
  GaitPhase phase = SteppingGait(gait);
  const double window_open_s = gait.touchdown_min_phase * phase.swing_duration_s();
  double swing_s = 0.0;
  while (swing_s + 1.5 * kPeriod_s < window_open_s) {
    ASSERT_FALSE(phase.AdvanceStep(true, false, kPeriod_s)) << swing_s;
    swing_s += kPeriod_s;
  }
  EXPECT_GT(phase.phase(), gait.touchdown_min_phase);  // the step's clock is past it already
  bool ended = false;
  for (int i = 0; i < 3 && !ended; ++i) ended = phase.AdvanceStep(true, false, kPeriod_s);
  EXPECT_TRUE(ended);
  EXPECT_NEAR(phase.swing_time_s(), window_open_s, 1.5 * kPeriod_s);
}

TEST(GaitPhaseTest, WithoutContactTheStepEndsLateAndIsCounted) {
  const GaitSettings gait;
  GaitPhase phase = SteppingGait(gait);
  phase.SwitchStance(gait.step_time_s);
  int ticks = 0;
  while (!phase.AdvanceStep(false, false, kPeriod_s)) ++ticks;
  EXPECT_NEAR(phase.phase(), gait.late_touchdown_phase, kPeriod_s / gait.step_time_s + 1e-9);
  EXPECT_EQ(phase.late_touchdowns(), 1);
}

TEST(GaitPhaseTest, EachStepHasItsOwnDurationAndAnAdaptedEndIsCounted) {
  const GaitSettings gait;
  GaitPhase phase = SteppingGait(gait);
  phase.SwitchStance(0.25);  // a shorter nominal step (the speed schedule)
  EXPECT_EQ(phase.nominal_step_time_s(), 0.25);
  EXPECT_DOUBLE_EQ(phase.swing_duration_s(), 0.25);
  EXPECT_DOUBLE_EQ(phase.TimeToTouchdown_s(), 0.25);
  for (int i = 0; i < 100; ++i) ASSERT_FALSE(phase.AdvanceStep(false, false, kPeriod_s));
  EXPECT_NEAR(phase.phase(), 0.1 / 0.25, 1e-12);
  // Retimed to end at 0.2 s: phase, swing length and the contact window follow the new end.
  phase.SetStepEnd(0.2);
  EXPECT_NEAR(phase.phase(), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(phase.swing_duration_s(), 0.2);
  EXPECT_NEAR(phase.TimeToTouchdown_s(), 0.1, 1e-12);
  int ticks = 0;
  while (!phase.AdvanceStep(true, false, kPeriod_s)) ++ticks;
  EXPECT_NEAR(phase.time_in_step_s(), gait.touchdown_min_phase * 0.2, kPeriod_s + 1e-9);
  EXPECT_EQ(phase.retimed_steps(), 0);
  phase.SwitchStance(gait.step_time_s);
  EXPECT_EQ(phase.retimed_steps(), 1);
  EXPECT_DOUBLE_EQ(phase.swing_duration_s(), gait.step_time_s);  // the next step is nominal
  // A step that ends at its nominal end is not counted.
  while (!phase.AdvanceStep(true, false, kPeriod_s)) ++ticks;
  phase.SwitchStance(gait.step_time_s);
  EXPECT_EQ(phase.retimed_steps(), 1);
}

TEST(GaitSettingsTest, TheNominalStepShortensWithSpeedDownToItsMinimum) {
  GaitSettings gait;
  gait.timing.shortening_s_per_mps = 0.0;
  gait.timing.backward_shortening_s_per_mps = 0.0;
  EXPECT_EQ(gait.NominalStepTime_s(1.5), gait.step_time_s);  // no schedule: always T
  EXPECT_EQ(gait.NominalStepTime_s(-1.5), gait.step_time_s);
  gait.timing.shortening_s_per_mps = 0.05;
  gait.timing.backward_shortening_s_per_mps = 0.05;
  gait.timing.min_step_time_s = 0.24;
  EXPECT_EQ(gait.NominalStepTime_s(0.0), gait.step_time_s);
  EXPECT_NEAR(gait.NominalStepTime_s(1.0), gait.step_time_s - 0.05, 1e-15);
  EXPECT_NEAR(gait.NominalStepTime_s(-1.0), gait.step_time_s - 0.05, 1e-15);  // backward too
  EXPECT_EQ(gait.NominalStepTime_s(2.0), 0.24);
}

TEST(GaitSettingsTest, BackwardStepsCanLengthenUpToTheLatestEnd) {
  GaitSettings gait;
  gait.timing.shortening_s_per_mps = 0.0;
  gait.timing.backward_shortening_s_per_mps = -0.1;  // longer steps backward, forward untouched
  gait.timing.max_step_time_s = 0.36;
  EXPECT_EQ(gait.NominalStepTime_s(1.0), gait.step_time_s);
  EXPECT_NEAR(gait.NominalStepTime_s(-0.5), gait.step_time_s + 0.05, 1e-15);
  EXPECT_EQ(gait.NominalStepTime_s(-1.0), 0.36);  // held at timing.max_step_time_s
}

TEST(GaitSettingsTest, TheLandingDeepensWithForwardSpeedOnly) {
  GaitSettings gait;
  EXPECT_EQ(gait.LandingDepth_m(1.0), gait.landing_depth_m);  // no schedule: always the depth
  gait.landing_depth_m_per_mps = 0.017;
  EXPECT_EQ(gait.LandingDepth_m(0.0), gait.landing_depth_m);
  EXPECT_NEAR(gait.LandingDepth_m(1.0), gait.landing_depth_m + 0.017, 1e-15);
  EXPECT_NEAR(gait.LandingDepth_m(0.5), gait.landing_depth_m + 0.0085, 1e-15);
  EXPECT_EQ(gait.LandingDepth_m(-1.0), gait.landing_depth_m);  // not backward
}

TEST(GaitPhaseTest, AStopEndsThreeStepsAfterTheCommandIsZero) {
  const GaitSettings gait;
  GaitPhase phase = SteppingGait(gait);
  phase.RequestStop();
  for (int step = 0; step < 3; ++step) {
    phase.UpdateStopped(0.0, 0.0);
    EXPECT_FALSE(phase.stopped());
    phase.SwitchStance(gait.step_time_s);
  }
  phase.UpdateStopped(0.1, 0.0);  // still moving: not stopped
  EXPECT_FALSE(phase.stopped());
  phase.UpdateStopped(0.0, 0.0);
  EXPECT_TRUE(phase.stopped());
}

TEST(GaitPhaseTest, DampingIsNeverLeft) {
  GaitPhase phase(GaitSettings{});
  phase.EnterDamping();
  EXPECT_FALSE(phase.MaybeStartStepping(100.0, GaitSettings{}.step_time_s));
  EXPECT_EQ(phase.mode(), GaitMode::kDamping);
}

TEST(GaitPhaseTest, AnEarlyContactEndsTheStepFromItsOwnWindowOn) {
  const GaitSettings gait;
  GroundSettings ground;
  ground.early_touchdown_min_phase = 0.6;
  GaitPhase phase(gait, ground);
  ASSERT_TRUE(phase.MaybeStartStepping(gait.stand_s, gait.step_time_s));
  // Finish the first (half) step on time, then a full step with contact above the plan.
  while (!phase.AdvanceStep(true, false, kPeriod_s)) {
  }
  phase.SwitchStance(gait.step_time_s);
  EXPECT_EQ(phase.early_touchdowns(), 0);
  while (phase.phase() + kPeriod_s / gait.step_time_s < ground.early_touchdown_min_phase - 1e-9) {
    ASSERT_FALSE(phase.AdvanceStep(true, true, kPeriod_s)) << phase.phase();
  }
  bool ended = false;
  for (int i = 0; i < 5 && !ended; ++i) ended = phase.AdvanceStep(true, true, kPeriod_s);
  EXPECT_TRUE(ended);
  EXPECT_GE(phase.phase(), ground.early_touchdown_min_phase);
  EXPECT_LT(phase.phase(), gait.touchdown_min_phase);
  EXPECT_EQ(phase.early_touchdowns(), 1);
  EXPECT_EQ(phase.late_touchdowns(), 0);
}

}  // namespace
}  // namespace lipwalk::control
