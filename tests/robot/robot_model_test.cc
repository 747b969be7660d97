#include "robot/robot_model.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "common/error.h"

namespace lipwalk::robot {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// The Digit v3 numbers of /work/shared/notes/digit-facts.md, per leg joint.
struct LegJointFacts {
  double torque_min_Nm;  // hip roll is given as a range, 113-127 Nm
  double torque_max_Nm;
  double velocity_limit_radps;
  double armature;
  double range_span_deg;  // the model re-zeroes some joints but keeps Digit's span
};
constexpr std::array<LegJointFacts, kLegJointCount> kLegFacts = {{
    {113.0, 127.0, 4.6, 0.174, 120.0},  // hip roll, +-60 deg
    {79.0, 79.0, 7.3, 0.068, 80.0},     // hip yaw, +-40 deg
    {217.0, 217.0, 8.5, 0.121, 150.0},  // hip pitch, -60 ... 90 deg
    {231.0, 231.0, 8.5, 0.121, 138.0},  // knee, -80 ... 58 deg
    {42.0, 42.0, 11.5, 0.036, 78.0},    // ankle pitch (toe motors; Digit toe pitch -44 ... 34)
    {42.0, 42.0, 11.5, 0.036, 70.0},    // ankle roll (toe motors; Digit toe roll -37 ... 33)
}};
struct ArmJointFacts {
  double torque_min_Nm;
  double torque_max_Nm;
  double velocity_limit_radps;
  double armature;
};
constexpr std::array<ArmJointFacts, kArmJointCount> kArmFacts = {{
    {113.0, 127.0, 4.6, 0.174},  // shoulder roll
    {113.0, 127.0, 4.6, 0.174},  // shoulder pitch
    {79.0, 79.0, 7.3, 0.068},    // shoulder yaw
    {113.0, 127.0, 4.6, 0.174},  // elbow
}};

constexpr double kTolerance = 1e-9;

const RobotModel& Model() {
  static const RobotModel model = RobotModel::Load(RobotModel::DefaultScenePath());
  return model;
}

std::string Name(const mjModel& m, mjtObj type, int id) {
  const char* name = mj_id2name(&m, type, id);
  return name == nullptr ? std::string() : std::string(name);
}

// A mirror in the sagittal plane (y -> -y) maps a rotation axis a (an axial vector) to
// (-a_x, a_y, -a_z).
Eigen::Vector3d MirrorAxis(const Eigen::Vector3d& axis) {
  return Eigen::Vector3d(-axis.x(), axis.y(), -axis.z());
}

Eigen::Vector3d JointAxis(const mjModel& m, int joint_id) {
  return Eigen::Map<const Eigen::Vector3d>(m.jnt_axis + 3 * joint_id);
}

// A file in the temporary directory, removed when the test ends.
class TempFile {
 public:
  TempFile(const std::string& stem, const std::string& contents)
      : path_(std::filesystem::temp_directory_path() /
              (stem + "_" + std::to_string(::getpid()) + ".xml")) {
    std::ofstream(path_) << contents;
  }
  ~TempFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

TEST(RobotModelTest, LoadsTheDefaultSceneWithTheExpectedDimensions) {
  const RobotModel& model = Model();
  EXPECT_EQ(model.nq(), 27);  // free joint (7) + 12 leg + 8 arm hinges
  EXPECT_EQ(model.nv(), 26);
  EXPECT_EQ(model.nu(), 20);
  EXPECT_EQ(model.path(), RobotModel::DefaultScenePath());
  EXPECT_EQ(Name(model.mj(), mjOBJ_BODY, model.torso_body()), "torso");
  EXPECT_EQ(Name(model.mj(), mjOBJ_SITE, model.torso_site()), "torso_imu");
  EXPECT_EQ(Name(model.mj(), mjOBJ_GEOM, model.floor_geom()), "floor");
  EXPECT_EQ(Name(model.mj(), mjOBJ_KEY, model.stand_key()), "stand");
  for (Side side : {Side::kLeft, Side::kRight}) {
    const std::string prefix = std::string(SideName(side)) + "_";
    EXPECT_EQ(Name(model.mj(), mjOBJ_SITE, model.sole_site(side)), prefix + "foot_sole");
    EXPECT_EQ(Name(model.mj(), mjOBJ_GEOM, model.foot_geom(side)), prefix + "foot_box");
  }
}

TEST(RobotModelTest, TotalMassIsDigits) {
  const RobotModel& model = Model();
  EXPECT_NEAR(model.total_mass_kg(), 47.9, 0.5);
  // Every kilogram is on the robot: the world body and the floor carry none, and the whole
  // robot hangs off the torso.
  const mjModel& m = model.mj();
  EXPECT_NEAR(m.body_subtreemass[model.torso_body()], model.total_mass_kg(), kTolerance);
  EXPECT_NEAR(m.body_subtreemass[0], model.total_mass_kg(), kTolerance);
}

TEST(RobotModelTest, LegJointLimitsAndArmatureMatchTheFactsSheet) {
  const RobotModel& model = Model();
  const mjModel& m = model.mj();
  for (Side side : {Side::kLeft, Side::kRight}) {
    for (int j = 0; j < kLegJointCount; ++j) {
      const JointIndex& joint = model.leg(side, static_cast<LegJoint>(j));
      const LegJointFacts& facts = kLegFacts[j];
      static const char* const kDigitLikeNames[kLegJointCount] = {
          "hip_roll", "hip_yaw", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"};
      const std::string label = std::string(SideName(side)) + "_" + kDigitLikeNames[j];
      EXPECT_EQ(Name(m, mjOBJ_JOINT, joint.joint_id), label);
      EXPECT_GE(joint.torque_limit_Nm, facts.torque_min_Nm) << label;
      EXPECT_LE(joint.torque_limit_Nm, facts.torque_max_Nm) << label;
      EXPECT_NEAR(joint.velocity_limit_radps, facts.velocity_limit_radps, kTolerance) << label;
      EXPECT_NEAR(m.dof_armature[joint.dof_address], facts.armature, kTolerance) << label;
      EXPECT_NEAR((joint.position_max_rad - joint.position_min_rad) / kDegToRad,
                  facts.range_span_deg, 1e-6)
          << label;
      EXPECT_NEAR(m.dof_damping[joint.dof_address], 1.0, kTolerance) << label;
    }
  }
}

TEST(RobotModelTest, ArmJointLimitsAndArmatureMatchTheFactsSheet) {
  const RobotModel& model = Model();
  const mjModel& m = model.mj();
  for (Side side : {Side::kLeft, Side::kRight}) {
    for (int j = 0; j < kArmJointCount; ++j) {
      const JointIndex& joint = model.arm(side, static_cast<ArmJoint>(j));
      const ArmJointFacts& facts = kArmFacts[j];
      const std::string label = std::string(SideName(side)) + "_" + kArmJointNames[j];
      EXPECT_EQ(Name(m, mjOBJ_JOINT, joint.joint_id), label);
      EXPECT_GE(joint.torque_limit_Nm, facts.torque_min_Nm) << label;
      EXPECT_LE(joint.torque_limit_Nm, facts.torque_max_Nm) << label;
      EXPECT_NEAR(joint.velocity_limit_radps, facts.velocity_limit_radps, kTolerance) << label;
      EXPECT_NEAR(m.dof_armature[joint.dof_address], facts.armature, kTolerance) << label;
      EXPECT_NEAR(m.dof_damping[joint.dof_address], 2.0, kTolerance) << label;
    }
  }
}

TEST(RobotModelTest, HipRangesAreDigits) {
  const RobotModel& model = Model();
  for (Side side : {Side::kLeft, Side::kRight}) {
    const JointIndex& roll = model.leg(side, kHipRoll);
    const JointIndex& yaw = model.leg(side, kHipYaw);
    const JointIndex& pitch = model.leg(side, kHipPitch);
    EXPECT_NEAR(roll.position_min_rad, -60.0 * kDegToRad, 1e-9);
    EXPECT_NEAR(roll.position_max_rad, 60.0 * kDegToRad, 1e-9);
    EXPECT_NEAR(yaw.position_min_rad, -40.0 * kDegToRad, 1e-9);
    EXPECT_NEAR(yaw.position_max_rad, 40.0 * kDegToRad, 1e-9);
    EXPECT_NEAR(pitch.position_min_rad, -60.0 * kDegToRad, 1e-9);
    EXPECT_NEAR(pitch.position_max_rad, 90.0 * kDegToRad, 1e-9);
  }
}

// The torque limit the controller reads is only the joint torque if the actuator is a plain,
// symmetric, unit-gear motor on that very joint.
TEST(RobotModelTest, ActuatorsAreSymmetricUnitGearMotorsOnTheirJoints) {
  const RobotModel& model = Model();
  const mjModel& m = model.mj();
  for (int a = 0; a < m.nu; ++a) {
    const JointIndex& joint = model.actuated(a);
    const std::string label = Name(m, mjOBJ_ACTUATOR, a);
    EXPECT_EQ(joint.actuator_id, a) << label;
    EXPECT_EQ(m.actuator_trntype[a], mjTRN_JOINT) << label;
    EXPECT_EQ(m.actuator_trnid[2 * a], joint.joint_id) << label;
    EXPECT_EQ(Name(m, mjOBJ_JOINT, joint.joint_id), label);
    EXPECT_EQ(m.actuator_gear[6 * a], 1.0) << label;
    EXPECT_EQ(m.actuator_gainprm[mjNGAIN * a], 1.0) << label;
    EXPECT_EQ(m.actuator_ctrllimited[a], 1) << label;
    EXPECT_EQ(m.actuator_ctrlrange[2 * a], -m.actuator_ctrlrange[2 * a + 1]) << label;
    EXPECT_EQ(m.jnt_limited[joint.joint_id], 1) << label;
  }
}

TEST(RobotModelTest, StandingKeyframeHasDigitsCoMHeight) {
  const RobotModel& model = Model();
  RobotData data(model);
  data.ResetToStand(model);
  const double com_z_m = data.mj().subtree_com[3 * model.torso_body() + 2];
  EXPECT_NEAR(com_z_m, 0.95, 0.015);
  // Every joint of the key is inside its range.
  const mjModel& m = model.mj();
  for (int a = 0; a < m.nu; ++a) {
    const JointIndex& joint = model.actuated(a);
    const double q = data.mj().qpos[joint.qpos_address];
    EXPECT_GE(q, joint.position_min_rad) << Name(m, mjOBJ_JOINT, joint.joint_id);
    EXPECT_LE(q, joint.position_max_rad) << Name(m, mjOBJ_JOINT, joint.joint_id);
  }
}

TEST(RobotModelTest, BothSolesRestFlatOnTheFloorAtTheStandingKey) {
  const RobotModel& model = Model();
  RobotData data(model);
  data.ResetToStand(model);
  const mjModel& m = model.mj();
  const mjData& d = data.mj();
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int site = model.sole_site(side);
    EXPECT_NEAR(d.site_xpos[3 * site + 2], 0.0, 0.002) << SideName(side);
    // The four bottom corners of the foot box: all on the floor, so the foot is level.
    const int geom = model.foot_geom(side);
    ASSERT_EQ(m.geom_type[geom], mjGEOM_BOX);
    const Eigen::Map<const Eigen::Vector3d> center(d.geom_xpos + 3 * geom);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(d.geom_xmat +
                                                                                  9 * geom);
    const Eigen::Map<const Eigen::Vector3d> half_size(m.geom_size + 3 * geom);
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        const Eigen::Vector3d corner_local(sx * half_size.x(), sy * half_size.y(), -half_size.z());
        const Eigen::Vector3d corner_W = center + rotation * corner_local;
        EXPECT_NEAR(corner_W.z(), 0.0, 0.002) << SideName(side);
      }
    }
    // The sole site is on the bottom face of the box (it is the contact point the IK tracks).
    const Eigen::Vector3d sole_local =
        rotation.transpose() * (Eigen::Map<const Eigen::Vector3d>(d.site_xpos + 3 * site) - center);
    EXPECT_NEAR(sole_local.z(), -half_size.z(), 1e-9) << SideName(side);
  }
}

