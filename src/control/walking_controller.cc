#include "control/walking_controller.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <mujoco/mujoco.h>

#include "common/error.h"

namespace lipwalk::control {
namespace {

using robot::Side;

lip::Side ToLipSide(Side side) { return side == Side::kLeft ? lip::Side::kLeft : lip::Side::kRight; }

bool AllFinite(const Measurement& m) {
  return m.joint_position_rad.allFinite() && m.joint_velocity_radps.allFinite() &&
         m.imu_orientation_W.coeffs().allFinite() && m.imu_angular_velocity_B.allFinite() &&
         m.base_position_W.allFinite() && m.base_linear_velocity_W.allFinite() &&
         std::isfinite(m.time_s);
}

// Level, x axis along the heading.
Eigen::Quaterniond HeadingOrientation(double heading_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(heading_rad, Eigen::Vector3d::UnitZ()));
}

// The IK integrates over the one control period.
ik::IkSettings IkSettingsFor(const WalkingSettings& settings) {
  ik::IkSettings ik = settings.ik;
  ik.dt_s = settings.control_period_s;
  return ik;
}

Eigen::Matrix2d HeadingRotation(double heading_rad) {  // R_WH in the horizontal plane
  return Eigen::Rotation2Dd(heading_rad).toRotationMatrix();
}

}  // namespace

WalkingController::WalkingController(const robot::RobotModel& model,
                                     const WalkingSettings& settings, std::mt19937_64& rng)
    : model_(&model),
      settings_(settings),
      dynamics_data_(model),
      qvel_desired_previous_(Eigen::VectorXd::Zero(model.nv())),
      qacc_desired_(Eigen::VectorXd::Zero(model.nv())),
      feedforward_(Eigen::VectorXd::Zero(model.nv())),
      lip_params_{settings.gait.com_height_m, settings.gait.step_time_s},
      step_map_(lip::StepToStepMap(lip_params_)),
      sagittal_K_(lip::MakeGain(lip_params_, settings.footstep.Gain(settings.footstep.sagittal_gain))),
      frontal_K_(lip::MakeGain(lip_params_, settings.footstep.Gain(settings.footstep.frontal_gain))),
      kinematics_(model),
      ik_(model, IkSettingsFor(settings)),
      sagittal_regulator_{adaptation::NeuralRegulator(settings.regulator, rng), {}, {}, false},
      frontal_regulator_{adaptation::NeuralRegulator(settings.regulator, rng), {}, {}, false},
      qpos_(Eigen::VectorXd::Zero(model.nq())),
      qvel_(Eigen::VectorXd::Zero(model.nv())),
      qpos_reference_(Eigen::VectorXd::Zero(model.nq())),
      sagittal_law_(lip::SagittalFootstepLaw::Make(lip_params_, 0.0)),
      frontal_law_(lip::FrontalFootstepLaw::Make(lip_params_, 0.0, settings.gait.step_width_m)) {
  if (model.nu() != kActuatorCount) {
    throw InputError("walking controller: the model has " + std::to_string(model.nu()) +
                     " actuators, expected " + std::to_string(kActuatorCount));
  }
  sagittal_regulator_.hidden_this_step = adaptation::Hidden::Zero(settings.regulator.hidden_units);
  sagittal_regulator_.hidden_last_step = sagittal_regulator_.hidden_this_step;
  frontal_regulator_.hidden_this_step = sagittal_regulator_.hidden_this_step;
  frontal_regulator_.hidden_last_step = sagittal_regulator_.hidden_this_step;
  swing_.clearance_m = settings.gait.swing_clearance_m;
  swing_.landing_z_m = -settings.gait.landing_depth_m;
  swing_.duration_s = settings.gait.step_time_s;
}

