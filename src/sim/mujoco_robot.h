#pragma once
// The MuJoCo backend of the robot interface: physics at the model's timestep (0.5 ms), the
// controller's period given by its settings (WalkingSettings::control_dt_s, a whole number of
// timesteps). Read() runs mj_step1 of the period's first physics step and measures; Write()
// applies the command, finishes that step (mj_step2) and runs the period's remaining steps with
// the same command (its drive damping acting on each step's own joint rates). The controller thus
// sees the kinematics of the state it acts on. One Read() then one Write() per period. No global
// callbacks.

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "config/world_config.h"
#include "control/robot_io.h"
#include "estimation/state_estimator.h"
#include "robot/robot_model.h"
#include "sim/command_schedule.h"
#include "sim/sensor_model.h"
#include "sim/walk_loop.h"

namespace lipwalk::sim {

// Its readings are what a Digit-like robot's low-level API gives (motor encoders and torques, the
// IMU, a base estimate standing in for the robot's own), through the sensor models of
// SetSensors(); the true state and contacts go only to the judge and the log (base_state()) and,
// as an oracle with `estimator: truth`, to the controller (estimation::TruthSource). The
// accelerometer is the model's `accelerometer` sensor named "torso_accelerometer", averaged over
// the period's physics steps (an IMU's sample filter); a model without one gets the same from
// the torso's velocity change over the period.
class MujocoRobot final : public WalkBackend, public PushTarget, public estimation::TruthSource {
 public:
  // Throws InputError unless the model's timestep divides `control_dt_s`.
  MujocoRobot(const robot::RobotModel& model, double control_dt_s);

  // The sensor models (world.sensors), every draw from a std::mt19937_64 seeded with `seed`.
  // Until called: exact, immediate readings (config::Sensors::Exact()).
  void SetSensors(const config::Sensors& sensors, std::uint64_t seed);
  // Actuation latency: the torques written at tick k reach the motors (mjData::ctrl) at tick
  // k + ticks; the first `ticks` ticks apply zero torque. 0: immediate (the default).
  void SetActuationDelay(int ticks);
  int actuation_delay_ticks() const { return delay_ticks_; }

  const control::Measurement& Read() override;
  void Write(const control::TorqueCommand& command) override;
  BaseState base_state() const override;  // MuJoCo's true state and contacts
  void Fill(estimation::StateEstimate* estimate) const override;  // the same, for the oracle
  bool TrueFootContact(robot::Side side) const;

  // An external force on the torso (W), held until changed.
  void SetTorsoForce(const Eigen::Vector3d& force_W) override;

  const robot::RobotModel& model() const { return *model_; }
  robot::RobotData& data() { return data_; }
  const robot::RobotData& data() const { return data_; }
  double time_s() const { return data_.mj().time; }
  double control_dt_s() const { return substeps_ * model_->mj().opt.timestep; }
  int substeps() const { return substeps_; }
  // Wall time spent in MuJoCo's steps (mj_step1, mj_step2, mj_step) since construction.
  double physics_seconds() const { return physics_s_; }
  // The largest loop-closure error (m) of the simulated robot, over every Read() so far: the
  // norm of each `connect` equality's p1 - p2 (0 for a robot without closures).
  double max_closure_error_m() const { return max_closure_error_m_; }

 private:
  void Measure();
  void TrackClosureError();
  void AccumulateAcceleration();
  void ApplyDriveLaw(const control::TorqueCommand& command);  // mjData::ctrl for this step

  const robot::RobotModel* model_;
  robot::RobotData data_;
  control::Measurement exact_;  // the simulator's readings before the sensor models
  const control::Measurement* measurement_ = &exact_;
  int substeps_;
  SensorModel sensors_;
  bool sensor_model_ = false;
  int accelerometer_address_ = -1;  // in sensordata; -1: none, from the velocity change
  Eigen::Vector3d acceleration_sum_B_ = Eigen::Vector3d::Zero();
  int acceleration_samples_ = 0;
  Eigen::Vector3d previous_velocity_W_ = Eigen::Vector3d::Zero();
  int delay_ticks_ = 0;
  std::vector<control::TorqueCommand> delay_line_;  // ring buffer of delay_ticks_ + 1 commands
  control::JointVector inverse_gear_ = control::JointVector::Ones();  // 1 / gear per actuator
  std::size_t delay_head_ = 0;
  double physics_s_ = 0.0;
  double max_closure_error_m_ = 0.0;
};

}  // namespace lipwalk::sim
