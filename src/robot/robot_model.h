#pragma once
// The robot model shared by the simulator and the controller: an immutable mjModel (loaded once,
// owned by RAII) plus the indices the controller needs, looked up by name once at load time so
// that nothing in the control tick searches strings.

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace lipwalk::robot {

enum class Side : int { kLeft = 0, kRight = 1 };
inline Side Other(Side side) { return side == Side::kLeft ? Side::kRight : Side::kLeft; }
inline const char* SideName(Side side) { return side == Side::kLeft ? "left" : "right"; }

// The robots lipwalk knows. digit_like: an open-chain stand-in (models/scene.xml), ankles driven
// directly. digit_v3: Agility's Digit v3 (models/scene_digit_v3.xml), closed chains (achilles and
// toe rods), shin and heel springs, the foot driven by two toe motors through rods.
enum class RobotKind : int { kDigitLike = 0, kDigitV3 };
inline constexpr std::array<const char*, 2> kRobotKindNames = {"digit_like", "digit_v3"};
inline const char* RobotKindName(RobotKind kind) { return kRobotKindNames[static_cast<int>(kind)]; }

// Leg motors in kinematic order, hip to foot. The last two drive the foot: digit_like's ankle
// pitch and roll joints; Digit v3's toe A and toe B motors (which pitch and roll the foot
// through the two toe rods, both moving for either).
enum LegJoint : int { kHipRoll = 0, kHipYaw, kHipPitch, kKnee, kFootMotorA, kFootMotorB };
inline constexpr int kLegJointCount = 6;
// Log-column and role names, the same for every robot (foot_a / foot_b: the two foot motors).
inline constexpr std::array<const char*, kLegJointCount> kLegJointNames = {
    "hip_roll", "hip_yaw", "hip_pitch", "knee", "foot_a", "foot_b"};

enum ArmJoint : int { kShoulderRoll = 0, kShoulderPitch, kShoulderYaw, kElbow };
inline constexpr int kArmJointCount = 4;
inline constexpr std::array<const char*, kArmJointCount> kArmJointNames = {
    "shoulder_roll", "shoulder_pitch", "shoulder_yaw", "elbow"};

// Digit v3's measured passive joints per leg, in the low-level API's order (left leg 0-4, right
// leg 5-9): what the encoders give besides the motors. digit_like has none.
enum PassiveJoint : int { kShin = 0, kTarsus, kToePitch, kToeRoll, kHeelSpring };
inline constexpr int kPassiveJointsPerLeg = 5;
inline constexpr int kMaxPassiveJoints = 2 * kPassiveJointsPerLeg;

// A `connect` loop closure: body1's anchor and body2's anchor (each in its body's frame) coincide.
struct LoopClosure {
  int equality_id = -1;
  int body1 = -1;
  int body2 = -1;
  double anchor1_B[3] = {0, 0, 0};
  double anchor2_B[3] = {0, 0, 0};
};

// A rod hanging on a ball joint whose far end closes a loop (body2 of a closure). Its ball angles
// are not measured on Digit: they follow from the closure (robot::PlaceRods).
struct Rod {
  int body_id = -1;
  int qpos_address = -1;  // the ball's quaternion (4)
  int dof_address = -1;   // the ball's angular velocity (3)
  int closure = -1;       // index into RobotModel::closures()
};

// Where one hinge joint lives in qpos, qvel and ctrl, and its limits.
struct JointIndex {
  int joint_id = -1;
  int qpos_address = -1;
  int dof_address = -1;
  int actuator_id = -1;
  double position_min_rad = 0.0;
  double position_max_rad = 0.0;
  double velocity_limit_radps = 0.0;
  double torque_limit_Nm = 0.0;       // joint side: the actuator's control range times its gear
  double gear = 1.0;                  // joint torque = gear * actuator control (1 on digit_like)
  double stiffness_Nm_per_rad = 0.0;  // a spring (Digit v3's shin and heel springs)
};

struct MjModelDeleter {
  void operator()(mjModel* model) const { mj_deleteModel(model); }
};
struct MjDataDeleter {
  void operator()(mjData* data) const { mj_deleteData(data); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

class RobotModel {
 public:
  // Loads an MJCF file (the scene, which includes the robot); the robot kind is told by its joint
  // names (digit_v3's are the public model's, "left-leg/hip-roll"). Throws lipwalk::InputError
  // naming the file and MuJoCo's message if it cannot be loaded or lacks a joint, site or key we
  // need, or if `expected` is given and the file holds the other robot.
  static RobotModel Load(const std::string& path);
  static RobotModel Load(const std::string& path, RobotKind expected);
  // The scene shipped with lipwalk for a robot (models/scene.xml, models/scene_digit_v3.xml).
  static std::string DefaultScenePath(RobotKind kind = RobotKind::kDigitLike);

  const mjModel& mj() const { return *model_; }
  mjModel& mutable_mj() { return *model_; }  // only for experiments that edit the world
  int nq() const { return model_->nq; }
  int nv() const { return model_->nv; }
  int nu() const { return model_->nu; }

  RobotKind kind() const { return kind_; }
  const JointIndex& leg(Side side, LegJoint joint) const {
    return legs_[static_cast<int>(side)][joint];
  }
  const JointIndex& arm(Side side, ArmJoint joint) const {
    return arms_[static_cast<int>(side)][joint];
  }
  // +1 if a positive shoulder pitch swings that arm forward (toward the torso's +x) in the
  // stand pose, -1 if backward.
  double arm_forward_sign(Side side) const { return arm_forward_sign_[static_cast<int>(side)]; }
  int sole_site(Side side) const { return sole_sites_[static_cast<int>(side)]; }
  int foot_geom(Side side) const { return foot_geoms_[static_cast<int>(side)]; }
  int torso_site() const { return torso_site_; }
  int torso_body() const { return torso_body_; }
  int floor_geom() const { return floor_geom_; }
  int stand_key() const { return stand_key_; }
  double total_mass_kg() const { return total_mass_kg_; }
  const std::string& path() const { return path_; }

  // Every actuated hinge joint, in actuator order (for PD loops over all joints).
  const JointIndex& actuated(int actuator_id) const { return actuated_[actuator_id]; }

  // Measured passive joints (Measurement::passive_*), index 5 * side + PassiveJoint; 0 on
  // digit_like.
  int passive_joint_count() const { return passive_count_; }
  const JointIndex& passive(int index) const { return passive_[index]; }
  const JointIndex& passive(Side side, PassiveJoint joint) const {
    return passive_[kPassiveJointsPerLeg * static_cast<int>(side) + joint];
  }
  // The springs among them (shin, heel spring): no motor drives them, the IK holds them still.
  const std::vector<JointIndex>& springs() const { return springs_; }
  const std::vector<LoopClosure>& closures() const { return closures_; }
  const std::vector<Rod>& rods() const { return rods_; }

 private:
  RobotModel() = default;
  MjModelPtr model_;
  std::string path_;
  RobotKind kind_ = RobotKind::kDigitLike;
  std::array<JointIndex, kMaxPassiveJoints> passive_{};
  std::array<double, 2> arm_forward_sign_{1.0, 1.0};
  int passive_count_ = 0;
  std::vector<JointIndex> springs_;
  std::vector<LoopClosure> closures_;
  std::vector<Rod> rods_;
  std::array<std::array<JointIndex, kLegJointCount>, 2> legs_{};
  std::array<std::array<JointIndex, kArmJointCount>, 2> arms_{};
  std::array<JointIndex, 32> actuated_{};
  std::array<int, 2> sole_sites_{-1, -1};
  std::array<int, 2> foot_geoms_{-1, -1};
  int torso_site_ = -1;
  int torso_body_ = -1;
  int floor_geom_ = -1;
  int stand_key_ = -1;
  double total_mass_kg_ = 0.0;
};

// An mjData for one model, owned by RAII. Copying makes an independent copy of the state.
class RobotData {
 public:
  explicit RobotData(const RobotModel& model);
  RobotData(const RobotData& other);
  RobotData& operator=(const RobotData&) = delete;
  RobotData(RobotData&&) noexcept = default;

  mjData& mj() { return *data_; }
  const mjData& mj() const { return *data_; }
  const mjModel& model() const { return *model_; }
  // Puts the state at the model's `stand` keyframe.
  void ResetToStand(const RobotModel& model);

 private:
  const mjModel* model_;
  MjDataPtr data_;
};

}  // namespace lipwalk::robot