bool WalkingController::LoadMeasurement(const Measurement& m) {
  if (!AllFinite(m)) return false;
  measured_q_ = m.joint_position_rad;
  measured_qdot_ = m.joint_velocity_radps;
  qpos_.head<3>() = m.base_position_W;
  const Eigen::Quaterniond q = m.imu_orientation_W.normalized();
  qpos_(3) = q.w();
  qpos_(4) = q.x();
  qpos_(5) = q.y();
  qpos_(6) = q.z();
  qvel_.head<3>() = m.base_linear_velocity_W;
  qvel_.segment<3>(3) = m.imu_angular_velocity_B;  // MuJoCo's free joint: body-frame rates
  for (int a = 0; a < kActuatorCount; ++a) {
    const robot::JointIndex& joint = model_->actuated(a);
    qpos_(joint.qpos_address) = m.joint_position_rad(a);
    qvel_(joint.dof_address) = m.joint_velocity_radps(a);
  }
  foot_contact_[0] = m.foot_contact[0];
  foot_contact_[1] = m.foot_contact[1];
  kinematics_.Update(qpos_, qvel_);
  return true;
}

const TorqueCommand& WalkingController::Step(const Measurement& measurement,
                                             const WalkCommand& command) {
  if (!LoadMeasurement(measurement)) {
    // A measurement we cannot trust: hold the last torques for this tick, count it; too many in
    // a row is a fault: damping mode (on the joint rates that are still finite).
    ++telemetry_.invalid_measurements;
    ++telemetry_.consecutive_invalid_measurements;
    if (telemetry_.consecutive_invalid_measurements >= kMaxConsecutiveInvalidMeasurements &&
        telemetry_.mode != GaitMode::kDamping) {
      telemetry_.mode = GaitMode::kDamping;
      telemetry_.invalid_measurement_fault = true;
    }
    if (telemetry_.mode == GaitMode::kDamping) {
      for (int a = 0; a < kActuatorCount; ++a) {
        const double rate = measurement.joint_velocity_radps(a);
        torque_.torque_Nm(a) =
            std::isfinite(rate) ? -settings_.pd.damping_mode_kd_Nms_per_rad * rate : 0.0;
      }
    }
    return torque_;
  }
  telemetry_.consecutive_invalid_measurements = 0;
  if (telemetry_.mode == GaitMode::kDamping) {
    for (int a = 0; a < kActuatorCount; ++a) {
      torque_.torque_Nm(a) = -settings_.pd.damping_mode_kd_Nms_per_rad * measured_qdot_(a);
    }
    return torque_;
  }
  if (!started_) {
    started_ = true;
    start_time_s_ = measurement.time_s;
    // Standing: hold the CoM where it starts (aiming at the feet's midpoint rolls the feet).
    stand_com_W_ = kinematics_.com_position_W();
    qpos_reference_ = qpos_;
    joint_reference_ = measured_q_;
  }
  time_s_ = measurement.time_s - start_time_s_;
  UpdateCommand(command);

  if (telemetry_.mode == GaitMode::kStanding && time_s_ >= settings_.gait.stand_s) StartStepping();
  if (telemetry_.mode == GaitMode::kStepping) {
    telemetry_.time_in_step_s += settings_.control_period_s;
    time_since_touchdown_s_ += settings_.control_period_s;
    const double phase = telemetry_.time_in_step_s / settings_.gait.step_time_s;
    const Side swing = robot::Other(telemetry_.stance);
    const bool contact = foot_contact_[static_cast<int>(swing)];
    if ((contact && phase >= settings_.gait.touchdown_min_phase) ||
        phase >= settings_.gait.late_touchdown_phase) {
      if (!contact) ++telemetry_.late_touchdowns;
      SwitchStance();
      if (stop_requested_) ++steps_since_stop_;
    }
    // A clean stop: the command ramps to zero and the robot keeps stepping in place, the stable
    // state of an underactuated walker. (Landing in double support and standing on the ankles
    // was tried: the ankle strategy oscillated and fell within 2-3 s; see the issue notes.)
    const WalkCommand& applied = telemetry_.command_applied;
    if (stop_requested_ && steps_since_stop_ >= 3 && std::abs(applied.vx_mps) < 1e-9 &&
        std::abs(applied.vy_mps) < 1e-9) {
      stopped_ = true;
    }
    PlanStep();
  }

  ik::IkTargets targets;
  FillIkTargets(&targets);
  // The IK integrates the actuated joints from the reference (or the measurement); the floating
  // base always from the measurement.
  qpos_reference_ = qpos_;
  if (settings_.pd.reference_integration == ReferenceIntegration::kPreviousReference) {
    for (int a = 0; a < kActuatorCount; ++a) {
      qpos_reference_(model_->actuated(a).qpos_address) = joint_reference_(a);
    }
  }
  last_ik_ = &ik_.Solve(kinematics_, targets, qpos_reference_);
  if (last_ik_->status != qp::QpStatus::kSolved) ++telemetry_.qp_failures;
  IntegrateReferences(last_ik_->qvel_desired, measured_q_);
  ComputeFeedforward(last_ik_->qvel_desired);
  ComputeTorques(last_ik_->qvel_desired, measured_q_, measured_qdot_);
  return torque_;
}