TEST(RobotModelTest, StandingPoseIsMirrorSymmetric) {
  const RobotModel& model = Model();
  RobotData data(model);
  data.ResetToStand(model);
  const mjModel& m = model.mj();
  const mjData& d = data.mj();
  const Eigen::Map<const Eigen::Vector3d> left(d.site_xpos + 3 * model.sole_site(Side::kLeft));
  const Eigen::Map<const Eigen::Vector3d> right(d.site_xpos + 3 * model.sole_site(Side::kRight));
  EXPECT_GT(left.y(), 0.05);  // the left foot is on the left, +y
  EXPECT_NEAR(left.y(), -right.y(), kTolerance);
  EXPECT_NEAR(left.x(), right.x(), kTolerance);
  EXPECT_NEAR(left.z(), right.z(), kTolerance);
  EXPECT_NEAR(d.subtree_com[3 * model.torso_body() + 1], 0.0, kTolerance);
  // Every left body has a right twin of the same mass at the mirrored place.
  int twins = 0;
  for (int b = 1; b < m.nbody; ++b) {
    const std::string name = Name(m, mjOBJ_BODY, b);
    if (name.rfind("left_", 0) != 0) continue;
    const int twin = mj_name2id(&m, mjOBJ_BODY, ("right_" + name.substr(5)).c_str());
    ASSERT_GE(twin, 0) << name;
    ++twins;
    EXPECT_NEAR(m.body_mass[b], m.body_mass[twin], kTolerance) << name;
    EXPECT_NEAR(d.xipos[3 * b], d.xipos[3 * twin], kTolerance) << name;
    EXPECT_NEAR(d.xipos[3 * b + 1], -d.xipos[3 * twin + 1], kTolerance) << name;
    EXPECT_NEAR(d.xipos[3 * b + 2], d.xipos[3 * twin + 2], kTolerance) << name;
  }
  // One body per arm joint and five leg links (the foot carries both ankle joints).
  EXPECT_EQ(twins, (kLegJointCount - 1) + kArmJointCount);
}

