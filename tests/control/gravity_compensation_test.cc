// The gravity feed-forward alone (no PD) against the simulator: standing on both feet, the
// motors given only these torques must hold the pose far better than no torque at all, on both
// robots (digit_v3 through its rods and springs). And single support: the torques are zero on the
// limp stance foot motors.

#include "control/gravity_compensation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace lipwalk::control {
namespace {

using robot::RobotKind;
using robot::RobotModel;
using robot::Side;

// Largest motor-angle change (rad) after `duration_s` of simulation from the stand, with the
// motors given the feed-forward (recomputed each ms from the simulated state) or nothing.
double MotorDrift_rad(const RobotModel& model, bool feedforward, double duration_s) {
  robot::RobotData data(model);
  data.ResetToStand(model);
  robot::Kinematics kinematics(model);
  GravityCompensation gravity(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv());
  const mjModel& m = model.mj();
  mjData& d = data.mj();
  Eigen::VectorXd start = Eigen::Map<const Eigen::VectorXd>(d.qpos, model.nq());
  const int substeps = static_cast<int>(std::lround(0.001 / m.opt.timestep));
  for (int tick = 0; tick < static_cast<int>(duration_s / 0.001); ++tick) {
    kinematics.Update(Eigen::Map<const Eigen::VectorXd>(d.qpos, model.nq()),
                      Eigen::Map<const Eigen::VectorXd>(d.qvel, model.nv()));
    const Eigen::VectorXd& torque = gravity.Compute(kinematics, zero, true, Side::kLeft);
    for (int a = 0; a < model.nu(); ++a) {
      const robot::JointIndex& joint = model.actuated(a);
      const double tau = feedforward ? torque(joint.dof_address) : 0.0;
      d.ctrl[a] = std::clamp(tau, -joint.torque_limit_Nm, joint.torque_limit_Nm) / joint.gear;
    }
    for (int s = 0; s < substeps; ++s) mj_step(&m, &d);
  }
  double drift = 0.0;
  for (int a = 0; a < model.nu(); ++a) {
    const int address = model.actuated(a).qpos_address;
    drift = std::max(drift, std::abs(d.qpos[address] - start(address)));
  }
  return drift;
}

class GravityCompensationTest : public ::testing::TestWithParam<RobotKind> {};

TEST_P(GravityCompensationTest, HoldsTheStandFarBetterThanNoTorque) {
  const RobotModel model = RobotModel::Load(RobotModel::DefaultScenePath(GetParam()), GetParam());
  const double limp = MotorDrift_rad(model, false, 0.3);
  const double held = MotorDrift_rad(model, true, 0.3);
  EXPECT_GT(limp, 0.05);  // without torque the robot folds
  EXPECT_LT(held, 0.2 * limp) << "held " << held << " rad, limp " << limp << " rad";
}

TEST_P(GravityCompensationTest, SingleSupportLeavesTheStanceFootMotorsLimp) {
  const RobotModel model = RobotModel::Load(RobotModel::DefaultScenePath(GetParam()), GetParam());
  robot::RobotData data(model);
  data.ResetToStand(model);
  robot::Kinematics kinematics(model);
  kinematics.Update(Eigen::Map<const Eigen::VectorXd>(data.mj().qpos, model.nq()),
                    Eigen::VectorXd::Zero(model.nv()));
  GravityCompensation gravity(model);
  for (Side stance : {Side::kLeft, Side::kRight}) {
    const Eigen::VectorXd& torque =
        gravity.Compute(kinematics, Eigen::VectorXd::Zero(model.nv()), false, stance);
    EXPECT_EQ(torque(model.leg(stance, robot::kFootMotorA).dof_address), 0.0);
    EXPECT_EQ(torque(model.leg(stance, robot::kFootMotorB).dof_address), 0.0);
    // The stance knee carries the weight: the largest leg torque but the hip roll's.
    EXPECT_GT(std::abs(torque(model.leg(stance, robot::kKnee).dof_address)), 20.0);
    EXPECT_TRUE(torque.allFinite());
  }
}

INSTANTIATE_TEST_SUITE_P(BothRobots, GravityCompensationTest,
                         ::testing::Values(RobotKind::kDigitLike, RobotKind::kDigitV3),
                         [](const ::testing::TestParamInfo<RobotKind>& info) {
                           return std::string(robot::RobotKindName(info.param));
                         });

}  // namespace
}  // namespace lipwalk::control