void WalkingController::UpdateCommand(const WalkCommand& command) {
  const double walk_start_s = settings_.gait.stand_s + settings_.gait.step_in_place_s;
  // The envelope first: clamp and count.
  const CommandEnvelope& envelope = settings_.envelope;
  telemetry_.command_requested = command;
  auto bound = [](double value, double low, double high) {
    return std::isfinite(value) ? std::clamp(value, low, high) : 0.0;
  };
  WalkCommand bounded;
  bounded.vx_mps = bound(command.vx_mps, -envelope.max_backward_mps, envelope.max_forward_mps);
  bounded.vy_mps = bound(command.vy_mps, -envelope.max_lateral_mps, envelope.max_lateral_mps);
  bounded.yaw_rate_radps =
      bound(command.yaw_rate_radps, -envelope.max_yaw_rate_radps, envelope.max_yaw_rate_radps);
  if (bounded.vx_mps != command.vx_mps || bounded.vy_mps != command.vy_mps ||
      bounded.yaw_rate_radps != command.yaw_rate_radps) {
    ++telemetry_.command_clamps;
  }
  WalkCommand wanted = time_s_ >= walk_start_s && !stop_requested_ ? bounded : WalkCommand{};
  const double max_change = envelope.acceleration_mps2 * settings_.control_period_s;
  WalkCommand& applied = telemetry_.command_applied;
  applied.vx_mps += std::clamp(wanted.vx_mps - applied.vx_mps, -max_change, max_change);
  applied.vy_mps += std::clamp(wanted.vy_mps - applied.vy_mps, -max_change, max_change);
  const double max_yaw_change = envelope.yaw_acceleration_radps2 * settings_.control_period_s;
  applied.yaw_rate_radps += std::clamp(wanted.yaw_rate_radps - applied.yaw_rate_radps,
                                       -max_yaw_change, max_yaw_change);
  if (telemetry_.mode == GaitMode::kStepping) {
    telemetry_.heading_rad += applied.yaw_rate_radps * settings_.control_period_s;
  }
}

void WalkingController::StartStepping() {
  telemetry_.mode = GaitMode::kStepping;
  telemetry_.stance = Side::kLeft;
  // Standing between the feet, the CoM is half a width from either foot with no velocity: the
  // mid-step turning point of the P2 orbit. Start there, half-way through a left stance.
  step_start_offset_s_ = 0.5 * settings_.gait.step_time_s;
  telemetry_.time_in_step_s = step_start_offset_s_;
  time_since_touchdown_s_ = 1.0;  // the stance leg is already loaded: no Kd ramp
  swing_target_frozen_ = false;
  swing_.liftoff_W = kinematics_.site_pose(model_->sole_site(Side::kRight)).position_W;
  swing_.duration_s = settings_.gait.step_time_s - step_start_offset_s_;
}

double WalkingController::TimeToTouchdown_s() const {
  return std::max(0.0, settings_.gait.step_time_s - telemetry_.time_in_step_s);
}

double WalkingController::HeadingAhead_rad(double lookahead_s) const {
  return telemetry_.heading_rad + telemetry_.command_applied.yaw_rate_radps * lookahead_s;
}

Eigen::Vector2d WalkingController::LipVelocity() const {
  const Eigen::Vector3d stance_W =
      kinematics_.site_pose(model_->sole_site(telemetry_.stance)).position_W;
  if (settings_.footstep.velocity_source == VelocitySource::kComVelocity) {
    return kinematics_.com_velocity_W().head<2>();
  }
  // ALIP: L about the contact point = m z0 (v_x, v_y) rotated: L_y = m z v_x, L_x = -m z v_y.
  const Eigen::Vector3d momentum_W = kinematics_.angular_momentum_about_W(stance_W);
  const double scale = 1.0 / (model_->total_mass_kg() * settings_.gait.com_height_m);
  return Eigen::Vector2d(momentum_W.y() * scale, -momentum_W.x() * scale);
}

