#include "robot/robot_model.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "common/data_dir.h"
#include "common/error.h"

namespace lipwalk::robot {
namespace {

int RequireId(const mjModel* model, mjtObj type, const std::string& name, const std::string& path,
              const char* what) {
  const int id = mj_name2id(model, type, name.c_str());
  if (id < 0) {
    throw InputError("model file '" + path + "': missing " + what + " '" + name + "'");
  }
  return id;
}

// A hinge joint's addresses, range and stiffness (a passive joint: no actuator).
JointIndex HingeIndex(const mjModel* model, const std::string& name, const std::string& path) {
  JointIndex index;
  index.joint_id = RequireId(model, mjOBJ_JOINT, name, path, "joint");
  if (model->jnt_type[index.joint_id] != mjJNT_HINGE) {
    throw InputError("model file '" + path + "': joint '" + name + "' must be a hinge");
  }
  index.qpos_address = model->jnt_qposadr[index.joint_id];
  index.dof_address = model->jnt_dofadr[index.joint_id];
  index.position_min_rad = model->jnt_range[2 * index.joint_id];
  index.position_max_rad = model->jnt_range[2 * index.joint_id + 1];
  index.stiffness_Nm_per_rad = model->jnt_stiffness[index.joint_id];
  return index;
}

// A motor's hinge: the actuator of the same name, its gear, joint-side limits.
JointIndex MakeJointIndex(const mjModel* model, const std::string& name, const std::string& path) {
  JointIndex index = HingeIndex(model, name, path);
  index.actuator_id = RequireId(model, mjOBJ_ACTUATOR, name, path, "actuator");
  index.gear = model->actuator_gear[6 * index.actuator_id];
  index.torque_limit_Nm = index.gear * model->actuator_ctrlrange[2 * index.actuator_id + 1];
  const int numeric =
      RequireId(model, mjOBJ_NUMERIC, "velocity_limit:" + name, path, "custom numeric");
  index.velocity_limit_radps = model->numeric_data[model->numeric_adr[numeric]];
  if (!(index.velocity_limit_radps > 0.0) || !(index.torque_limit_Nm > 0.0)) {
    throw InputError("model file '" + path + "': joint '" + name +
                     "' needs a positive velocity limit and torque range");
  }
  return index;
}

}  // namespace

namespace {

// The names each robot's model file uses (digit_v3: the public model's).
struct RobotNames {
  std::array<const char*, kLegJointCount> leg;
  std::array<const char*, kArmJointCount> arm;
  std::array<const char*, kPassiveJointsPerLeg> passive;  // none: nullptr
  const char* leg_prefix[2];
  const char* arm_prefix[2];
  const char* sole_site[2];
  const char* foot_geom[2];
  const char* torso_site;
  const char* torso_body;
};

const RobotNames& NamesOf(RobotKind kind) {
  static const RobotNames digit_like{
      {"hip_roll", "hip_yaw", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"},
      {"shoulder_roll", "shoulder_pitch", "shoulder_yaw", "elbow"},
      {nullptr, nullptr, nullptr, nullptr, nullptr},
      {"left_", "right_"},
      {"left_", "right_"},
      {"left_foot_sole", "right_foot_sole"},
      {"left_foot_box", "right_foot_box"},
      "torso_imu",
      "torso"};
  static const RobotNames digit_v3{{"hip-roll", "hip-yaw", "hip-pitch", "knee", "toe-a", "toe-b"},
                                   {"shoulder-roll", "shoulder-pitch", "shoulder-yaw", "elbow"},
                                   {"shin", "tarsus", "toe-pitch", "toe-roll", "heel-spring"},
                                   {"left-leg/", "right-leg/"},
                                   {"left-arm/", "right-arm/"},
                                   {"left-foot-sole", "right-foot-sole"},
                                   {"left-foot", "right-foot"},
                                   "torso/base/frame",
                                   "torso/base"};
  return kind == RobotKind::kDigitV3 ? digit_v3 : digit_like;
}

void FindClosures(const mjModel* m, std::vector<LoopClosure>* closures, std::vector<Rod>* rods,
                  const std::string& path) {
  for (int eq = 0; eq < m->neq; ++eq) {
    if (m->eq_type[eq] != mjEQ_CONNECT) continue;
    LoopClosure closure;
    closure.equality_id = eq;
    closure.body1 = m->eq_obj1id[eq];
    closure.body2 = m->eq_obj2id[eq];
    for (int k = 0; k < 3; ++k) {
      closure.anchor1_B[k] = m->eq_data[mjNEQDATA * eq + k];
      closure.anchor2_B[k] = m->eq_data[mjNEQDATA * eq + 3 + k];
    }
    const int body = closure.body2;
    if (m->body_jntnum[body] != 1 || m->jnt_type[m->body_jntadr[body]] != mjJNT_BALL ||
        m->body_rootid[body] == body) {
      const char* name = mj_id2name(m, mjOBJ_EQUALITY, eq);
      throw InputError("model file '" + path + "': loop closure '" + (name ? name : "") +
                       "': body2 must be a rod on one ball joint");
    }
    Rod rod;
    rod.body_id = body;
    rod.qpos_address = m->jnt_qposadr[m->body_jntadr[body]];
    rod.dof_address = m->jnt_dofadr[m->body_jntadr[body]];
    rod.closure = static_cast<int>(closures->size());
    closures->push_back(closure);
    rods->push_back(rod);
  }
}

}  // namespace

std::string RobotModel::DefaultScenePath(RobotKind kind) {
  return (DataDir() / "models" / (kind == RobotKind::kDigitV3 ? "scene_digit_v3.xml" : "scene.xml"))
      .string();
}

RobotModel RobotModel::Load(const std::string& path, RobotKind expected) {
  RobotModel robot = Load(path);
  if (robot.kind() != expected) {
    throw InputError("model file '" + path + "' holds the robot " + RobotKindName(robot.kind()) +
                     ", not " + RobotKindName(expected) + " (the configuration's robot key)");
  }
  return robot;
}

RobotModel RobotModel::Load(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError("model file '" + path + "' does not exist (or is not a file)");
  }
  char error[1024] = "";
  mjModel* raw = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (raw == nullptr) {
    // MuJoCo's message spans lines; the user gets one.
    std::string message(error);
    for (char& c : message) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    throw InputError("model file '" + path + "' could not be loaded: " + message);
  }
  RobotModel robot;
  robot.model_.reset(raw);
  robot.path_ = path;
  const mjModel* m = raw;
  robot.kind_ = mj_name2id(m, mjOBJ_JOINT, "left-leg/hip-roll") >= 0 ? RobotKind::kDigitV3
                                                                     : RobotKind::kDigitLike;
  const RobotNames& names = NamesOf(robot.kind_);
  if (m->nu > static_cast<int>(robot.actuated_.size())) {
    throw InputError("model file '" + path + "': too many actuators");
  }
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int s = static_cast<int>(side);
    const std::string leg_prefix = names.leg_prefix[s];
    const std::string arm_prefix = names.arm_prefix[s];
    for (int j = 0; j < kLegJointCount; ++j) {
      robot.legs_[s][j] = MakeJointIndex(m, leg_prefix + names.leg[j], path);
      robot.actuated_[robot.legs_[s][j].actuator_id] = robot.legs_[s][j];
    }
    for (int j = 0; j < kArmJointCount; ++j) {
      robot.arms_[s][j] = MakeJointIndex(m, arm_prefix + names.arm[j], path);
      robot.actuated_[robot.arms_[s][j].actuator_id] = robot.arms_[s][j];
    }
    for (int j = 0; j < kPassiveJointsPerLeg; ++j) {
      if (names.passive[j] == nullptr) continue;
      JointIndex passive = HingeIndex(m, leg_prefix + names.passive[j], path);
      robot.passive_[kPassiveJointsPerLeg * s + j] = passive;
      ++robot.passive_count_;
      if (passive.stiffness_Nm_per_rad > 0.0) robot.springs_.push_back(passive);
    }
    robot.sole_sites_[s] = RequireId(m, mjOBJ_SITE, names.sole_site[s], path, "site");
    robot.foot_geoms_[s] = RequireId(m, mjOBJ_GEOM, names.foot_geom[s], path, "geom");
  }
  if (m->nu != 2 * (kLegJointCount + kArmJointCount)) {
    throw InputError("model file '" + path + "': expected 20 actuators, found " +
                     std::to_string(m->nu));
  }
  robot.torso_site_ = RequireId(m, mjOBJ_SITE, names.torso_site, path, "site");
  robot.torso_body_ = RequireId(m, mjOBJ_BODY, names.torso_body, path, "body");
  if (m->body_jntnum[robot.torso_body_] < 1 ||
      m->jnt_type[m->body_jntadr[robot.torso_body_]] != mjJNT_FREE ||
      m->jnt_qposadr[m->body_jntadr[robot.torso_body_]] != 0) {
    throw InputError("model file '" + path + "': the torso must carry the first, free joint");
  }
  FindClosures(m, &robot.closures_, &robot.rods_, path);
  robot.floor_geom_ = RequireId(m, mjOBJ_GEOM, "floor", path, "geom");
  robot.stand_key_ = RequireId(m, mjOBJ_KEY, "stand", path, "keyframe");
  for (int b = 0; b < m->nbody; ++b) robot.total_mass_kg_ += m->body_mass[b];
  // Which way each shoulder pitch swings its arm forward, from its axis in the stand pose: a
  // positive turn about an axis along -y (world) moves a hanging arm toward +x. Mirrored arms
  // (Digit v3) have opposite signs; digit_like's are both +1.
  {
    std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(m), mj_deleteData);
    if (!data) throw RunError("MuJoCo could not allocate mjData");
    mj_resetDataKeyframe(m, data.get(), robot.stand_key_);
    mj_kinematics(m, data.get());
    for (int s = 0; s < 2; ++s) {
      const double axis_y = data->xaxis[3 * robot.arms_[s][kShoulderPitch].joint_id + 1];
      robot.arm_forward_sign_[s] = axis_y <= 0.0 ? 1.0 : -1.0;
    }
  }
  return robot;
}

RobotData::RobotData(const RobotModel& model)
    : model_(&model.mj()), data_(mj_makeData(&model.mj())) {
  if (!data_) throw RunError("MuJoCo could not allocate mjData");
}

RobotData::RobotData(const RobotData& other)
    : model_(other.model_), data_(mj_copyData(nullptr, other.model_, other.data_.get())) {
  if (!data_) throw RunError("MuJoCo could not copy mjData");
}

void RobotData::ResetToStand(const RobotModel& model) {
  mj_resetDataKeyframe(&model.mj(), data_.get(), model.stand_key());
  mj_forward(&model.mj(), data_.get());
}

}  // namespace lipwalk::robot