// Mirrored joints: if the right axis is the mirror of the left one, the ranges are equal; if it
// is the opposite (the model keeps +x roll and +z yaw axes on both sides), the right range is the
// left one negated. The standing key follows the same rule.
TEST(RobotModelTest, JointAxesRangesAndStandingKeyMirrorLeftToRight) {
  const RobotModel& model = Model();
  RobotData data(model);
  data.ResetToStand(model);
  const mjModel& m = model.mj();
  auto check = [&](const JointIndex& left, const JointIndex& right, const std::string& label) {
    const Eigen::Vector3d mirrored = MirrorAxis(JointAxis(m, left.joint_id));
    const double sign = mirrored.dot(JointAxis(m, right.joint_id));
    ASSERT_NEAR(std::abs(sign), 1.0, kTolerance) << label;
    const double min_from_left = sign > 0 ? left.position_min_rad : -left.position_max_rad;
    const double max_from_left = sign > 0 ? left.position_max_rad : -left.position_min_rad;
    EXPECT_NEAR(right.position_min_rad, min_from_left, kTolerance) << label;
    EXPECT_NEAR(right.position_max_rad, max_from_left, kTolerance) << label;
    EXPECT_NEAR(data.mj().qpos[right.qpos_address], sign * data.mj().qpos[left.qpos_address],
                kTolerance)
        << label;
    EXPECT_EQ(left.torque_limit_Nm, right.torque_limit_Nm) << label;
    EXPECT_EQ(left.velocity_limit_radps, right.velocity_limit_radps) << label;
  };
  for (int j = 0; j < kLegJointCount; ++j) {
    check(model.leg(Side::kLeft, static_cast<LegJoint>(j)),
          model.leg(Side::kRight, static_cast<LegJoint>(j)), kLegJointNames[j]);
  }
  for (int j = 0; j < kArmJointCount; ++j) {
    check(model.arm(Side::kLeft, static_cast<ArmJoint>(j)),
          model.arm(Side::kRight, static_cast<ArmJoint>(j)), kArmJointNames[j]);
  }
}

