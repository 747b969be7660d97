// The LIP state stage: the robot at rest reads no velocity, the planes turn with the planning
// heading, and the prediction is the LIP's own.

#include "control/lip_state.h"

#include <gtest/gtest.h>

#include <cmath>

#include "control_testing.h"
#include "lip/footstep_controller.h"

namespace lipwalk::control {
namespace {

using robot::Side;
using testing::Model;

robot::Kinematics StandingKinematics(double base_vx_mps = 0.0) {
  const Measurement m = testing::StandingMeasurement();
  robot::Kinematics kinematics(Model());
  Eigen::VectorXd qpos = Eigen::Map<const Eigen::VectorXd>(
      Model().mj().key_qpos + Model().stand_key() * Model().nq(), Model().nq());
  Eigen::VectorXd qvel = Eigen::VectorXd::Zero(Model().nv());
  qvel(0) = base_vx_mps;
  kinematics.Update(qpos, qvel);
  return kinematics;
}

TEST(LipStateTest, AtRestTheVelocityIsZeroForBothSources) {
  const robot::Kinematics kinematics = StandingKinematics();
  for (VelocitySource source : {VelocitySource::kAngularMomentum, VelocitySource::kComVelocity}) {
    LipStateEstimator lip(Model(), GaitSettings{}, source);
    const LipPlaneStates& s = lip.Update(kinematics, Side::kLeft, 0.0, 0.1);
    EXPECT_NEAR(s.x.y(), 0.0, 1e-12);
    EXPECT_NEAR(s.y.y(), 0.0, 1e-12);
    // Standing on the left foot, the CoM is to its right.
    EXPECT_LT(s.y.x(), -0.05);
  }
}

TEST(LipStateTest, ATranslatingRobotReadsItsVelocityFromEitherSource) {
  const robot::Kinematics kinematics = StandingKinematics(0.3);
  for (VelocitySource source : {VelocitySource::kAngularMomentum, VelocitySource::kComVelocity}) {
    LipStateEstimator lip(Model(), GaitSettings{}, source);
    const LipPlaneStates& s = lip.Update(kinematics, Side::kLeft, 0.0, 0.1);
    // The angular-momentum estimate divides by z0, not the CoM's true height: a few percent.
    EXPECT_NEAR(s.x.y(), 0.3, 0.03) << static_cast<int>(source);
    EXPECT_NEAR(s.y.y(), 0.0, 1e-9);
  }
}

TEST(LipStateTest, ThePlanesTurnWithThePlanningHeading) {
  const robot::Kinematics kinematics = StandingKinematics(0.3);
  LipStateEstimator lip(Model(), GaitSettings{}, VelocitySource::kComVelocity);
  const LipPlaneStates straight = lip.Update(kinematics, Side::kRight, 0.0, 0.1);
  const LipPlaneStates turned = lip.Update(kinematics, Side::kRight, M_PI / 2, 0.1);
  // Heading +90 deg: the world's +x is the heading frame's -y.
  EXPECT_NEAR(turned.x.x(), straight.y.x(), 1e-12);
  EXPECT_NEAR(turned.y.x(), -straight.x.x(), 1e-12);
  EXPECT_NEAR(turned.y.y(), -straight.x.y(), 1e-12);
}

TEST(LipStateTest, ThePredictionIsTheLipPropagatedToTheEndOfTheStep) {
  const robot::Kinematics kinematics = StandingKinematics(0.2);
  const GaitSettings gait;
  LipStateEstimator lip(Model(), gait, VelocitySource::kAngularMomentum);
  // 0.12 s into a nominal step: 0.18 s to its end.
  const LipPlaneStates& s = lip.Update(kinematics, Side::kLeft, 0.0, gait.step_time_s - 0.12);
  const lip::LipParams params{gait.com_height_m, gait.step_time_s};
  EXPECT_EQ(s.x_pre, lip::PredictPreImpact(params, s.x, 0.12));
  EXPECT_EQ(s.y_pre, lip::PredictPreImpact(params, s.y, 0.12));
  // At the end of the step (or past it) the prediction is the state itself.
  for (const double to_end_s : {0.0, -0.05}) {
    const LipPlaneStates& end = lip.Update(kinematics, Side::kLeft, 0.0, to_end_s);
    EXPECT_NEAR((end.x_pre - end.x).norm(), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace lipwalk::control
