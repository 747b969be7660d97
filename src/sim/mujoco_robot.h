#pragma once
// The MuJoCo backend of the robot interface, and the simulation that drives it: physics at the
// model's timestep (0.5 ms), the controller at 1 kHz, called between mj_step1 and mj_step2 so
// that it sees the kinematics of the state it acts on. No global callbacks.

#include <Eigen/Core>

#include "control/robot_io.h"
#include "robot/robot_model.h"

namespace lipwalk::sim {

class MujocoRobot final : public control::RobotInterface {
 public:
  explicit MujocoRobot(const robot::RobotModel& model);

  const control::Measurement& Read() override;
  void Write(const control::TorqueCommand& command) override;

  // Physics steps of one control period: mj_step1 has run when Read() is called; Advance()
  // finishes it (mj_step2) and runs the remaining substeps with the same torques.
  void BeginTick();
  void FinishTick();
  int substeps() const { return substeps_; }

  // An external force on the torso (W), held until changed.
  void SetTorsoForce(const Eigen::Vector3d& force_W);

  robot::RobotData& data() { return data_; }
  const robot::RobotData& data() const { return data_; }
  double time_s() const { return data_.mj().time; }
  double control_dt_s() const { return substeps_ * model_->mj().opt.timestep; }

 private:
  const robot::RobotModel* model_;
  robot::RobotData data_;
  control::Measurement measurement_;
  int substeps_;
};

}  // namespace lipwalk::sim
