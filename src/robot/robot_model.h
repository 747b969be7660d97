#pragma once
// The robot model shared by the simulator and the controller: an immutable mjModel (loaded once,
// owned by RAII) plus the indices the controller needs, looked up by name once at load time so
// that nothing in the control tick searches strings.

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>

namespace lipwalk::robot {

enum class Side : int { kLeft = 0, kRight = 1 };
inline Side Other(Side side) { return side == Side::kLeft ? Side::kRight : Side::kLeft; }
inline const char* SideName(Side side) { return side == Side::kLeft ? "left" : "right"; }

// Leg joints in kinematic order, hip to foot.
enum LegJoint : int { kHipRoll = 0, kHipYaw, kHipPitch, kKnee, kAnklePitch, kAnkleRoll };
inline constexpr int kLegJointCount = 6;
inline constexpr std::array<const char*, kLegJointCount> kLegJointNames = {
    "hip_roll", "hip_yaw", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"};

enum ArmJoint : int { kShoulderRoll = 0, kShoulderPitch, kShoulderYaw, kElbow };
inline constexpr int kArmJointCount = 4;
inline constexpr std::array<const char*, kArmJointCount> kArmJointNames = {
    "shoulder_roll", "shoulder_pitch", "shoulder_yaw", "elbow"};

// Where one hinge joint lives in qpos, qvel and ctrl, and its limits.
struct JointIndex {
  int joint_id = -1;
  int qpos_address = -1;
  int dof_address = -1;
  int actuator_id = -1;
  double position_min_rad = 0.0;
  double position_max_rad = 0.0;
  double velocity_limit_radps = 0.0;
  double torque_limit_Nm = 0.0;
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
  // Loads an MJCF file (the scene, which includes the robot). Throws lipwalk::InputError naming
  // the file and MuJoCo's message if it cannot be loaded or lacks a joint, site or key we need.
  static RobotModel Load(const std::string& path);
  // The scene shipped with lipwalk (models/scene.xml in the source tree).
  static std::string DefaultScenePath();

  const mjModel& mj() const { return *model_; }
  mjModel& mutable_mj() { return *model_; }  // only for experiments that edit the world
  int nq() const { return model_->nq; }
  int nv() const { return model_->nv; }
  int nu() const { return model_->nu; }

  const JointIndex& leg(Side side, LegJoint joint) const {
    return legs_[static_cast<int>(side)][joint];
  }
  const JointIndex& arm(Side side, ArmJoint joint) const {
    return arms_[static_cast<int>(side)][joint];
  }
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

 private:
  RobotModel() = default;
  MjModelPtr model_;
  std::string path_;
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