double WalkingController::Regulate(PlaneRegulator* regulator, bool enabled,
                                   const Eigen::Vector2d& x_pre, double mirror) {
  if (!enabled) return 0.0;
  // The frontal plane is mirrored on left stances so that a left/right-symmetric mismatch is one
  // constant correction to learn, not two of opposite sign.
  adaptation::Input input;
  input.x_pre = mirror * x_pre;
  input.vd_x_mps = telemetry_.command_applied.vx_mps;
  input.vd_y_mps = mirror * telemetry_.command_applied.vy_mps;
  const adaptation::Output output = regulator->network.Evaluate(input);
  regulator->hidden_this_step = output.hidden;
  return mirror * output.phi_m;
}

void WalkingController::Learn(PlaneRegulator* regulator, const Eigen::Vector2d& error,
                              double mirror) {
  if (regulator->has_last_step) {
    // The one-step sensitivity B, as in the notes. On the template plant the steady-state
    // direction (I - A - B K)^{-1} B reaches the exact floor (tests/lip), but on the robot it
    // measured worse: 60 s in place drifted 0.65 m against 0.24 m, lateral ||e|| 0.070 vs 0.057.
    regulator->network.Learn(regulator->hidden_last_step, mirror * error, step_map_.B);
  }
  regulator->hidden_last_step = regulator->hidden_this_step;
  regulator->has_last_step = true;
}

void WalkingController::SwitchStance() {
  // The state now is the measured pre-impact state of the step that ends: its error is what the
  // regulators learn from.
  telemetry_.last_error_x = sagittal_law_.Error(telemetry_.lip_x);
  telemetry_.last_error_y = frontal_law_.Error(telemetry_.lip_y, ToLipSide(telemetry_.stance));
  // The error at the end of this stance was caused by the phi that placed this stance foot,
  // i.e. the one evaluated during the PREVIOUS stance, on the other side: its output was mirrored
  // with that stance's sign, so d e / d(network output) = mirror_previous * B. (Using this
  // stance's sign, as before, ascended the gradient: the frontal phi ran to +-phi_max and the
  // width hit its clamp on most ticks. Measured at 0 m/s, 20 s: footstep clamps 8564 -> 0,
  // mean lateral ||e|| after 10 s 0.13 -> 0.03.)
  const double mirror_previous = telemetry_.stance == Side::kLeft ? 1.0 : -1.0;
  if (settings_.footstep.sagittal.adapt) {
    const Eigen::Map<const Eigen::Vector2d> weights(settings_.footstep.sagittal_error_weights.data());
    const Eigen::Vector2d weighted_error =
        weights.cwiseProduct(weights.cwiseProduct(telemetry_.last_error_x));
    Learn(&sagittal_regulator_, weighted_error, 1.0);
  }
  if (settings_.footstep.frontal.adapt) {
    Learn(&frontal_regulator_, telemetry_.last_error_y, mirror_previous);
  }

  const Side old_swing = robot::Other(telemetry_.stance);
  telemetry_.stance = old_swing;
  ++telemetry_.steps;
  telemetry_.time_in_step_s = 0.0;
  step_start_offset_s_ = 0.0;
  time_since_touchdown_s_ = 0.0;
  swing_target_frozen_ = false;
  const Side new_swing = robot::Other(telemetry_.stance);
  swing_.liftoff_W = kinematics_.site_pose(model_->sole_site(new_swing)).position_W;
  swing_.duration_s = settings_.gait.step_time_s;
  // The new swing ankle was limp: its reference restarts from where it is.
  for (int j : {robot::kAnklePitch, robot::kAnkleRoll}) {
    joint_reference_(model_->leg(new_swing, static_cast<robot::LegJoint>(j)).actuator_id) =
        measured_q_(model_->leg(new_swing, static_cast<robot::LegJoint>(j)).actuator_id);
  }
}

