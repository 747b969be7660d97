// The speed trim against a stand-in walker that walks the command it is given plus a bias: the
// trim converges to minus the bias (in the heading frame, whatever the heading), learns on
// steady straight strides only, stays zero when the walker walks the command, is bounded and
// counted at its bound, and is off at gain 0.

#include "control/velocity_trim.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lipwalk::control {
namespace {

constexpr double kPeriod_s = 0.001;
constexpr int kTicksPerStep = 250;

// Walks `steps` steps: each tick the CoM moves by the trimmed command plus `bias_H` (heading
// frame), the heading turns at the command's yaw rate, and every step ends with a touchdown.
struct Walker {
  Eigen::Vector2d com_W = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;

  void Walk(VelocityTrim* trim, const WalkCommand& applied, const Eigen::Vector2d& bias_H,
            int steps) {
    for (int step = 0; step < steps; ++step) {
      for (int tick = 0; tick < kTicksPerStep; ++tick) {
        trim->Accumulate(applied, heading_rad, kPeriod_s);
        const WalkCommand walked = trim->Trimmed(applied);
        const Eigen::Vector2d v_H(walked.vx_mps + bias_H.x(), walked.vy_mps + bias_H.y());
        const double c = std::cos(heading_rad);
        const double s = std::sin(heading_rad);
        com_W += Eigen::Vector2d(c * v_H.x() - s * v_H.y(), s * v_H.x() + c * v_H.y()) * kPeriod_s;
        heading_rad += applied.yaw_rate_radps * kPeriod_s;
      }
      trim->OnTouchdown(com_W, heading_rad);
    }
  }
};

VelocityTrimSettings Trim(double gain_per_s, double limit_mps) {
  VelocityTrimSettings settings;
  settings.gain_per_s = {gain_per_s, gain_per_s};
  settings.limit_mps = limit_mps;
  return settings;
}

TEST(VelocityTrimTest, ABiasedWalkerIsTrimmedToTheCommandedSpeed) {
  VelocityTrim trim(Trim(0.3, 0.1));
  Walker walker;
  const Eigen::Vector2d bias_H(0.04, -0.02);
  walker.Walk(&trim, {0.5, 0.0, 0.0}, bias_H, 400);  // 100 s, 30 time constants
  EXPECT_NEAR(trim.trim_H_mps().x(), -bias_H.x(), 1e-6);
  EXPECT_NEAR(trim.trim_H_mps().y(), -bias_H.y(), 1e-6);
  EXPECT_EQ(trim.limits(), 0);
  // And the walker now walks the command: 10 s more cover 5 m forward, nothing sideways.
  const Eigen::Vector2d before_W = walker.com_W;
  walker.Walk(&trim, {0.5, 0.0, 0.0}, bias_H, 40);
  EXPECT_NEAR(walker.com_W.x() - before_W.x(), 5.0, 1e-4);
  EXPECT_NEAR(walker.com_W.y() - before_W.y(), 0.0, 1e-4);
}

TEST(VelocityTrimTest, TheTrimIsInTheHeadingFrameWhileTurning) {
  VelocityTrimSettings settings = Trim(0.3, 0.1);
  settings.max_yaw_rate_radps = 1.0;  // learning while turning, to check the frames
  VelocityTrim trim(settings);
  Walker walker;
  walker.heading_rad = 1.2;
  const Eigen::Vector2d bias_H(-0.03, 0.01);
  walker.Walk(&trim, {0.3, 0.1, 0.3}, bias_H, 400);
  // The heading turned 30 rad; a world-frame integrator would have averaged the bias away.
  EXPECT_NEAR(trim.trim_H_mps().x(), -bias_H.x(), 2e-3);
  EXPECT_NEAR(trim.trim_H_mps().y(), -bias_H.y(), 2e-3);
}

// By default a stride that turns is not learned from (a real CoM circles the turn's centre); the
// trim learned on straight strides is held through it, and learning resumes once a whole stride
// is straight again.
TEST(VelocityTrimTest, TurningStridesAreNotLearnedFrom) {
  VelocityTrim trim(Trim(0.3, 0.1));
  Walker walker;
  const Eigen::Vector2d bias_H(0.04, -0.02);
  walker.Walk(&trim, {0.5, 0.0, 0.3}, bias_H, 100);
  EXPECT_EQ(trim.trim_H_mps().norm(), 0.0);
  walker.Walk(&trim, {0.5, 0.0, 0.0}, bias_H, 1);  // its stride's first step still turned
  EXPECT_EQ(trim.trim_H_mps().norm(), 0.0);
  walker.Walk(&trim, {0.5, 0.0, 0.0}, bias_H, 1);  // a whole straight stride
  EXPECT_GT(trim.trim_H_mps().norm(), 0.0);
  walker.Walk(&trim, {0.5, 0.0, 0.0}, bias_H, 400);
  const Eigen::Vector2d learned_H = trim.trim_H_mps();
  EXPECT_NEAR(learned_H.x(), -bias_H.x(), 1e-6);
  walker.Walk(&trim, {0.5, 0.0, 0.3}, bias_H, 100);
  EXPECT_EQ(trim.trim_H_mps(), learned_H);
}

// Nor a stride whose applied command changes (a ramp the robot lags): only steady strides count.
TEST(VelocityTrimTest, RampedStridesAreNotLearnedFrom) {
  VelocityTrim trim(Trim(0.3, 0.1));
  Walker walker;
  const Eigen::Vector2d bias_H(0.04, -0.02);
  for (int step = 0; step <= 20; ++step) {
    walker.Walk(&trim, {0.05 * step, 0.0, 0.0}, bias_H, 1);  // 0.2 m/s^2
  }
  EXPECT_EQ(trim.trim_H_mps().norm(), 0.0);
  walker.Walk(&trim, {1.0, 0.0, 0.0}, bias_H, 2);  // the first whole stride at 1.0 m/s
  EXPECT_GT(trim.trim_H_mps().norm(), 0.0);
}

TEST(VelocityTrimTest, AWalkerThatWalksTheCommandIsNotTrimmed) {
  VelocityTrim trim(Trim(0.3, 0.1));
  Walker walker;
  walker.Walk(&trim, {0.4, -0.2, 0.5}, Eigen::Vector2d::Zero(), 200);
  EXPECT_NEAR(trim.trim_H_mps().norm(), 0.0, 1e-9);
}

TEST(VelocityTrimTest, TheTrimIsBoundedAndEveryTouchdownAtTheBoundIsCounted) {
  VelocityTrim trim(Trim(0.3, 0.05));
  Walker walker;
  walker.Walk(&trim, {0.0, 0.0, 0.0}, Eigen::Vector2d(0.2, 0.0), 200);
  EXPECT_DOUBLE_EQ(trim.trim_H_mps().x(), -0.05);
  EXPECT_GT(trim.limits(), 150);
  EXPECT_LT(trim.limits(), 200);  // the first touchdowns were below it
  const int at_bound = trim.limits();
  // Once the bias is gone the trim leaves the bound and nothing more is counted.
  walker.Walk(&trim, {0.0, 0.0, 0.0}, Eigen::Vector2d::Zero(), 200);
  EXPECT_NEAR(trim.trim_H_mps().x(), 0.0, 1e-6);
  EXPECT_EQ(trim.limits(), at_bound + 1);  // the first stride still saw the biased steps
}

TEST(VelocityTrimTest, TouchdownsThatDoNotLearnHoldTheTrim) {
  VelocityTrim trim(Trim(0.3, 0.1));
  Walker walker;
  walker.Walk(&trim, {0.5, 0.0, 0.0}, Eigen::Vector2d(0.04, 0.0), 40);
  const Eigen::Vector2d learned = trim.trim_H_mps();
  ASSERT_LT(learned.x(), -0.01);
  // Held: a walker far off its command moves the CoM, not the trim.
  for (int step = 0; step < 20; ++step) {
    for (int tick = 0; tick < kTicksPerStep; ++tick) {
      trim.Accumulate({0.5, 0.0, 0.0}, 0.0, kPeriod_s);
      walker.com_W.x() += 0.2 * kPeriod_s;
    }
    trim.OnTouchdown(walker.com_W, 0.0, false);
  }
  EXPECT_EQ(trim.trim_H_mps(), learned);
}

TEST(VelocityTrimTest, GainZeroIsOff) {
  VelocityTrim trim(Trim(0.0, 0.1));
  Walker walker;
  walker.Walk(&trim, {0.5, 0.0, 0.0}, Eigen::Vector2d(0.1, 0.1), 100);
  EXPECT_EQ(trim.trim_H_mps(), Eigen::Vector2d::Zero());
  const WalkCommand applied{0.5, -0.1, 0.2};
  const WalkCommand trimmed = trim.Trimmed(applied);
  EXPECT_EQ(trimmed.vx_mps, applied.vx_mps);
  EXPECT_EQ(trimmed.vy_mps, applied.vy_mps);
  EXPECT_EQ(trimmed.yaw_rate_radps, applied.yaw_rate_radps);
}

}  // namespace
}  // namespace lipwalk::control
