#pragma once
// Between the low-level API's order and the robot model's: which model actuator (passive joint)
// each LLAPI motor (joint) is, with a sign and an offset (model = sign * llapi + offset for
// positions, sign * llapi for rates and torques). Agility's order and names are fixed (the
// facts sheet, §4-§5); the model's are whatever its MJCF says, so the default map is found by
// MJCF joint name. For lipwalk's models/digit_v3.xml it is the identity (its actuators are in the
// LLAPI's order, the same zeros and signs as the robot's, as roadrunner uses them), but a model
// in another order or with other conventions maps through the same table.

#include <array>
#include <string>

#include "control/robot_io.h"
#include "hardware/llapi_names.h"
#include "robot/robot_model.h"

namespace lipwalk::hardware {

struct ChannelMap {
  int model_index = -1;  // model actuator (motors) or model passive joint (joints)
  double sign = 1.0;     // +1 or -1
  double offset_rad = 0.0;
};

class LlapiMaps {
 public:
  using MotorTable = std::array<ChannelMap, kLlapiMotorCount>;
  using JointTable = std::array<ChannelMap, kLlapiJointCount>;

  // Checks the tables: each a one-to-one map onto 0..count-1 (motors onto the model's 20
  // actuators, joints onto its passive joints), signs +-1, offsets finite. Throws InputError
  // naming the entry (`source` starts the message).
  LlapiMaps(const MotorTable& motors, const JointTable& joints, const std::string& source);
  // By MJCF joint name, signs +1, offsets 0. Throws InputError naming the model file and the
  // LLAPI channel the model lacks (e.g. digit_like has no heel springs).
  static LlapiMaps ForModel(const robot::RobotModel& model);

  const MotorTable& motors() const { return motors_; }
  const JointTable& joints() const { return joints_; }
  bool identity() const;

  // LLAPI arrays (motor order, joint order) to the model's vectors, and back.
  void MotorPositionsToModel(const double* llapi, control::JointVector* model) const;
  void MotorRatesToModel(const double* llapi, control::JointVector* model) const;  // rates, torques
  void JointPositionsToModel(const double* llapi, control::PassiveVector* model) const;
  void JointRatesToModel(const double* llapi, control::PassiveVector* model) const;
  void MotorPositionsToLlapi(const control::JointVector& model, double* llapi) const;
  void MotorRatesToLlapi(const control::JointVector& model, double* llapi) const;  // torques too
  void JointPositionsToLlapi(const control::PassiveVector& model, double* llapi) const;

 private:
  MotorTable motors_;
  JointTable joints_;
};

}  // namespace lipwalk::hardware
