#include "hardware/llapi_maps.h"

#include <cmath>
#include <string>

#include <mujoco/mujoco.h>

#include "common/error.h"

namespace lipwalk::hardware {
namespace {

template <std::size_t N>
void CheckTable(const std::array<ChannelMap, N>& table, int model_count, const char* what,
                const std::string& source) {
  std::array<bool, N> used{};
  for (std::size_t i = 0; i < N; ++i) {
    const ChannelMap& entry = table[i];
    const std::string where = source + ": " + what + " " + std::to_string(i);
    if (entry.model_index < 0 || entry.model_index >= model_count) {
      throw InputError(where + ": model index " + std::to_string(entry.model_index) +
                       " outside [0, " + std::to_string(model_count - 1) + "]");
    }
    if (used[entry.model_index]) {
      throw InputError(where + ": model index " + std::to_string(entry.model_index) +
                       " is mapped twice");
    }
    used[entry.model_index] = true;
    if (entry.sign != 1.0 && entry.sign != -1.0) {
      throw InputError(where + ": sign " + std::to_string(entry.sign) + " is not +1 or -1");
    }
    if (!std::isfinite(entry.offset_rad)) throw InputError(where + ": offset is not finite");
  }
}

std::string JointName(const robot::RobotModel& model, int joint_id) {
  const char* name = mj_id2name(&model.mj(), mjOBJ_JOINT, joint_id);
  return name == nullptr ? std::string() : std::string(name);
}

}  // namespace

LlapiMaps::LlapiMaps(const MotorTable& motors, const JointTable& joints, const std::string& source)
    : motors_(motors), joints_(joints) {
  CheckTable(motors_, control::kActuatorCount, "LLAPI motor", source);
  CheckTable(joints_, control::kPassiveJointCount, "LLAPI joint", source);
}

LlapiMaps LlapiMaps::ForModel(const robot::RobotModel& model) {
  MotorTable motors{};
  JointTable joints{};
  const std::string source = "model file '" + model.path() + "'";
  for (int i = 0; i < kLlapiMotorCount; ++i) {
    const LlapiChannelName& name = LlapiMotorNames()[i];
    for (int a = 0; a < control::kActuatorCount && a < model.nu(); ++a) {
      if (JointName(model, model.actuated(a).joint_id) == name.mjcf) motors[i].model_index = a;
    }
    if (motors[i].model_index < 0) {
      throw InputError(source + ": no actuated joint '" + name.mjcf +
                       "' for the low-level API's motor " + std::to_string(i) + " (" + name.llapi +
                       "); the low-level API is Digit v3's (robot: digit_v3)");
    }
  }
  for (int j = 0; j < kLlapiJointCount; ++j) {
    const LlapiChannelName& name = LlapiJointNames()[j];
    for (int p = 0; p < model.passive_joint_count(); ++p) {
      if (JointName(model, model.passive(p).joint_id) == name.mjcf) joints[j].model_index = p;
    }
    if (joints[j].model_index < 0) {
      throw InputError(source + ": no passive joint '" + name.mjcf +
                       "' for the low-level API's joint " + std::to_string(j) + " (" + name.llapi +
                       "); the low-level API is Digit v3's (robot: digit_v3)");
    }
  }
  return LlapiMaps(motors, joints, source);
}

bool LlapiMaps::identity() const {
  for (int i = 0; i < kLlapiMotorCount; ++i) {
    const ChannelMap& m = motors_[i];
    if (m.model_index != i || m.sign != 1.0 || m.offset_rad != 0.0) return false;
  }
  for (int j = 0; j < kLlapiJointCount; ++j) {
    const ChannelMap& m = joints_[j];
    if (m.model_index != j || m.sign != 1.0 || m.offset_rad != 0.0) return false;
  }
  return true;
}

void LlapiMaps::MotorPositionsToModel(const double* llapi, control::JointVector* model) const {
  for (int i = 0; i < kLlapiMotorCount; ++i) {
    const ChannelMap& m = motors_[i];
    (*model)(m.model_index) = m.sign * llapi[i] + m.offset_rad;
  }
}

void LlapiMaps::MotorRatesToModel(const double* llapi, control::JointVector* model) const {
  for (int i = 0; i < kLlapiMotorCount; ++i) {
    (*model)(motors_[i].model_index) = motors_[i].sign * llapi[i];
  }
}

void LlapiMaps::JointPositionsToModel(const double* llapi, control::PassiveVector* model) const {
  for (int j = 0; j < kLlapiJointCount; ++j) {
    const ChannelMap& m = joints_[j];
    (*model)(m.model_index) = m.sign * llapi[j] + m.offset_rad;
  }
}

void LlapiMaps::JointRatesToModel(const double* llapi, control::PassiveVector* model) const {
  for (int j = 0; j < kLlapiJointCount; ++j) {
    (*model)(joints_[j].model_index) = joints_[j].sign * llapi[j];
  }
}

void LlapiMaps::MotorPositionsToLlapi(const control::JointVector& model, double* llapi) const {
  // sign is +-1, its own inverse.
  for (int i = 0; i < kLlapiMotorCount; ++i) {
    const ChannelMap& m = motors_[i];
    llapi[i] = m.sign * (model(m.model_index) - m.offset_rad);
  }
}

void LlapiMaps::MotorRatesToLlapi(const control::JointVector& model, double* llapi) const {
  for (int i = 0; i < kLlapiMotorCount; ++i)
    llapi[i] = motors_[i].sign * model(motors_[i].model_index);
}

void LlapiMaps::JointPositionsToLlapi(const control::PassiveVector& model, double* llapi) const {
  for (int j = 0; j < kLlapiJointCount; ++j) {
    const ChannelMap& m = joints_[j];
    llapi[j] = m.sign * (model(m.model_index) - m.offset_rad);
  }
}

}  // namespace lipwalk::hardware
