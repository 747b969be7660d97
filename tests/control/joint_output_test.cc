// The joint output stage: the limp stance ankle (exactly zero torque), the Kd ramp after
// touchdown, the swing-only feed-forward, limits and their counters, the Kd in the drives.

#include "control/joint_output.h"

#include <gtest/gtest.h>

#include <limits>

#include "control_testing.h"

namespace lipwalk::control {
namespace {

using robot::Side;
using testing::Model;

constexpr double kPeriod_s = 0.001;

struct Fixture {
  Fixture() : output(Model(), pd, kPeriod_s) {
    q = testing::StandingMeasurement().joint_position_rad;
    output.Reset(q);
  }
  int Leg(Side side, robot::LegJoint joint) const { return Model().leg(side, joint).actuator_id; }
  int Dof(int actuator) const { return Model().actuated(actuator).dof_address; }
  PdSettings pd;
  JointOutput output;
  JointVector q;
  JointVector qdot = JointVector::Constant(0.3);  // every joint moving: Kd acts everywhere
  Eigen::VectorXd qvel_desired = Eigen::VectorXd::Zero(Model().nv());
  Eigen::VectorXd feedforward = Eigen::VectorXd::Constant(Model().nv(), 0.7);
};

TEST(JointOutputTest, TheStanceAnkleGetsExactlyZeroTorqueWhileStepping) {
  Fixture f;
  for (Side stance : {Side::kLeft, Side::kRight}) {
    const TorqueCommand& torque =
        f.output.Torques(f.qvel_desired, f.q, f.qdot, f.feedforward, true, stance, 1.0);
    EXPECT_EQ(torque.torque_Nm(f.Leg(stance, robot::kFootMotorA)), 0.0);
    EXPECT_EQ(torque.torque_Nm(f.Leg(stance, robot::kFootMotorB)), 0.0);
    EXPECT_NE(torque.torque_Nm(f.Leg(robot::Other(stance), robot::kFootMotorA)), 0.0);
  }
  // Standing: both ankles are actuated.
  const TorqueCommand& torque =
      f.output.Torques(f.qvel_desired, f.q, f.qdot, f.feedforward, false, Side::kLeft, 1.0);
  EXPECT_NE(torque.torque_Nm(f.Leg(Side::kLeft, robot::kFootMotorA)), 0.0);
}

TEST(JointOutputTest, TheNewStanceLegsKdRampsInAfterTouchdown) {
  Fixture f;
  f.feedforward.setZero();
  const int knee = f.Leg(Side::kLeft, robot::kKnee);
  const double full = -f.pd.knee.kd_Nms_per_rad * f.qdot(knee);  // q = q_d: only the Kd term
  auto knee_torque = [&](double since_touchdown_s) {
    return f.output
        .Torques(f.qvel_desired, f.q, f.qdot, f.feedforward, true, Side::kLeft, since_touchdown_s)
        .torque_Nm(knee);
  };
  EXPECT_EQ(knee_torque(0.0), 0.0);
  EXPECT_NEAR(knee_torque(0.5 * f.pd.stance_kd_ramp_s), 0.5 * full, 1e-12);
  EXPECT_NEAR(knee_torque(f.pd.stance_kd_ramp_s), full, 1e-12);
  EXPECT_NEAR(knee_torque(1.0), full, 1e-12);
  // The swing leg is not ramped.
  const int swing_knee = f.Leg(Side::kRight, robot::kKnee);
  EXPECT_NEAR(f.output.Torques(f.qvel_desired, f.q, f.qdot, f.feedforward, true, Side::kLeft, 0.0)
                  .torque_Nm(swing_knee),
              -f.pd.knee.kd_Nms_per_rad * f.qdot(swing_knee), 1e-12);
}

// The stance knee's Kd is scaled (Digit v3's series shin spring), the stance hip's and the swing
// knee's are not.
TEST(JointOutputTest, TheStanceKneesKdIsScaledAndNothingElse) {
  PdSettings pd;
  pd.stance_knee_kd_scale = 0.3;
  JointOutput output(Model(), pd, kPeriod_s);
  const JointVector q = testing::StandingMeasurement().joint_position_rad;
  output.Reset(q);
  const JointVector qdot = JointVector::Constant(0.3);
  const Eigen::VectorXd qvel_desired = Eigen::VectorXd::Zero(Model().nv());
  const Eigen::VectorXd feedforward = Eigen::VectorXd::Zero(Model().nv());
  for (Side stance : {Side::kLeft, Side::kRight}) {
    const TorqueCommand& torque =
        output.Torques(qvel_desired, q, qdot, feedforward, true, stance, 1.0);
    auto tau = [&](Side side, robot::LegJoint joint) {
      return torque.torque_Nm(Model().leg(side, joint).actuator_id);
    };
    const double knee_kd = pd.knee.kd_Nms_per_rad;
    EXPECT_NEAR(tau(stance, robot::kKnee), -0.3 * knee_kd * 0.3, 1e-12);
    EXPECT_NEAR(tau(robot::Other(stance), robot::kKnee), -knee_kd * 0.3, 1e-12);
    EXPECT_NEAR(tau(stance, robot::kHipPitch), -pd.hip_pitch.kd_Nms_per_rad * 0.3, 1e-12);
  }
  // Standing: both knees get their whole Kd.
  const TorqueCommand& standing =
      output.Torques(qvel_desired, q, qdot, feedforward, false, Side::kLeft, 1.0);
  EXPECT_NEAR(standing.torque_Nm(Model().leg(Side::kLeft, robot::kKnee).actuator_id),
              -pd.knee.kd_Nms_per_rad * 0.3, 1e-12);
}

TEST(JointOutputTest, FeedForwardActsOnEveryJointButTheLimpStanceAnkle) {
  // The controller decides which joints get which feed-forward (the swing leg's inverse
  // dynamics, gravity on every motor); JointOutput adds it wherever a motor is not limp.
  Fixture f;
  f.qdot.setZero();
  const TorqueCommand& torque =
      f.output.Torques(f.qvel_desired, f.q, f.qdot, f.feedforward, true, Side::kLeft, 1.0);
  for (int j = 0; j < robot::kLegJointCount; ++j) {
    const auto joint = static_cast<robot::LegJoint>(j);
    EXPECT_NEAR(torque.torque_Nm(f.Leg(Side::kRight, joint)), 0.7, 1e-12) << j;
    const bool limp = j == robot::kFootMotorA || j == robot::kFootMotorB;
    EXPECT_NEAR(torque.torque_Nm(f.Leg(Side::kLeft, joint)), limp ? 0.0 : 0.7, 1e-12) << j;
  }
  for (int j = 0; j < robot::kArmJointCount; ++j) {
    const int a = Model().arm(Side::kLeft, static_cast<robot::ArmJoint>(j)).actuator_id;
    EXPECT_NEAR(torque.torque_Nm(a), 0.7, 1e-12) << j;
  }
}

TEST(JointOutputTest, TorquesStayWithinTheMotorLimitsAndSaturationsAreCounted) {
  Fixture f;
  JointVector far = f.q;
  far.array() += 0.4;  // a large position error on every joint
  f.output.Reset(far);
  const TorqueCommand& torque =
      f.output.Torques(f.qvel_desired, f.q, f.qdot, f.feedforward, false, Side::kLeft, 1.0);
  int saturated = 0;
  for (int a = 0; a < kActuatorCount; ++a) {
    const double limit = Model().actuated(a).torque_limit_Nm;
    EXPECT_LE(std::abs(torque.torque_Nm(a)), limit);
    if (std::abs(torque.torque_Nm(a)) == limit) ++saturated;
  }
  EXPECT_GT(saturated, 0);
  EXPECT_EQ(f.output.torque_saturations(), saturated);
}

TEST(JointOutputTest, TheReferenceIntegratesTheIkVelocityWithinItsBounds) {
  Fixture f;
  const int hip = f.Leg(Side::kRight, robot::kHipPitch);
  f.qvel_desired(f.Dof(hip)) = 2.0;
  f.output.IntegrateReference(f.qvel_desired, f.q, false, Side::kLeft);
  EXPECT_NEAR(f.output.reference_rad()(hip), f.q(hip) + kPeriod_s * 2.0, 1e-15);
  EXPECT_EQ(f.output.reference_clamps(), 0);
  // Far from the measurement: held at max_reference_offset_rad, counted.
  for (int tick = 0; tick < 1000; ++tick) {
    f.output.IntegrateReference(f.qvel_desired, f.q, false, Side::kLeft);
  }
  const robot::JointIndex& joint = Model().actuated(hip);
  EXPECT_LE(f.output.reference_rad()(hip), f.q(hip) + f.pd.max_reference_offset_rad + 1e-15);
  EXPECT_LE(f.output.reference_rad()(hip), joint.position_max_rad);
  EXPECT_GT(f.output.reference_clamps(), 0);
}

TEST(JointOutputTest, WhileSteppingTheStanceAnkleReferenceFollowsTheMeasurement) {
  Fixture f;
  const int ankle = f.Leg(Side::kLeft, robot::kFootMotorA);
  f.qvel_desired(f.Dof(ankle)) = 1.0;
  JointVector moved = f.q;
  moved(ankle) += 0.05;
  f.output.IntegrateReference(f.qvel_desired, moved, true, Side::kLeft);
  EXPECT_EQ(f.output.reference_rad()(ankle), moved(ankle));
}

TEST(JointOutputTest, MeasuredWhenLoadedHoldsTheFootMotorsWhileStanding) {
  Fixture f;
  f.pd.reference_integration = ReferenceIntegration::kMeasuredWhenLoaded;
  JointOutput output(Model(), f.pd, kPeriod_s);
  output.Reset(f.q);
  const int knee = f.Leg(Side::kLeft, robot::kKnee);
  const int foot = f.Leg(Side::kLeft, robot::kFootMotorA);
  const int swing_knee = f.Leg(Side::kRight, robot::kKnee);
  JointVector sagged = f.q;  // the measurement moved away from the reference on three joints
  for (int a : {knee, foot, swing_knee}) sagged(a) += 0.02;
  // Standing (both legs loaded): the legs follow the measurement, the foot motors keep their
  // reference, so their PD still holds the CoM over the feet.
  output.IntegrateReference(f.qvel_desired, sagged, false, Side::kLeft);
  EXPECT_EQ(output.reference_rad()(knee), sagged(knee));
  EXPECT_EQ(output.reference_rad()(foot), f.q(foot));
  EXPECT_EQ(output.reference_rad()(swing_knee), sagged(swing_knee));
  // Stepping on the left: the stance leg follows the measurement (its foot limp, in sync),
  // the swing leg keeps integrating its own reference.
  output.Reset(f.q);
  output.IntegrateReference(f.qvel_desired, sagged, true, Side::kLeft);
  EXPECT_EQ(output.reference_rad()(knee), sagged(knee));
  EXPECT_EQ(output.reference_rad()(foot), sagged(foot));
  EXPECT_EQ(output.reference_rad()(swing_knee), f.q(swing_knee));
}

TEST(JointOutputTest, DampingOpposesTheRateAndIgnoresANonFiniteOne) {
  Fixture f;
  JointVector qdot = JointVector::Constant(0.2);
  qdot(3) = std::numeric_limits<double>::quiet_NaN();
  const TorqueCommand& torque = f.output.DampingTorques(qdot);
  EXPECT_EQ(torque.torque_Nm(3), 0.0);
  EXPECT_DOUBLE_EQ(torque.torque_Nm(0), -f.pd.damping_mode_kd_Nms_per_rad * 0.2);
}

// With the Kd in the drives, the drive law at the controller's measured rates gives the same torque
// as the Kd in the controller, for every joint, stepping or standing, ramping in or not; the
// drive gets at most drive_kd_max of it and the rest stays in the torque.
TEST(JointOutputTest, DampingInTheDrivesIsTheSamePdAtTheMeasuredRate) {
  PdSettings in_controller;
  in_controller.stance_knee_kd_scale = 0.3;
  in_controller.knee.drive_kd_max_Nms_per_rad = 40.0;  // below the knee's Kd: split
  PdSettings in_drive = in_controller;
  in_drive.damping_in_drive = true;
  const JointVector q = testing::StandingMeasurement().joint_position_rad;
  JointVector qdot;
  Eigen::VectorXd qvel_desired = Eigen::VectorXd::Zero(Model().nv());
  for (int a = 0; a < kActuatorCount; ++a) {
    qdot(a) = 0.1 * (a % 5) - 0.2;
    qvel_desired(Model().actuated(a).dof_address) = 0.05 * (a % 3);
  }
  const Eigen::VectorXd feedforward = Eigen::VectorXd::Constant(Model().nv(), 0.7);
  for (const bool stepping : {false, true}) {
    for (const double since_touchdown_s : {0.005, 1.0}) {
      JointOutput reference(Model(), in_controller, kPeriod_s);
      JointOutput drive(Model(), in_drive, kPeriod_s);
      JointVector offset = q;
      offset.array() += 0.01;  // a small position error: Kp acts too, unsaturated
      reference.Reset(offset);
      drive.Reset(offset);
      const TorqueCommand& expected = reference.Torques(qvel_desired, q, qdot, feedforward,
                                                        stepping, Side::kLeft, since_touchdown_s);
      const TorqueCommand& command = drive.Torques(qvel_desired, q, qdot, feedforward, stepping,
                                                   Side::kLeft, since_touchdown_s);
      EXPECT_FALSE(expected.damping_commanded);
      EXPECT_TRUE(command.damping_commanded);
      ASSERT_EQ(reference.torque_saturations(), 0);
      for (int a = 0; a < kActuatorCount; ++a) {
        EXPECT_NEAR(command.DriveTorqueNm(a, qdot(a)), expected.torque_Nm(a), 1e-9) << a;
      }
      const int knee = Model().leg(Side::kRight, robot::kKnee).actuator_id;  // swing when stepping
      const int hip = Model().leg(Side::kRight, robot::kHipPitch).actuator_id;
      EXPECT_EQ(command.damping_Nms_per_rad(knee), 40.0);  // split: the rest in the torque
      EXPECT_EQ(command.damping_Nms_per_rad(hip), in_drive.hip_pitch.kd_Nms_per_rad);  // all
      EXPECT_EQ(command.velocity_target_radps(hip),
                qvel_desired(Model().actuated(hip).dof_address));
      if (stepping) {  // the limp stance ankle: nothing at all
        const int ankle = Model().leg(Side::kLeft, robot::kFootMotorA).actuator_id;
        EXPECT_EQ(command.torque_Nm(ankle), 0.0);
        EXPECT_EQ(command.damping_Nms_per_rad(ankle), 0.0);
      }
    }
  }
}

TEST(JointOutputTest, DampingModeInTheDrivesCommandsOnlyTheDamping) {
  PdSettings pd;
  pd.damping_in_drive = true;
  JointOutput output(Model(), pd, kPeriod_s);
  JointVector qdot = JointVector::Constant(0.2);
  qdot(3) = std::numeric_limits<double>::quiet_NaN();  // the drive damps on its own encoder
  const TorqueCommand& torque = output.DampingTorques(qdot);
  EXPECT_TRUE(torque.damping_commanded);
  EXPECT_TRUE((torque.torque_Nm.array() == 0.0).all());
  EXPECT_TRUE((torque.velocity_target_radps.array() == 0.0).all());
  EXPECT_TRUE((torque.damping_Nms_per_rad.array() == pd.damping_mode_kd_Nms_per_rad).all());
}

}  // namespace
}  // namespace lipwalk::control
