#pragma once
// The controller's view of the base and the feet, from the measurement alone (onboard), from the
// robot's own estimate (robot), or from the simulator (truth, an oracle for comparison):
//
//   orientation, angular rate  <- the IMU (its quaternion and gyro)
//   foot contact               <- ContactEstimator (leg load from joint torques, hysteresis)
//   linear velocity            <- VelocityFilter (accelerometer prediction, stance-leg odometry)
//   position                   <- the velocity integrated (drifts: reported by the runner)
//
// The onboard estimate is computed every tick whatever the kind, so that it can be compared with
// the truth while another estimate drives the controller. Allocation only at construction.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "control/robot_io.h"
#include "estimation/contact_estimator.h"
#include "estimation/estimator_settings.h"
#include "estimation/velocity_filter.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace lipwalk::estimation {

struct StateEstimate {
  double time_s = 0.0;
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();  // base (torso origin)
  Eigen::Quaterniond orientation_W = Eigen::Quaterniond::Identity();
  Eigen::Vector3d linear_velocity_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_B = Eigen::Vector3d::Zero();
  std::array<bool, 2> contact{true, true};  // left, right
};

// The simulator's oracle for `estimator: truth` (implemented in src/sim; no hardware has one).
class TruthSource {
 public:
  virtual ~TruthSource() = default;
  virtual void Fill(StateEstimate* estimate) const = 0;
};

class StateEstimator {
 public:
  // `truth` is required for EstimatorKind::kTruth (InputError otherwise), ignored else; not
  // owned. The onboard position starts at `initial_position_W`, its velocity at rest.
  StateEstimator(const robot::RobotModel& model, EstimatorKind kind,
                 const EstimatorSettings& settings, const TruthSource* truth);

  // Whether the measurement has what this kind needs (robot: a valid base estimate).
  bool Accepts(const control::Measurement& m) const;
  // One tick; returns the estimate of the configured kind. Measurements must be finite and newer
  // than the last one (the controller checks).
  const StateEstimate& Update(const control::Measurement& m);

  EstimatorKind kind() const { return kind_; }
  const StateEstimate& onboard() const { return onboard_; }
  const StateEstimate& used() const { return *used_; }
  const ContactEstimator& contact() const { return contact_; }
  const VelocityFilter& filter() const { return filter_; }
  // The raw velocity measurement of the last tick's odometry (mean of the feet used), and how
  // many feet gave it (0: prediction only).
  const Eigen::Vector3d& odometry_velocity_W() const { return odometry_velocity_W_; }
  int odometry_feet() const { return odometry_feet_; }
  // Feet's odometry measurements dropped by the gate since the start.
  long odometry_rejections() const { return odometry_rejections_; }

 private:
  void Initialize(const control::Measurement& m, const Eigen::Matrix3d& R_WB);

  const robot::RobotModel* model_;
  EstimatorKind kind_;
  EstimatorSettings settings_;
  const TruthSource* truth_;
  robot::Kinematics kinematics_;
  ContactEstimator contact_;
  VelocityFilter filter_;
  Eigen::VectorXd qpos_;
  Eigen::VectorXd qvel_;
  bool initialized_ = false;
  double last_time_s_ = 0.0;
  control::JointVector previous_joint_velocity_radps_ = control::JointVector::Zero();
  control::JointVector joint_acceleration_radps2_ = control::JointVector::Zero();
  control::PassiveVector previous_passive_velocity_radps_ = control::PassiveVector::Zero();
  control::PassiveVector passive_acceleration_radps2_ = control::PassiveVector::Zero();
  std::array<double, 2> contact_time_s_{0.0, 0.0};  // how long each foot has been in contact
  Eigen::Vector3d odometry_velocity_W_ = Eigen::Vector3d::Zero();
  int odometry_feet_ = 0;
  long odometry_rejections_ = 0;
  StateEstimate onboard_;
  StateEstimate other_;  // truth or robot
  const StateEstimate* used_ = &onboard_;
};

}  // namespace lipwalk::estimation
