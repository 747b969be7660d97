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
    : model_(&model), data_(model) {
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
}

const control::Measurement& MujocoRobot::Read() {
  const Clock::time_point start = Clock::now();
  mj_step1(&model_->mj(), &data_.mj());
  physics_s_ += SecondsSince(start);
  TrackClosureError();
  Measure();
  if (noisy_) AddNoise();
  return measurement_;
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
  control::Measurement& out = measurement_;
  out.time_s = d.time;
  for (int a = 0; a < control::kActuatorCount; ++a) {
    const robot::JointIndex& joint = model_->actuated(a);
    out.joint_position_rad(a) = d.qpos[joint.qpos_address];
    out.joint_velocity_radps(a) = d.qvel[joint.dof_address];
  }
  for (int p = 0; p < model_->passive_joint_count(); ++p) {
    const robot::JointIndex& joint = model_->passive(p);
    out.passive_position_rad(p) = d.qpos[joint.qpos_address];
    out.passive_velocity_radps(p) = d.qvel[joint.dof_address];
  }
  // The state estimator's place: the simulator's base state (see README).
  out.base_position_W = Eigen::Map<const Eigen::Vector3d>(d.qpos);
  out.imu_orientation_W = Eigen::Quaterniond(d.qpos[3], d.qpos[4], d.qpos[5], d.qpos[6]);
  out.base_linear_velocity_W = Eigen::Map<const Eigen::Vector3d>(d.qvel);
  out.imu_angular_velocity_B = Eigen::Map<const Eigen::Vector3d>(d.qvel + 3);
  out.foot_contact[0] = out.foot_contact[1] = false;
  for (int c = 0; c < d.ncon; ++c) {
    const mjContact& contact = d.contact[c];
    for (robot::Side side : {robot::Side::kLeft, robot::Side::kRight}) {
      const int foot = model_->foot_geom(side);
      if ((contact.geom1 == foot || contact.geom2 == foot) && contact.dist < 1e-3) {
        out.foot_contact[static_cast<int>(side)] = true;
      }
    }
  }
}

void MujocoRobot::AddNoise() {
  control::Measurement& out = measurement_;
  for (int a = 0; a < control::kActuatorCount; ++a) {
    out.joint_position_rad(a) += noise_.encoder_rad * normal_(noise_rng_);
    out.joint_velocity_radps(a) += noise_.encoder_velocity_radps * normal_(noise_rng_);
  }
  // Tilt error: a small rotation about a horizontal axis of the world, applied to the
  // orientation (roll / pitch error; the heading is left exact).
  const double ex = noise_.imu_tilt_rad * normal_(noise_rng_);
  const double ey = noise_.imu_tilt_rad * normal_(noise_rng_);
  const Eigen::Vector3d tilt(ex, ey, 0.0);
  if (tilt.norm() > 0.0) {
    out.imu_orientation_W = Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.normalized())) *
                            out.imu_orientation_W;
  }
  for (int i = 0; i < 3; ++i) {
    out.imu_angular_velocity_B(i) += noise_.gyro_radps * normal_(noise_rng_);
  }
}

void MujocoRobot::SetNoise(const Noise& noise, std::uint64_t seed) {
  noise_ = noise;
  noisy_ = noise.encoder_rad > 0.0 || noise.encoder_velocity_radps > 0.0 ||
           noise.imu_tilt_rad > 0.0 || noise.gyro_radps > 0.0;
  noise_rng_.seed(seed);
  normal_.reset();
}

void MujocoRobot::SetActuationDelay(int ticks) {
  if (ticks < 0) throw InputError("actuation delay: " + std::to_string(ticks) + " ticks < 0");
  delay_ticks_ = ticks;
  delay_line_.assign(static_cast<std::size_t>(ticks) + 1, control::JointVector::Zero());
  delay_head_ = 0;
}

void MujocoRobot::Write(const control::TorqueCommand& command) {
  Eigen::Map<Eigen::VectorXd> ctrl(data_.mj().ctrl, model_->nu());
  // The command is joint-side torque; the motors' controls are motor-side (over the gear).
  if (delay_ticks_ == 0) {
    ctrl = command.torque_Nm.cwiseProduct(inverse_gear_);
  } else {
    // The slot written now is read delay_ticks_ writes later (the oldest slot of the ring).
    delay_line_[delay_head_] = command.torque_Nm;
    delay_head_ = (delay_head_ + 1) % delay_line_.size();
    ctrl = delay_line_[delay_head_].cwiseProduct(inverse_gear_);
  }
  const Clock::time_point start = Clock::now();
  const mjModel& m = model_->mj();
  mjData& d = data_.mj();
  mj_step2(&m, &d);
  for (int i = 1; i < substeps_; ++i) mj_step(&m, &d);
  physics_s_ += SecondsSince(start);
}

BaseState MujocoRobot::base_state() const {
  const mjData& d = data_.mj();
  BaseState state;
  state.time_s = d.time;
  state.position_W = Eigen::Map<const Eigen::Vector3d>(d.qpos);
  state.orientation_W = Eigen::Quaterniond(d.qpos[3], d.qpos[4], d.qpos[5], d.qpos[6]);
  state.linear_velocity_W = Eigen::Map<const Eigen::Vector3d>(d.qvel);
  return state;
}

void MujocoRobot::SetTorsoForce(const Eigen::Vector3d& force_W) {
  double* wrench = data_.mj().xfrc_applied + 6 * model_->torso_body();
  Eigen::Map<Eigen::Vector3d> force(wrench);
  force = force_W;
}

}  // namespace lipwalk::sim
