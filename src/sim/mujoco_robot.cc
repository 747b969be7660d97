#include "sim/mujoco_robot.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "common/error.h"

namespace lipwalk::sim {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

MujocoRobot::MujocoRobot(const robot::RobotModel& model, double control_dt_s)
    : model_(&model), data_(model), sensors_(config::Sensors::Exact(), control_dt_s, 0) {
  const double timestep = model.mj().opt.timestep;
  substeps_ = static_cast<int>(std::lround(control_dt_s / timestep));
  if (substeps_ < 1 || std::abs(substeps_ * timestep - control_dt_s) > 1e-9) {
    throw InputError("model file '" + model.path() + "': timestep " + std::to_string(timestep) +
                     " s does not divide the control period " + std::to_string(control_dt_s) +
                     " s (control_dt_s)");
  }
  data_.ResetToStand(model);
  for (int a = 0; a < control::kActuatorCount; ++a) {
    inverse_gear_(a) = 1.0 / model.actuated(a).gear;
  }
  const int sensor = mj_name2id(&model.mj(), mjOBJ_SENSOR, "torso_accelerometer");
  if (sensor >= 0 && model.mj().sensor_type[sensor] == mjSENS_ACCELEROMETER) {
    accelerometer_address_ = model.mj().sensor_adr[sensor];
  }
  previous_velocity_W_ = Eigen::Map<const Eigen::Vector3d>(data_.mj().qvel);
}

const control::Measurement& MujocoRobot::Read() {
  const Clock::time_point start = Clock::now();
  mj_step1(&model_->mj(), &data_.mj());
  physics_s_ += SecondsSince(start);
  TrackClosureError();
  Measure();
  measurement_ = sensor_model_ ? &sensors_.Sample(exact_) : &exact_;
  return *measurement_;
}

void MujocoRobot::TrackClosureError() {
  // mj_step1 made the constraints: a connect equality's three rows hold p1 - p2 in efc_pos.
  const mjData& d = data_.mj();
  for (int row = 0; row + 2 < d.nefc; ++row) {
    if (d.efc_type[row] != mjCNSTR_EQUALITY) continue;
    if (model_->mj().eq_type[d.efc_id[row]] != mjEQ_CONNECT) continue;
    const double error =
        std::sqrt(d.efc_pos[row] * d.efc_pos[row] + d.efc_pos[row + 1] * d.efc_pos[row + 1] +
                  d.efc_pos[row + 2] * d.efc_pos[row + 2]);
    max_closure_error_m_ = std::max(max_closure_error_m_, error);
    row += 2;
  }
}

void MujocoRobot::Measure() {
  const mjData& d = data_.mj();
  control::Measurement& out = exact_;
  out.time_s = d.time;
  for (int a = 0; a < control::kActuatorCount; ++a) {
    const robot::JointIndex& joint = model_->actuated(a);
    out.joint_position_rad(a) = d.qpos[joint.qpos_address];
    out.joint_velocity_radps(a) = d.qvel[joint.dof_address];
    out.joint_torque_Nm(a) = joint.gear * d.actuator_force[joint.actuator_id];  // joint side
  }
  for (int p = 0; p < model_->passive_joint_count(); ++p) {
    const robot::JointIndex& joint = model_->passive(p);
    out.passive_position_rad(p) = d.qpos[joint.qpos_address];
    out.passive_velocity_radps(p) = d.qvel[joint.dof_address];
  }
  // The IMU at the torso's origin, axes the torso's.
  out.imu_orientation_W = Eigen::Quaterniond(d.qpos[3], d.qpos[4], d.qpos[5], d.qpos[6]);
  out.imu_angular_velocity_B = Eigen::Map<const Eigen::Vector3d>(d.qvel + 3);
  const Eigen::Vector3d gravity_W(model_->mj().opt.gravity);
  const Eigen::Vector3d velocity_W = Eigen::Map<const Eigen::Vector3d>(d.qvel);
  if (acceleration_samples_ > 0) {
    out.imu_linear_acceleration_B = acceleration_sum_B_ / acceleration_samples_;
  } else {
    // No physics step yet, or no accelerometer: the torso's velocity change over the period.
    const Eigen::Vector3d a_W =
        d.time > 0.0 ? Eigen::Vector3d((velocity_W - previous_velocity_W_) / control_dt_s())
                     : Eigen::Vector3d::Zero();
    out.imu_linear_acceleration_B = out.imu_orientation_W.conjugate() * (a_W - gravity_W);
  }
  previous_velocity_W_ = velocity_W;
  acceleration_sum_B_.setZero();
  acceleration_samples_ = 0;
  // The robot's own base estimate, before its error model: the true base state.
  out.base_estimate_valid = true;
  out.base_position_W = Eigen::Map<const Eigen::Vector3d>(d.qpos);
  out.base_linear_velocity_W = velocity_W;
}

void MujocoRobot::AccumulateAcceleration() {
  // After a physics step: its accelerometer reading (computed at the step's start state).
  if (accelerometer_address_ < 0) return;
  acceleration_sum_B_ +=
      Eigen::Map<const Eigen::Vector3d>(data_.mj().sensordata + accelerometer_address_);
  ++acceleration_samples_;
}

bool MujocoRobot::TrueFootContact(robot::Side side) const {
  const mjData& d = data_.mj();
  const int foot = model_->foot_geom(side);
  for (int c = 0; c < d.ncon; ++c) {
    const mjContact& contact = d.contact[c];
    if ((contact.geom1 == foot || contact.geom2 == foot) && contact.dist < 1e-3) return true;
  }
  return false;
}

void MujocoRobot::SetSensors(const config::Sensors& sensors, std::uint64_t seed) {
  sensors_ = SensorModel(sensors, control_dt_s(), seed);
  sensor_model_ = true;
}

void MujocoRobot::SetActuationDelay(int ticks) {
  if (ticks < 0) throw InputError("actuation delay: " + std::to_string(ticks) + " ticks < 0");
  delay_ticks_ = ticks;
  delay_line_.assign(static_cast<std::size_t>(ticks) + 1, control::TorqueCommand{});
  delay_head_ = 0;
}

void MujocoRobot::ApplyDriveLaw(const control::TorqueCommand& command) {
  // The drives close their damping loop on their own encoders at the physics rate: the rate
  // of this step's start, not the one the controller measured (which the delay does not reach).
  mjData& d = data_.mj();
  for (int a = 0; a < model_->nu(); ++a) {
    const double qdot = d.qvel[model_->actuated(a).dof_address];
    d.ctrl[a] = command.DriveTorqueNm(a, qdot) * inverse_gear_(a);  // motor side
  }
}

void MujocoRobot::Write(const control::TorqueCommand& command) {
  const control::TorqueCommand* applied = &command;
  if (delay_ticks_ > 0) {
    // The slot written now is read delay_ticks_ writes later (the oldest slot of the ring).
    delay_line_[delay_head_] = command;
    delay_head_ = (delay_head_ + 1) % delay_line_.size();
    applied = &delay_line_[delay_head_];
  }
  const Clock::time_point start = Clock::now();
  const mjModel& m = model_->mj();
  mjData& d = data_.mj();
  ApplyDriveLaw(*applied);
  mj_step2(&m, &d);
  AccumulateAcceleration();
  for (int i = 1; i < substeps_; ++i) {
    ApplyDriveLaw(*applied);  // qvel is this step's start state
    mj_step(&m, &d);
    AccumulateAcceleration();
  }
  physics_s_ += SecondsSince(start);
}

BaseState MujocoRobot::base_state() const {
  const mjData& d = data_.mj();
  BaseState state;
  state.time_s = d.time;
  state.position_W = Eigen::Map<const Eigen::Vector3d>(d.qpos);
  state.orientation_W = Eigen::Quaterniond(d.qpos[3], d.qpos[4], d.qpos[5], d.qpos[6]);
  state.linear_velocity_W = Eigen::Map<const Eigen::Vector3d>(d.qvel);
  state.foot_contact = {TrueFootContact(robot::Side::kLeft), TrueFootContact(robot::Side::kRight)};
  return state;
}

void MujocoRobot::Fill(estimation::StateEstimate* estimate) const {
  const mjData& d = data_.mj();
  estimate->position_W = Eigen::Map<const Eigen::Vector3d>(d.qpos);
  estimate->orientation_W = Eigen::Quaterniond(d.qpos[3], d.qpos[4], d.qpos[5], d.qpos[6]);
  estimate->linear_velocity_W = Eigen::Map<const Eigen::Vector3d>(d.qvel);
  estimate->angular_velocity_B = Eigen::Map<const Eigen::Vector3d>(d.qvel + 3);
  estimate->contact = {TrueFootContact(robot::Side::kLeft), TrueFootContact(robot::Side::kRight)};
}

void MujocoRobot::SetTorsoForce(const Eigen::Vector3d& force_W) {
  double* wrench = data_.mj().xfrc_applied + 6 * model_->torso_body();
  Eigen::Map<Eigen::Vector3d> force(wrench);
  force = force_W;
}

}  // namespace lipwalk::sim