void WalkingController::PlanStep() {
  const Side stance = telemetry_.stance;
  const lip::Side lip_stance = ToLipSide(stance);
  const Eigen::Vector3d stance_W = kinematics_.site_pose(model_->sole_site(stance)).position_W;
  telemetry_.stance_foot_W = stance_W;
  // The LIP planes are those of the heading frame H: sagittal along the heading, frontal across,
  // at the heading of the step being planned (see WalkingSettings::turn_lookahead_steps).
  const Eigen::Matrix2d R_WH = HeadingRotation(HeadingAhead_rad(
      TimeToTouchdown_s() + settings_.gait.turn_lookahead_steps * settings_.gait.step_time_s));
  const Eigen::Vector2d com_rel =
      R_WH.transpose() * (kinematics_.com_position_W() - stance_W).head<2>();
  const Eigen::Vector2d velocity = R_WH.transpose() * LipVelocity();
  telemetry_.lip_x = Eigen::Vector2d(com_rel.x(), velocity.x());
  telemetry_.lip_y = Eigen::Vector2d(com_rel.y(), velocity.y());
  telemetry_.x_pre = lip::PredictPreImpact(lip_params_, telemetry_.lip_x, telemetry_.time_in_step_s);
  telemetry_.y_pre = lip::PredictPreImpact(lip_params_, telemetry_.lip_y, telemetry_.time_in_step_s);

  const WalkCommand& command = telemetry_.command_applied;
  sagittal_law_ = lip::SagittalFootstepLaw::Make(lip_params_, command.vx_mps, sagittal_K_);
  frontal_law_ = lip::FrontalFootstepLaw::Make(lip_params_, command.vy_mps,
                                               settings_.gait.step_width_m, frontal_K_);
  telemetry_.x_star = sagittal_law_.x_star;
  telemetry_.y_star = frontal_law_.Target(lip_stance);

  const double phase = telemetry_.time_in_step_s / settings_.gait.step_time_s;
  if (phase >= settings_.gait.swing_target_freeze_phase) swing_target_frozen_ = true;
  if (!swing_target_frozen_) {
    const double mirror = stance == Side::kLeft ? -1.0 : 1.0;
    telemetry_.phi_x_m =
        Regulate(&sagittal_regulator_, settings_.footstep.sagittal.adapt, telemetry_.x_pre, 1.0);
    telemetry_.phi_y_m =
        Regulate(&frontal_regulator_, settings_.footstep.frontal.adapt, telemetry_.y_pre, mirror);
    double u_x = sagittal_law_.Placement(telemetry_.x_pre, telemetry_.phi_x_m);
    double u_y = frontal_law_.Placement(telemetry_.y_pre, lip_stance, telemetry_.phi_y_m);
    // Keep the step inside what the legs can reach without crossing: the left foot lands to the
    // left of the right one and vice versa. Every clamp is counted.
    const double max_len = settings_.footstep.max_step_length_m;
    const double u_x_clamped = std::clamp(u_x, -max_len, max_len);
    const double lateral_sign = stance == Side::kRight ? 1.0 : -1.0;
    const double u_y_clamped =
        lateral_sign * std::clamp(lateral_sign * u_y, settings_.footstep.min_step_width_m,
                                  settings_.footstep.max_step_width_m);
    if (u_x_clamped != u_x || u_y_clamped != u_y || !std::isfinite(u_x) || !std::isfinite(u_y)) {
      ++telemetry_.footstep_clamps;
    }
    telemetry_.u_x_m = std::isfinite(u_x_clamped) ? u_x_clamped : 0.0;
    telemetry_.u_y_m =
        std::isfinite(u_y_clamped) ? u_y_clamped : lateral_sign * settings_.gait.step_width_m;
  }
  swing_.target_xy_W =
      stance_W.head<2>() + R_WH * Eigen::Vector2d(telemetry_.u_x_m, telemetry_.u_y_m);
  swing_.landing_z_m = stance_W.z() - settings_.gait.landing_depth_m;
  telemetry_.swing_target_W =
      Eigen::Vector3d(swing_.target_xy_W.x(), swing_.target_xy_W.y(), swing_.landing_z_m);
}

