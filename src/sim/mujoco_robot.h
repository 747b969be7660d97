#pragma once
// The MuJoCo backend of the robot interface: physics at the model's timestep (0.5 ms), the
// controller's period given by its settings (WalkingSettings::control_dt_s, a whole number of
// timesteps). Read() runs mj_step1 of the period's first physics step and measures; Write()
// applies the torques, finishes that step (mj_step2) and runs the period's remaining steps with
// the same torques. The controller thus sees the kinematics of the state it acts on. One Read()
// then one Write() per period. No global callbacks.

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "control/robot_io.h"
#include "robot/robot_model.h"
#include "sim/command_schedule.h"
#include "sim/walk_loop.h"

namespace lipwalk::sim {

class MujocoRobot final : public WalkBackend, public PushTarget {
 public:
  // Throws InputError unless the model's timestep divides `control_dt_s`.
  MujocoRobot(const robot::RobotModel& model, double control_dt_s);

  // Gaussian white noise on the measurement (standard deviations; all 0: exact), drawn from a
  // std::mt19937_64 seeded with `seed` (same seed, same noise). See sim::SensorNoise.
  struct Noise {
    double encoder_rad = 0.0;
    double encoder_velocity_radps = 0.0;
    double imu_tilt_rad = 0.0;
    double gyro_radps = 0.0;
  };
  void SetNoise(const Noise& noise, std::uint64_t seed);
  // Actuation latency: the torques written at tick k reach the motors (mjData::ctrl) at tick
  // k + ticks; the first `ticks` ticks apply zero torque. 0: immediate (the default).
  void SetActuationDelay(int ticks);
  int actuation_delay_ticks() const { return delay_ticks_; }

  const control::Measurement& Read() override;
  void Write(const control::TorqueCommand& command) override;
  BaseState base_state() const override;  // MuJoCo's true state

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
  void AddNoise();

  const robot::RobotModel* model_;
  robot::RobotData data_;
  control::Measurement measurement_;
  int substeps_;
  Noise noise_;
  bool noisy_ = false;
  std::mt19937_64 noise_rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  int delay_ticks_ = 0;
  std::vector<control::JointVector> delay_line_;  // ring buffer of delay_ticks_ + 1 commands
  control::JointVector inverse_gear_ = control::JointVector::Ones();  // 1 / gear per actuator
  std::size_t delay_head_ = 0;
  double physics_s_ = 0.0;
  double max_closure_error_m_ = 0.0;
};

}  // namespace lipwalk::sim