TEST(RobotModelTest, AMissingFileIsAnInputErrorNamingIt) {
  const std::string path = "/nonexistent/lipwalk/no_such_scene.xml";
  try {
    RobotModel::Load(path);
    FAIL() << "loading a missing file did not throw";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
}

TEST(RobotModelTest, MalformedXmlIsAnInputErrorNamingTheFile) {
  const TempFile file("lipwalk_malformed", "<mujoco><worldbody><body></mujoco>");
  try {
    RobotModel::Load(file.path());
    FAIL() << "loading malformed XML did not throw";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(file.path()), std::string::npos) << error.what();
  }
}

TEST(RobotModelTest, AModelMissingAJointIsAnInputErrorNamingTheJoint) {
  // Has the first leg joint the loader asks for (left_hip_roll, with its actuator and velocity
  // limit) but not the second, so the error must name exactly left_hip_yaw.
  const TempFile file("lipwalk_missing_joint", R"(
<mujoco model="missing_joint">
  <worldbody>
    <body name="torso">
      <freejoint name="base"/>
      <geom type="sphere" size="0.1" mass="10"/>
      <body name="left_hip_roll_link">
        <joint name="left_hip_roll" axis="1 0 0" limited="true" range="-1 1"/>
        <geom type="sphere" size="0.05" mass="1"/>
      </body>
    </body>
  </worldbody>
  <custom>
    <numeric name="velocity_limit:left_hip_roll" data="4.6"/>
  </custom>
  <actuator>
    <motor name="left_hip_roll" joint="left_hip_roll" ctrllimited="true" ctrlrange="-100 100"/>
  </actuator>
</mujoco>
)");
  try {
    RobotModel::Load(file.path());
    FAIL() << "a model without left_hip_yaw loaded";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("'left_hip_yaw'"), std::string::npos) << message;
    EXPECT_NE(message.find("joint"), std::string::npos) << message;
    EXPECT_NE(message.find(file.path()), std::string::npos) << message;
  }
}

