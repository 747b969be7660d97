// The reference stage: the swing foot leaves from lift-off, is over its target by the end of its
// horizontal motion and lands there; the CoM height is z0 over the stance foot; standing holds
// both feet and the CoM.

#include "control/task_references.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lipwalk::control {
namespace {

TaskReferences::Stepping StateAt(double swing_time_s) {
  TaskReferences::Stepping state{};
  state.stance = robot::Side::kLeft;
  state.com_W = Eigen::Vector3d(0.1, -0.05, 0.93);
  state.stance_foot_W = Eigen::Vector3d(0.0, 0.1, 0.02);
  state.com_velocity_H = Eigen::Vector2d(0.2, -0.1);
  state.swing_time_s = swing_time_s;
  state.touchdown_heading_rad = 0.3;
  state.ground_height_m = state.stance_foot_W.z();
  state.ground_slope_W = Eigen::Vector2d::Zero();
  state.com_velocity_W = Eigen::Vector2d(0.2, -0.1);
  return state;
}

TEST(TaskReferencesTest, TheSwingFootGoesFromLiftOffToTheLandingPoint) {
  const GaitSettings gait;
  TaskReferences references(gait);
  const Eigen::Vector3d liftoff_W(-0.1, -0.12, 0.0);
  references.StartSwing(liftoff_W, gait.step_time_s);
  const Eigen::Vector3d stance_W = StateAt(0).stance_foot_W;
  const Eigen::Vector2d u_H(0.25, -0.22);
  const double heading = 0.3;
  const Eigen::Matrix2d R_WH = Eigen::Rotation2Dd(heading).toRotationMatrix();
  references.SetLanding(stance_W, R_WH, u_H);
  const Eigen::Vector2d target_xy = stance_W.head<2>() + R_WH * u_H;
  EXPECT_NEAR((references.swing_target_W().head<2>() - target_xy).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(references.swing_target_W().z(), stance_W.z() - gait.landing_depth_m);

  ik::IkTargets targets;
  references.FillStepping(StateAt(0.0), heading, 0.0, &targets);
  EXPECT_NEAR((targets.swing_position_W - liftoff_W).norm(), 0.0, 1e-12);
  // The horizontal motion is over at swing_horizontal_finish_phase x T, the foot still up.
  references.FillStepping(StateAt(gait.swing_horizontal_finish_phase * gait.step_time_s), heading,
                          0.0, &targets);
  EXPECT_NEAR((targets.swing_position_W.head<2>() - target_xy).norm(), 0.0, 1e-12);
  EXPECT_GT(targets.swing_position_W.z(), references.swing_target_W().z() + 1e-3);
  references.FillStepping(StateAt(gait.step_time_s), heading, 0.0, &targets);
  EXPECT_NEAR((targets.swing_position_W - references.swing_target_W()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(targets.swing_velocity_W.norm(), 0.0, 1e-9);
  EXPECT_EQ(references.swing_reference_W(), targets.swing_position_W);
}

TEST(TaskReferencesTest, TheLandingDepthSetIsWhereTheSwingEnds) {
  const GaitSettings gait;
  TaskReferences references(gait);
  EXPECT_EQ(references.landing_depth_m(), gait.landing_depth_m);
  references.StartSwing(Eigen::Vector3d::Zero(), gait.step_time_s);
  const Eigen::Vector3d stance_W(0.0, 0.1, 0.02);
  references.SetLandingDepth(0.02);
  references.SetLanding(stance_W, Eigen::Matrix2d::Identity(), Eigen::Vector2d(0.3, -0.22));
  EXPECT_DOUBLE_EQ(references.swing_target_W().z(), stance_W.z() - 0.02);
  ik::IkTargets targets;
  references.FillStepping(StateAt(gait.step_time_s), 0.0, 0.0, &targets);
  EXPECT_NEAR(targets.swing_position_W.z(), stance_W.z() - 0.02, 1e-12);
}

TEST(TaskReferencesTest, TheSwingApexIsTheClearance) {
  const GaitSettings gait;
  TaskReferences references(gait);
  references.StartSwing(Eigen::Vector3d::Zero(), gait.step_time_s);
  references.SetLanding(Eigen::Vector3d::Zero(), Eigen::Matrix2d::Identity(),
                        Eigen::Vector2d(0.2, -0.2));
  double apex = -1.0;
  ik::IkTargets targets;
  for (int i = 0; i <= 300; ++i) {
    references.FillStepping(StateAt(i * gait.step_time_s / 300), 0.0, 0.0, &targets);
    apex = std::max(apex, targets.swing_position_W.z());
  }
  EXPECT_NEAR(apex, gait.swing_clearance_m, 0.01);
}

// Arm swing: the arm on the swing leg's side goes back while that foot is ahead of the stance
// foot (along the heading) and forward while it is behind; the other arm mirrors it; standing,
// and with no gain, the arms are held.
TEST(TaskReferencesTest, TheArmsSwingAgainstTheLegs) {
  GaitSettings gait;
  gait.arm_swing_rad_per_m = 2.0;
  const double heading = 0.3;
  const Eigen::Vector2d ahead(std::cos(heading), std::sin(heading));
  for (robot::Side stance : {robot::Side::kLeft, robot::Side::kRight}) {
    TaskReferences::Stepping state = StateAt(0.0);
    state.stance = stance;
    TaskReferences references(gait);
    // Lift-off 0.25 m behind the stance foot, landing 0.3 m ahead of it.
    const Eigen::Vector3d behind_W =
        state.stance_foot_W - 0.25 * Eigen::Vector3d(ahead.x(), ahead.y(), 0.0);
    references.StartSwing(behind_W, gait.step_time_s);
    references.SetLanding(state.stance_foot_W, Eigen::Rotation2Dd(heading).toRotationMatrix(),
                          Eigen::Vector2d(0.3, 0.0));
    // arm_swing_rad raises the left shoulder: with the right leg swinging (left stance) it is
    // +gain x lead, with the left leg swinging -gain x lead.
    const double sign = stance == robot::Side::kLeft ? 1.0 : -1.0;
    ik::IkTargets targets;
    references.FillStepping(state, heading, 0.0, &targets);
    EXPECT_NEAR(targets.arm_swing_rad, sign * 2.0 * -0.25, 1e-9);
    state.swing_time_s = gait.step_time_s;
    references.FillStepping(state, heading, 0.0, &targets);
    EXPECT_NEAR(targets.arm_swing_rad, sign * 2.0 * 0.3, 1e-9);
    references.FillStanding({Eigen::Vector3d(0.0, 0.0, 0.95)}, heading, 0.0, &targets);
    EXPECT_EQ(targets.arm_swing_rad, 0.0);
  }
  const GaitSettings held;  // the struct's own default
  TaskReferences references(held);
  references.StartSwing(Eigen::Vector3d(-0.3, 0.1, 0.0), held.step_time_s);
  ik::IkTargets targets;
  targets.arm_swing_rad = 1.0;
  references.FillStepping(StateAt(0.0), 0.0, 0.0, &targets);
  EXPECT_EQ(targets.arm_swing_rad, held.arm_swing_rad_per_m * -0.3);
}

TEST(TaskReferencesTest, CoMTorsoAndLandingOrientationFollowTheirReferences) {
  const GaitSettings gait;
  TaskReferences references(gait);
  references.StartSwing(Eigen::Vector3d::Zero(), gait.step_time_s);
  ik::IkTargets targets;
  const TaskReferences::Stepping state = StateAt(0.1);
  references.FillStepping(state, 0.2, 0.4, &targets);
  EXPECT_FALSE(targets.double_support);
  EXPECT_EQ(targets.stance, robot::Side::kLeft);
  EXPECT_DOUBLE_EQ(targets.com_position_W.z(), state.ground_height_m + gait.com_height_m);
  EXPECT_EQ(targets.com_position_W.head<2>(), state.com_W.head<2>());
  EXPECT_NEAR(targets.torso_orientation_W.angularDistance(
                  Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()))),
              0.0, 1e-12);
  EXPECT_EQ(targets.torso_angular_velocity_W, Eigen::Vector3d(0, 0, 0.4));
  EXPECT_NEAR(targets.swing_orientation_W.angularDistance(Eigen::Quaterniond(
                  Eigen::AngleAxisd(state.touchdown_heading_rad, Eigen::Vector3d::UnitZ()))),
              0.0, 1e-12);

  references.FillStanding({Eigen::Vector3d(0.01, 0.0, 0.95)}, 0.0, 0.0, &targets);
  EXPECT_TRUE(targets.double_support);
  EXPECT_EQ(targets.com_position_W, Eigen::Vector3d(0.01, 0.0, 0.95));
  EXPECT_EQ(targets.com_velocity_W, Eigen::Vector3d::Zero());
}

TEST(TaskReferencesTest, TheLandingHeightFollowsTheStanceFootOnTheGroundPlane) {
  const GaitSettings gait;
  GroundSettings ground;
  ground.adapt = true;
  TaskReferences references(gait, ground);
  const Eigen::Matrix2d R_WH = Eigen::Rotation2Dd(0.4).toRotationMatrix();
  const Eigen::Vector2d u_H(0.2, -0.22);
  for (const Eigen::Vector3d& stance_W :
       {Eigen::Vector3d(0.0, 0.1, 0.0), Eigen::Vector3d(1.0, 0.1, 0.05),
        Eigen::Vector3d(2.0, -0.3, -0.4)}) {
    for (const Eigen::Vector2d& slope :
         {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.36, 0.0), Eigen::Vector2d(-0.18, 0.1)}) {
      references.StartSwing(stance_W + Eigen::Vector3d(-0.1, -0.2, 0.0), gait.step_time_s);
      references.SetLanding(stance_W, R_WH, u_H, slope);
      const Eigen::Vector3d& target = references.swing_target_W();
      const Eigen::Vector2d step_xy = target.head<2>() - stance_W.head<2>();
      // On the plane through the stance foot, landing_depth_m below it.
      EXPECT_NEAR(target.z(), stance_W.z() + slope.dot(step_xy) - gait.landing_depth_m, 1e-12);
      // Landed at T with the sole's normal along the plane's.
      ik::IkTargets targets;
      references.FillStepping(StateAt(gait.step_time_s), 0.0, 0.0, &targets);
      const Eigen::Vector3d normal = Eigen::Vector3d(-slope.x(), -slope.y(), 1.0).normalized();
      EXPECT_NEAR((targets.swing_orientation_W * Eigen::Vector3d::UnitZ() - normal).norm(), 0.0,
                  1e-12);
    }
  }
}

TEST(TaskReferencesTest, TheApexClearsTheHigherEndAndALateFootKeepsDescending) {
  const GaitSettings gait;
  GroundSettings ground;
  ground.adapt = true;
  ground.late_descent_mps = 0.5;
  TaskReferences references(gait, ground);
  for (double rise_m : {-0.1, 0.0, 0.08}) {
    // The stance foot at 0, the ground under the landing at rise_m (the plane's slope).
    references.StartSwing(Eigen::Vector3d(0.0, -0.2, 0.0), gait.step_time_s);
    references.SetLanding(Eigen::Vector3d::Zero(), Eigen::Matrix2d::Identity(),
                          Eigen::Vector2d(0.2, -0.2), Eigen::Vector2d(rise_m / 0.2, 0.0));
    double apex = -1.0;
    ik::IkTargets targets;
    for (int i = 0; i <= 300; ++i) {
      references.FillStepping(StateAt(i * gait.step_time_s / 300), 0.0, 0.0, &targets);
      apex = std::max(apex, targets.swing_position_W.z());
    }
    // Lift-off at 0, the landing landing_depth_m into the ground at rise_m.
    EXPECT_NEAR(apex, std::max(0.0, rise_m - gait.landing_depth_m) + gait.swing_clearance_m, 1e-12)
        << rise_m;
    // Past T without contact: lower every tick, at late_descent_mps.
    double previous = references.swing_target_W().z();
    for (int i = 1; i <= 50; ++i) {
      const double late_s = 0.002 * i;
      references.FillStepping(StateAt(gait.step_time_s + late_s), 0.0, 0.0, &targets);
      EXPECT_LT(targets.swing_position_W.z(), previous);
      EXPECT_NEAR(targets.swing_position_W.z(),
                  references.swing_target_W().z() - ground.late_descent_mps * late_s, 1e-12);
      EXPECT_DOUBLE_EQ(targets.swing_velocity_W.z(), -ground.late_descent_mps);
      previous = targets.swing_position_W.z();
    }
  }
}

TEST(TaskReferencesTest, TheCoMIsZ0AboveTheGroundAndMovesAlongItsPlane) {
  const GaitSettings gait;
  TaskReferences references(gait);
  references.StartSwing(Eigen::Vector3d::Zero(), gait.step_time_s);
  TaskReferences::Stepping state = StateAt(0.1);
  for (double ground_m : {-0.3, 0.0, 0.25}) {
    state.ground_height_m = ground_m;
    state.ground_slope_W = Eigen::Vector2d(0.3, -0.1);
    ik::IkTargets targets;
    references.FillStepping(state, 0.0, 0.0, &targets);
    EXPECT_DOUBLE_EQ(targets.com_position_W.z(), ground_m + gait.com_height_m);
    EXPECT_DOUBLE_EQ(targets.com_velocity_W.z(), state.ground_slope_W.dot(state.com_velocity_W));
  }
}

}  // namespace
}  // namespace lipwalk::control