void WalkingController::FillIkTargets(ik::IkTargets* targets) {
  targets->torso_orientation_W = HeadingOrientation(telemetry_.heading_rad);
  targets->torso_angular_velocity_W =
      Eigen::Vector3d(0.0, 0.0, telemetry_.command_applied.yaw_rate_radps);
  if (telemetry_.mode != GaitMode::kStepping) {
    targets->double_support = true;
    targets->stance = Side::kLeft;
    targets->com_position_W = stand_com_W_;
    targets->com_velocity_W.setZero();
    return;
  }
  targets->double_support = false;
  targets->stance = telemetry_.stance;
  const Eigen::Vector3d com_W = kinematics_.com_position_W();
  // Horizontally the CoM is the pendulum's: foot placement, not the IK, steers it. The task only
  // asks the body to keep moving as the LIP does, and holds the height z0 over the stance foot.
  targets->com_position_W = com_W;
  targets->com_position_W.z() = telemetry_.stance_foot_W.z() + settings_.gait.com_height_m;
  targets->com_velocity_W = Eigen::Vector3d(telemetry_.lip_x.y(), telemetry_.lip_y.y(), 0.0);
  const double swing_t_s = telemetry_.time_in_step_s - step_start_offset_s_;
  trajectory::SwingSample sample = swing_.Evaluate(swing_t_s);
  const double finish = std::clamp(settings_.gait.swing_horizontal_finish_phase, 0.5, 1.0);
  if (finish < 1.0) {
    trajectory::SwingTrajectory horizontal = swing_;
    horizontal.duration_s = finish * swing_.duration_s;
    const trajectory::SwingSample fast = horizontal.Evaluate(swing_t_s);
    sample.position_W.head<2>() = fast.position_W.head<2>();
    sample.velocity_W.head<2>() = fast.velocity_W.head<2>();
    sample.acceleration_W.head<2>() = fast.acceleration_W.head<2>();
  }
  targets->swing_position_W = sample.position_W;
  telemetry_.swing_reference_W = sample.position_W;
  telemetry_.swing_foot_W =
      kinematics_.site_pose(model_->sole_site(robot::Other(telemetry_.stance))).position_W;
  targets->swing_velocity_W = sample.velocity_W;
  // The swing foot lands along the heading the robot will have at touchdown.
  targets->swing_orientation_W = HeadingOrientation(HeadingAhead_rad(TimeToTouchdown_s()));
}

void WalkingController::IntegrateReferences(const Eigen::VectorXd& qvel_desired,
                                            const JointVector& q) {
  const double dt = settings_.control_period_s;
  const double max_offset = settings_.pd.max_reference_offset_rad;
  for (int a = 0; a < kActuatorCount; ++a) {
    const robot::JointIndex& joint = model_->actuated(a);
    const double base = settings_.pd.reference_integration == ReferenceIntegration::kMeasured
                            ? q(a)
                            : joint_reference_(a);
    double reference = base + dt * qvel_desired(joint.dof_address);
    reference = std::clamp(reference, joint.position_min_rad, joint.position_max_rad);
    const double clamped = std::clamp(reference, q(a) - max_offset, q(a) + max_offset);
    if (clamped != reference) ++telemetry_.reference_clamps;
    joint_reference_(a) = clamped;
  }
  if (telemetry_.mode == GaitMode::kStepping) {
    // The stance ankle is limp; keep its reference on the measurement so that it is in sync when
    // the leg swings again.
    for (int j : {robot::kAnklePitch, robot::kAnkleRoll}) {
      const int a = model_->leg(telemetry_.stance, static_cast<robot::LegJoint>(j)).actuator_id;
      joint_reference_(a) = q(a);
    }
  }
}