TEST(RobotDataTest, CopiesAreIndependentStates) {
  const RobotModel& model = Model();
  RobotData original(model);
  original.ResetToStand(model);
  RobotData copy(original);
  EXPECT_NE(&copy.mj(), &original.mj());
  EXPECT_EQ(copy.mj().qpos[2], original.mj().qpos[2]);
  copy.mj().qpos[2] += 0.1;
  EXPECT_NE(copy.mj().qpos[2], original.mj().qpos[2]);
}

}  // namespace
}  // namespace lipwalk::robot

namespace lipwalk::robot {
namespace {

// arm_forward_sign against forward kinematics: from the stand pose, turning each shoulder pitch
// by +0.2 x its sign moves that arm's elbow forward (torso +x), by -0.2 x its sign backward; on
// both robots, whose arms are built differently (digit_like: parallel axes, Digit v3: mirrored).
TEST(RobotModelTest, ArmForwardSignMovesTheElbowForward) {
  for (RobotKind kind : {RobotKind::kDigitLike, RobotKind::kDigitV3}) {
    const RobotModel model = RobotModel::Load(RobotModel::DefaultScenePath(kind), kind);
    const mjModel* m = &model.mj();
    std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(m), mj_deleteData);
    for (Side side : {Side::kLeft, Side::kRight}) {
      const JointIndex& pitch = model.arm(side, kShoulderPitch);
      const int elbow_body = m->jnt_bodyid[model.arm(side, kElbow).joint_id];
      const auto elbow_x = [&](double turn_rad) {
        mj_resetDataKeyframe(m, data.get(), model.stand_key());
        data->qpos[pitch.qpos_address] += turn_rad;
        mj_kinematics(m, data.get());
        return data->xpos[3 * elbow_body];
      };
      const double sign = model.arm_forward_sign(side);
      EXPECT_EQ(std::abs(sign), 1.0);
      EXPECT_GT(elbow_x(0.2 * sign), elbow_x(0.0) + 0.01) << model.path() << " side " << int(side);
      EXPECT_LT(elbow_x(-0.2 * sign), elbow_x(0.0) - 0.01) << model.path() << " side " << int(side);
    }
    if (kind == RobotKind::kDigitV3) {
      EXPECT_EQ(model.arm_forward_sign(Side::kLeft), -model.arm_forward_sign(Side::kRight));
    } else {
      EXPECT_EQ(model.arm_forward_sign(Side::kLeft), model.arm_forward_sign(Side::kRight));
    }
  }
}

}  // namespace
}  // namespace lipwalk::robot
