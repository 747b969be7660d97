#include "control/walking_controller.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"

namespace lipwalk::control {
namespace {

using robot::Side;

bool AllFinite(const Measurement& m) {
  return m.joint_position_rad.allFinite() && m.joint_velocity_radps.allFinite() &&
         m.passive_position_rad.allFinite() && m.passive_velocity_radps.allFinite() &&
         m.joint_torque_Nm.allFinite() && m.imu_orientation_W.coeffs().allFinite() &&
         m.imu_angular_velocity_B.allFinite() && m.imu_linear_acceleration_B.allFinite() &&
         m.base_position_W.allFinite() && m.base_linear_velocity_W.allFinite() &&
         std::isfinite(m.time_s);
}

// The IK integrates over the one control period.
ik::IkSettings IkSettingsFor(const WalkingSettings& settings) {
  ik::IkSettings ik = settings.ik;
  ik.dt_s = settings.control_period_s;
  return ik;
}

}  // namespace

WalkingController::WalkingController(const robot::RobotModel& model,
                                     const WalkingSettings& settings, std::mt19937_64& rng,
                                     const estimation::TruthSource* truth)
    : model_(&model),
      settings_(settings),
      kinematics_(model),
      estimator_(model, settings.estimator, settings.estimation, truth),
      command_(settings.envelope),
      trim_(settings.footstep.velocity_trim),
      gait_(settings.gait, settings.ground),
      ground_(settings.ground),
      lip_(model, settings.gait, settings.footstep.velocity_source),
      footsteps_(settings, rng),
      references_(settings.gait, settings.ground),
      ik_(model, IkSettingsFor(settings)),
      output_(model, settings.pd, settings.control_period_s),
      gravity_(model),
      qvel_desired_previous_(Eigen::VectorXd::Zero(model.nv())),
      qacc_desired_(Eigen::VectorXd::Zero(model.nv())),
      feedforward_(Eigen::VectorXd::Zero(model.nv())),
      feedforward_acceleration_(Eigen::VectorXd::Zero(model.nv())),
      qpos_(Eigen::VectorXd::Zero(model.nq())),
      qvel_(Eigen::VectorXd::Zero(model.nv())),
      qpos_reference_(Eigen::VectorXd::Zero(model.nq())) {
  if (model.nu() != kActuatorCount) {
    throw InputError("walking controller: the model has " + std::to_string(model.nu()) +
                     " actuators, expected " + std::to_string(kActuatorCount));
  }
}

void WalkingController::EnterDampingMode() {
  gait_.EnterDamping();
  telemetry_.mode = GaitMode::kDamping;
}

bool WalkingController::LoadMeasurement(const Measurement& m) {
  if (!AllFinite(m) || !estimator_.Accepts(m)) return false;
  // The base and the contacts: the state estimator's (src/estimation), from the measurement.
  const estimation::StateEstimate& base = estimator_.Update(m);
  measured_q_ = m.joint_position_rad;
  measured_qdot_ = m.joint_velocity_radps;
  qpos_.head<3>() = base.position_W;
  const Eigen::Quaterniond q = base.orientation_W.normalized();
  qpos_(3) = q.w();
  qpos_(4) = q.x();
  qpos_(5) = q.y();
  qpos_(6) = q.z();
  qvel_.head<3>() = base.linear_velocity_W;
  qvel_.segment<3>(3) = base.angular_velocity_B;  // MuJoCo's free joint: body-frame rates
  WriteMeasuredJoints(*model_, m, qpos_, qvel_);
  foot_contact_[0] = base.contact[0];
  foot_contact_[1] = base.contact[1];
  // Digit v3's rods are not measured: the kinematics places them from the closures.
  kinematics_.UpdatePlacingRods(qpos_, qvel_);
  if (!model_->rods().empty()) qpos_ = kinematics_.qpos();
  return true;
}

const TorqueCommand& WalkingController::HandleInvalidMeasurement(const Measurement& measurement) {
  // Hold the last torques for this tick and count it; too many in a row is a fault: damping
  // mode (on the joint rates that are still finite, or in the drives on their own encoders).
  ++telemetry_.invalid_measurements;
  ++telemetry_.consecutive_invalid_measurements;
  if (telemetry_.consecutive_invalid_measurements >= kMaxConsecutiveInvalidMeasurements &&
      gait_.mode() != GaitMode::kDamping) {
    EnterDampingMode();
    telemetry_.invalid_measurement_fault = true;
  }
  if (gait_.mode() == GaitMode::kDamping) {
    return output_.DampingTorques(measurement.joint_velocity_radps);
  }
  return output_.torque();
}

void WalkingController::Start() {
  // Standing: hold the CoM where it starts (aiming at the feet's midpoint rolls the feet).
  stand_com_W_ = kinematics_.com_position_W();
  const Eigen::Vector3d left_W = kinematics_.site_pose(model_->sole_site(Side::kLeft)).position_W;
  const Eigen::Vector3d right_W = kinematics_.site_pose(model_->sole_site(Side::kRight)).position_W;
  ground_.Reset(left_W, right_W, left_W);  // stepping starts on the left stance
  qpos_reference_ = qpos_;
  output_.Reset(measured_q_);
}

void WalkingController::StartSwing() {
  footsteps_.SetStepTime(PlannedStepTime_s());
  references_.StartSwing(kinematics_.site_pose(model_->sole_site(gait_.swing())).position_W,
                         gait_.swing_duration_s());
}

void WalkingController::EndStep(bool following_command) {
  // The LIP state of the last tick is the measured pre-impact state of the step that ends.
  footsteps_.OnTouchdown(lip_.states(), gait_.stance());
  // The start-up's and a stop's transients are not a bias: the trim learns only while the
  // command is followed.
  trim_.OnTouchdown(kinematics_.com_position_W().head<2>(), command_.heading_rad(),
                    following_command);
  gait_.SwitchStance(settings_.gait.NominalStepTime_s(command_.applied().vx_mps));
  swing_contact_s_ = 0.0;
  // The new stance sole, where it really is: the ground's reference (a foothold once settled).
  foothold_pending_ = true;
  ground_.OnTouchdown(kinematics_.site_pose(model_->sole_site(gait_.stance())).position_W,
                      kinematics_.com_position_W().head<2>());
  StartSwing();
  output_.ResyncAnkle(gait_.swing(), measured_q_);
}

bool WalkingController::SwingContactIsEarly() const {
  // Contact above the planned landing: the ground is higher there (a step, a bump, uphill).
  if (!(settings_.ground.early_contact_height_m > 0.0)) return false;
  if (!foot_contact_[static_cast<int>(gait_.swing())] ||
      swing_contact_s_ < settings_.ground.early_contact_confirm_s) {
    return false;
  }
  const double sole_z_m = kinematics_.site_pose(model_->sole_site(gait_.swing())).position_W.z();
  return sole_z_m > references_.swing_target_W().z() + references_.landing_depth_m() +
                        settings_.ground.early_contact_height_m;
}

void WalkingController::PlanStep() {
  // The step is planned in the heading the robot will have half a step past touchdown.
  const double planning_heading_rad =
      command_.HeadingAhead_rad(gait_.TimeToTouchdown_s() +
                                settings_.gait.turn_lookahead_steps * gait_.nominal_step_time_s());
  // The planner sees the step as the LIP will live it: ending at planned_touchdown_phase of it.
  const double planned = settings_.gait.planned_touchdown_phase;
  const double planned_end_s = planned * gait_.step_end_s();
  const LipPlaneStates& lip = lip_.Update(kinematics_, gait_.stance(), planning_heading_rad,
                                          std::max(0.0, planned_end_s - gait_.time_in_step_s()));
  footsteps_.Plan(lip, gait_.stance(), trim_.Trimmed(command_.applied()),
                  StepClock{gait_.time_in_step_s(), PlannedStepTime_s(), planned_end_s});
  const FootstepPlan& plan = footsteps_.plan();
  if (plan.step_end_s != planned_end_s) {
    // Timing adaptation moved the end: the swing's path is stretched to it.
    gait_.SetStepEnd(plan.step_end_s / planned);
    references_.SetSwingDuration(gait_.swing_duration_s());
  }
  references_.SetLandingDepth(settings_.gait.LandingDepth_m(command_.applied().vx_mps));
  references_.SetLanding(lip.stance_foot_W, lip.R_WH, Eigen::Vector2d(plan.u_x_m, plan.u_y_m),
                         ground_.slope());
}

void WalkingController::FillIkTargets(ik::IkTargets* targets) {
  const double heading = command_.heading_rad();
  const double yaw_rate = command_.applied().yaw_rate_radps;
  if (!gait_.stepping()) {
    references_.FillStanding({stand_com_W_}, heading, yaw_rate, targets);
    return;
  }
  const LipPlaneStates& lip = lip_.states();
  const Eigen::Vector3d& com_W = kinematics_.com_position_W();
  TaskReferences::Stepping state{gait_.stance(),
                                 com_W,
                                 lip.stance_foot_W,
                                 Eigen::Vector2d(lip.x.y(), lip.y.y()),
                                 gait_.swing_time_s(),
                                 command_.HeadingAhead_rad(gait_.TimeToTouchdown_s()),
                                 ground_.ReferenceHeightAt(lip.stance_foot_W, com_W.head<2>()),
                                 ground_.slope(),
                                 kinematics_.com_velocity_W().head<2>()};
  references_.FillStepping(state, heading, yaw_rate, targets);
  telemetry_.swing_foot_W = kinematics_.site_pose(model_->sole_site(gait_.swing())).position_W;
}

const TorqueCommand& WalkingController::Step(const Measurement& measurement,
                                             const WalkCommand& command) {
  // The controller runs on the measurement's clock: a measurement that is not newer than the
  // last one (stale, or out of order) is invalid like a non-finite one.
  const double dt_s =
      started_ ? measurement.time_s - last_measurement_time_s_ : settings_.control_period_s;
  if (!(dt_s > 0.0) || !LoadMeasurement(measurement)) {
    return HandleInvalidMeasurement(measurement);
  }
  last_measurement_time_s_ = measurement.time_s;
  telemetry_.consecutive_invalid_measurements = 0;
  if (gait_.mode() == GaitMode::kDamping) return output_.DampingTorques(measured_qdot_);
  if (!started_) {
    started_ = true;
    start_time_s_ = measurement.time_s;
    Start();
  }
  const double time_s = measurement.time_s - start_time_s_;
  const double walk_start_s = settings_.gait.stand_s + settings_.gait.step_in_place_s;
  const bool following_command = time_s >= walk_start_s && !gait_.stop_requested();
  command_.Update(command, following_command, gait_.stepping(), dt_s);

  if (gait_.MaybeStartStepping(time_s,
                               settings_.gait.NominalStepTime_s(command_.applied().vx_mps))) {
    StartSwing();
  }
  if (gait_.stepping()) {
    trim_.Accumulate(command_.applied(), command_.heading_rad(), dt_s);
    ground_.Update(dt_s);
    swing_contact_s_ =
        foot_contact_[static_cast<int>(gait_.swing())] ? swing_contact_s_ + dt_s : 0.0;
    if (gait_.AdvanceStep(foot_contact_[static_cast<int>(gait_.swing())], SwingContactIsEarly(),
                          dt_s)) {
      EndStep(following_command);
    }
    if (foothold_pending_ && gait_.time_since_touchdown_s() >= settings_.ground.foothold_delay_s) {
      foothold_pending_ = false;
      ground_.OnSettled(kinematics_.site_pose(model_->sole_site(gait_.stance())).position_W,
                        kinematics_.com_position_W().head<2>());
    }
    // A clean stop keeps stepping in place, the stable state of an underactuated walker
    // (standing on the ankles after walking oscillated and fell).
    gait_.UpdateStopped(command_.applied().vx_mps, command_.applied().vy_mps);
    PlanStep();
  }

  ik::IkTargets targets;
  FillIkTargets(&targets);
  // The IK integrates the actuated joints from the reference (or the measurement); the floating
  // base always from the measurement.
  qpos_reference_ = qpos_;
  if (settings_.pd.reference_integration != ReferenceIntegration::kMeasured) {
    for (int a = 0; a < kActuatorCount; ++a) {
      qpos_reference_(model_->actuated(a).qpos_address) = output_.reference_rad()(a);
    }
  }
  last_ik_ = &ik_.Solve(kinematics_, targets, qpos_reference_);
  if (last_ik_->status != qp::QpStatus::kSolved) ++telemetry_.qp_failures;
  const Eigen::VectorXd& qvel_desired = last_ik_->qvel_desired;
  output_.IntegrateReference(qvel_desired, measured_q_, gait_.stepping(), gait_.stance());
  ComputeFeedforward(qvel_desired, dt_s);
  output_.Torques(qvel_desired, measured_q_, measured_qdot_, feedforward_, gait_.stepping(),
                  gait_.stance(), gait_.time_since_touchdown_s());
  PublishTelemetry();
  return output_.torque();
}

void WalkingController::ComputeFeedforward(const Eigen::VectorXd& qvel_desired, double dt_s) {
  // Desired acceleration: the low-passed rate of change of the IK's velocity (the QP solution
  // is re-solved from the measured state every tick, so its raw difference is noisy).
  if (has_previous_qvel_desired_) {
    const double dt = dt_s;
    const double alpha = dt / (dt + std::max(0.0, settings_.pd.feedforward_acceleration_filter_s));
    qacc_desired_ += alpha * ((qvel_desired - qvel_desired_previous_) / dt - qacc_desired_);
  }
  qvel_desired_previous_ = qvel_desired;
  has_previous_qvel_desired_ = true;
  feedforward_.setZero();
  const bool stepping = gait_.stepping();
  if (settings_.pd.gravity_feedforward) {
    // Every motor, through the closures; the IK's acceleration too when swing feed-forward is on.
    if (settings_.pd.swing_feedforward && stepping) {
      feedforward_acceleration_ = settings_.pd.feedforward_scale * qacc_desired_;
    } else {
      feedforward_acceleration_.setZero();
    }
    // A vertical spring-damper on the CoM through the ground's force (zero gains: the weight).
    const double gravity_mps2 = -model_->mj().opt.gravity[2];
    const double height_error_m = lip_.states().stance_foot_W.z() + settings_.gait.com_height_m -
                                  kinematics_.com_position_W().z();
    const double vertical_acceleration_mps2 =
        stepping ? settings_.pd.support_height_kp_per_s2 * height_error_m -
                       settings_.pd.support_height_kd_per_s * kinematics_.com_velocity_W().z()
                 : 0.0;
    const double support_scale =
        std::clamp((gravity_mps2 + vertical_acceleration_mps2) / gravity_mps2, 0.0, 2.0);
    feedforward_ = gravity_.Compute(kinematics_, feedforward_acceleration_, !stepping,
                                    gait_.stance(), support_scale);
    return;
  }
  if (!settings_.pd.swing_feedforward || !stepping) return;
  // For the swing leg's joints (no contact on that leg) these rows are exactly the torques that
  // realize qddot_d given the base's motion; the stance leg's rows would need the contact force.
  const Eigen::VectorXd& inverse_dynamics = kinematics_.InverseDynamics(qacc_desired_);
  const robot::Side swing = gait_.swing();
  for (int j = 0; j < robot::kLegJointCount; ++j) {
    const int dof = model_->leg(swing, static_cast<robot::LegJoint>(j)).dof_address;
    feedforward_(dof) = settings_.pd.feedforward_scale * inverse_dynamics(dof);
  }
}

void WalkingController::PublishTelemetry() {
  ControllerTelemetry& t = telemetry_;
  t.mode = gait_.mode();
  t.stance = gait_.stance();
  t.time_in_step_s = gait_.time_in_step_s();
  t.steps = gait_.steps();
  t.late_touchdowns = gait_.late_touchdowns();
  t.command_applied = command_.applied();
  t.command_requested = command_.requested();
  t.command_clamps = command_.clamps();
  t.velocity_trim_H_mps = trim_.trim_H_mps();
  t.velocity_trim_limits = trim_.limits();
  t.heading_rad = command_.heading_rad();
  const LipPlaneStates& lip = lip_.states();
  t.lip_x = lip.x;
  t.lip_y = lip.y;
  t.x_pre = lip.x_pre;
  t.y_pre = lip.y_pre;
  t.stance_foot_W = lip.stance_foot_W;
  t.ground_slope_W = ground_.slope();
  t.ground_height_offset_m = ground_.height_offset_m();
  t.early_touchdowns = gait_.early_touchdowns();
  t.retimed_steps = gait_.retimed_steps();
  const FootstepPlan& plan = footsteps_.plan();
  t.x_star = plan.x_star;
  t.y_star = plan.y_star;
  t.u_x_m = plan.u_x_m;
  t.u_y_m = plan.u_y_m;
  t.phi_x_m = plan.phi_x_m;
  t.phi_y_m = plan.phi_y_m;
  t.last_error_x = footsteps_.last_error_x();
  t.last_error_y = footsteps_.last_error_y();
  t.footstep_clamps = footsteps_.clamps();
  t.swing_target_W = references_.swing_target_W();
  t.swing_reference_W = references_.swing_reference_W();
  t.reference_clamps = output_.reference_clamps();
  t.torque_saturations = output_.torque_saturations();
}

}  // namespace lipwalk::control