void WalkingController::ComputeFeedforward(const Eigen::VectorXd& qvel_desired) {
  // Desired acceleration: the low-passed rate of change of the IK's velocity (the QP solution
  // is re-solved from the measured state every tick, so its raw difference is noisy).
  if (has_previous_qvel_desired_) {
    const double dt = settings_.control_period_s;
    const double alpha = dt / (dt + std::max(0.0, settings_.pd.feedforward_acceleration_filter_s));
    qacc_desired_ += alpha * ((qvel_desired - qvel_desired_previous_) / dt - qacc_desired_);
  }
  qvel_desired_previous_ = qvel_desired;
  has_previous_qvel_desired_ = true;
  feedforward_.setZero();
  if (!settings_.pd.swing_feedforward || telemetry_.mode != GaitMode::kStepping) return;
  const mjModel& m = model_->mj();
  mjData& d = dynamics_data_.mj();
  for (int i = 0; i < m.nq; ++i) d.qpos[i] = qpos_(i);
  for (int i = 0; i < m.nv; ++i) {
    d.qvel[i] = qvel_(i);
    d.qacc[i] = qacc_desired_(i);
  }
  mj_kinematics(&m, &d);
  mj_comPos(&m, &d);
  mj_comVel(&m, &d);
  // For the swing leg's joints (no contact on that leg) these rows are exactly the torques that
  // realize qddot_d given the base's motion; the stance leg's rows would need the contact force.
  mj_rne(&m, &d, 1, d.qfrc_inverse);
  for (int i = 0; i < m.nv; ++i) feedforward_(i) = settings_.pd.feedforward_scale * d.qfrc_inverse[i];
}

const JointGains& WalkingController::GainsFor(int actuator) const {
  for (Side side : {Side::kLeft, Side::kRight}) {
    for (int j = 0; j < robot::kLegJointCount; ++j) {
      if (model_->leg(side, static_cast<robot::LegJoint>(j)).actuator_id != actuator) continue;
      switch (j) {
        case robot::kHipRoll: return settings_.pd.hip_roll;
        case robot::kHipYaw: return settings_.pd.hip_yaw;
        case robot::kHipPitch: return settings_.pd.hip_pitch;
        case robot::kKnee: return settings_.pd.knee;
        default: return settings_.pd.ankle;
      }
    }
  }
  return settings_.pd.arm;
}

void WalkingController::ComputeTorques(const Eigen::VectorXd& qvel_desired, const JointVector& q,
                                       const JointVector& qdot) {
  const bool stepping = telemetry_.mode == GaitMode::kStepping;
  const Side stance = telemetry_.stance;
  // Right after touchdown the Kd term reacts to the impact and kicks the new stance leg into its
  // torque limits; ramping Kd in over a few milliseconds removes the bounce.
  const double kd_ramp =
      settings_.pd.stance_kd_ramp_s > 0.0
          ? std::min(1.0, time_since_touchdown_s_ / settings_.pd.stance_kd_ramp_s)
          : 1.0;
  for (int a = 0; a < kActuatorCount; ++a) {
    const robot::JointIndex& joint = model_->actuated(a);
    const JointGains& gains = GainsFor(a);
    double kd = gains.kd_Nms_per_rad;
    bool on_stance_leg = false;
    bool stance_ankle = false;
    if (stepping) {
      for (int j = 0; j < robot::kLegJointCount; ++j) {
        if (model_->leg(stance, static_cast<robot::LegJoint>(j)).actuator_id == a) {
          on_stance_leg = true;
          stance_ankle = j == robot::kAnklePitch || j == robot::kAnkleRoll;
        }
      }
    }
    if (stance_ankle) {  // underactuated walking: the stance ankle carries no torque
      torque_.torque_Nm(a) = 0.0;
      continue;
    }
    if (on_stance_leg) kd *= kd_ramp;
    bool on_swing_leg = false;
    if (stepping) {
      for (int j = 0; j < robot::kLegJointCount; ++j) {
        if (model_->leg(robot::Other(stance), static_cast<robot::LegJoint>(j)).actuator_id == a) {
          on_swing_leg = true;
        }
      }
    }
    const double feedforward = on_swing_leg ? feedforward_(joint.dof_address) : 0.0;
    const double tau = gains.kp_Nm_per_rad * (joint_reference_(a) - q(a)) +
                       kd * (qvel_desired(joint.dof_address) - qdot(a)) + feedforward;
    const double limited = std::clamp(tau, -joint.torque_limit_Nm, joint.torque_limit_Nm);
    if (limited != tau) ++telemetry_.torque_saturations;
    torque_.torque_Nm(a) = limited;
  }
}

}  // namespace lipwalk::control
