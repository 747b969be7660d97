#include "robot/robot_model.h"

#include <cmath>
#include <filesystem>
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

JointIndex MakeJointIndex(const mjModel* model, const std::string& name, const std::string& path) {
  JointIndex index;
  index.joint_id = RequireId(model, mjOBJ_JOINT, name, path, "joint");
  if (model->jnt_type[index.joint_id] != mjJNT_HINGE) {
    throw InputError("model file '" + path + "': joint '" + name + "' must be a hinge");
  }
  index.qpos_address = model->jnt_qposadr[index.joint_id];
  index.dof_address = model->jnt_dofadr[index.joint_id];
  index.actuator_id = RequireId(model, mjOBJ_ACTUATOR, name, path, "actuator");
  index.position_min_rad = model->jnt_range[2 * index.joint_id];
  index.position_max_rad = model->jnt_range[2 * index.joint_id + 1];
  index.torque_limit_Nm = model->actuator_ctrlrange[2 * index.actuator_id + 1];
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

std::string RobotModel::DefaultScenePath() { return (DataDir() / "models" / "scene.xml").string(); }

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
  if (m->nu > static_cast<int>(robot.actuated_.size())) {
    throw InputError("model file '" + path + "': too many actuators");
  }
  for (Side side : {Side::kLeft, Side::kRight}) {
    const std::string prefix = std::string(SideName(side)) + "_";
    const int s = static_cast<int>(side);
    for (int j = 0; j < kLegJointCount; ++j) {
      robot.legs_[s][j] = MakeJointIndex(m, prefix + kLegJointNames[j], path);
      robot.actuated_[robot.legs_[s][j].actuator_id] = robot.legs_[s][j];
    }
    for (int j = 0; j < kArmJointCount; ++j) {
      robot.arms_[s][j] = MakeJointIndex(m, prefix + kArmJointNames[j], path);
      robot.actuated_[robot.arms_[s][j].actuator_id] = robot.arms_[s][j];
    }
    robot.sole_sites_[s] = RequireId(m, mjOBJ_SITE, prefix + "foot_sole", path, "site");
    robot.foot_geoms_[s] = RequireId(m, mjOBJ_GEOM, prefix + "foot_box", path, "geom");
  }
  if (m->nu != 2 * (kLegJointCount + kArmJointCount)) {
    throw InputError("model file '" + path + "': expected 20 actuators, found " +
                     std::to_string(m->nu));
  }
  robot.torso_site_ = RequireId(m, mjOBJ_SITE, "torso_imu", path, "site");
  robot.torso_body_ = RequireId(m, mjOBJ_BODY, "torso", path, "body");
  if (m->body_jntnum[robot.torso_body_] < 1 ||
      m->jnt_type[m->body_jntadr[robot.torso_body_]] != mjJNT_FREE ||
      m->jnt_qposadr[m->body_jntadr[robot.torso_body_]] != 0) {
    throw InputError("model file '" + path + "': the torso must carry the first, free joint");
  }
  robot.floor_geom_ = RequireId(m, mjOBJ_GEOM, "floor", path, "geom");
  robot.stand_key_ = RequireId(m, mjOBJ_KEY, "stand", path, "keyframe");
  for (int b = 0; b < m->nbody; ++b) robot.total_mass_kg_ += m->body_mass[b];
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
