#pragma once
// Shared by the control stage tests: the shipped model and a measurement of it standing.

#include <Eigen/Core>

#include "control/robot_io.h"
#include "robot/robot_model.h"

namespace lipwalk::control::testing {

inline const robot::RobotModel& Model() {
  static const robot::RobotModel model =
      robot::RobotModel::Load(robot::RobotModel::DefaultScenePath());
  return model;
}

// The `stand` keyframe as a measurement at rest (both feet in contact).
inline Measurement StandingMeasurement(double time_s = 0.0) {
  const robot::RobotModel& model = Model();
  const double* q = model.mj().key_qpos + model.stand_key() * model.nq();
  Measurement m;
  m.time_s = time_s;
  m.base_position_W = Eigen::Vector3d(q[0], q[1], q[2]);
  m.imu_orientation_W = Eigen::Quaterniond(q[3], q[4], q[5], q[6]);
  for (int a = 0; a < kActuatorCount; ++a) {
    m.joint_position_rad(a) = q[model.actuated(a).qpos_address];
  }
  return m;
}

}  // namespace lipwalk::control::testing
