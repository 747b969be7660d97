// The maps between the low-level API's order and the model's: round trips for any valid table,
// the named map of lipwalk's Digit v3 model, and the errors of bad tables and foreign models.

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "common/error.h"
#include "hardware/llapi_maps.h"
#include "robot/robot_model.h"

namespace lipwalk::hardware {
namespace {

template <std::size_t N>
std::array<ChannelMap, N> RandomTable(std::mt19937_64& rng) {
  std::array<int, N> order{};
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::uniform_real_distribution<double> offset(-1.0, 1.0);
  std::bernoulli_distribution flip(0.5);
  std::array<ChannelMap, N> table{};
  for (std::size_t i = 0; i < N; ++i) {
    table[i] = ChannelMap{order[i], flip(rng) ? -1.0 : 1.0, offset(rng)};
  }
  return table;
}

TEST(LlapiMapsTest, AnyValidTableRoundTripsPositionsRatesAndTorques) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    const LlapiMaps maps(RandomTable<kLlapiMotorCount>(rng), RandomTable<kLlapiJointCount>(rng),
                         "test");
    double motors[kLlapiMotorCount];
    double joints[kLlapiJointCount];
    for (double& x : motors) x = value(rng);
    for (double& x : joints) x = value(rng);
    control::JointVector q, rate;
    control::PassiveVector p;
    maps.MotorPositionsToModel(motors, &q);
    maps.MotorRatesToModel(motors, &rate);
    maps.JointPositionsToModel(joints, &p);
    double back[kLlapiMotorCount];
    double back_rate[kLlapiMotorCount];
    double back_joints[kLlapiJointCount];
    maps.MotorPositionsToLlapi(q, back);
    maps.MotorRatesToLlapi(rate, back_rate);
    maps.JointPositionsToLlapi(p, back_joints);
    for (int i = 0; i < kLlapiMotorCount; ++i) {
      EXPECT_NEAR(back[i], motors[i], 1e-12) << "motor " << i;
      EXPECT_DOUBLE_EQ(back_rate[i], motors[i]) << "motor " << i;
      // Each channel lands on its own model index with its sign and offset.
      const ChannelMap& m = maps.motors()[i];
      EXPECT_DOUBLE_EQ(q(m.model_index), m.sign * motors[i] + m.offset_rad);
    }
    for (int j = 0; j < kLlapiJointCount; ++j) {
      EXPECT_NEAR(back_joints[j], joints[j], 1e-12) << "joint " << j;
    }
  }
}

TEST(LlapiMapsTest, DigitV3ModelIsInTheApisOrderSoItsNamedMapIsTheIdentity) {
  const robot::RobotModel model = robot::RobotModel::Load(
      robot::RobotModel::DefaultScenePath(robot::RobotKind::kDigitV3), robot::RobotKind::kDigitV3);
  const LlapiMaps maps = LlapiMaps::ForModel(model);
  EXPECT_TRUE(maps.identity());
  for (int i = 0; i < kLlapiMotorCount; ++i) {
    EXPECT_EQ(
        mj_id2name(&model.mj(), mjOBJ_JOINT, model.actuated(maps.motors()[i].model_index).joint_id),
        std::string(LlapiMotorNames()[i].mjcf));
  }
  for (int j = 0; j < kLlapiJointCount; ++j) {
    EXPECT_EQ(
        mj_id2name(&model.mj(), mjOBJ_JOINT, model.passive(maps.joints()[j].model_index).joint_id),
        std::string(LlapiJointNames()[j].mjcf));
  }
}

TEST(LlapiMapsTest, AModelWithoutDigitsJointsIsRejectedByName) {
  const robot::RobotModel model =
      robot::RobotModel::Load(robot::RobotModel::DefaultScenePath(robot::RobotKind::kDigitLike));
  try {
    LlapiMaps::ForModel(model);
    FAIL() << "digit_like has no LLAPI joints";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(model.path()), std::string::npos) << message;
    EXPECT_NE(message.find("digit_v3"), std::string::npos) << message;
  }
}

TEST(LlapiMapsTest, BadTablesAreRejectedNamingTheEntry) {
  std::mt19937_64 rng(7);
  LlapiMaps::MotorTable motors = RandomTable<kLlapiMotorCount>(rng);
  const LlapiMaps::JointTable joints = RandomTable<kLlapiJointCount>(rng);
  LlapiMaps::MotorTable twice = motors;
  twice[3].model_index = twice[4].model_index;
  EXPECT_THROW(LlapiMaps(twice, joints, "t"), InputError);
  LlapiMaps::MotorTable out_of_range = motors;
  out_of_range[0].model_index = 20;
  EXPECT_THROW(LlapiMaps(out_of_range, joints, "t"), InputError);
  LlapiMaps::MotorTable bad_sign = motors;
  bad_sign[5].sign = 0.5;
  try {
    LlapiMaps(bad_sign, joints, "maps.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("maps.yaml: LLAPI motor 5"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace lipwalk::hardware
