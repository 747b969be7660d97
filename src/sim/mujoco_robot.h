#pragma once
// The MuJoCo backend of the robot interface, and the simulation that drives it: physics at the
// model's timestep (0.5 ms), the controller at 1 kHz, called between mj_step1 and mj_step2 so
// that it sees the kinematics of the state it acts on. No global callbacks.

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "control/robot_io.h"
#include "robot/robot_model.h"

namespace lipwalk::sim {

class MujocoRobot final : public control::RobotInterface {
 public:
  explicit MujocoRobot(const robot::RobotModel& model);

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
  Noise noise_;
  bool noisy_ = false;
  std::mt19937_64 noise_rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  int delay_ticks_ = 0;
  std::vector<control::JointVector> delay_line_;  // ring buffer of delay_ticks_ + 1 commands
  std::size_t delay_head_ = 0;
};

}  // namespace lipwalk::sim
