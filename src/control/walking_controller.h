#pragma once
// The walking controller, stage by stage as in the paper (see ../../README.md, "Controller"):
//
//   gait phase + stance switching  ->  LIP state of the CoM relative to the stance foot and its
//   end-of-step prediction  ->  footstep law u = u* + K (x - x*) + phi per plane (neural
//   regulator phi, frontal by default)  ->  task-space references (CoM height, torso upright,
//   Bezier swing foot to u)  ->  QP inverse kinematics  ->  q_d  ->  joint PD, stance ankle limp.
//
// One Step() per control tick (1 kHz). Everything is allocated at construction; Step() does
// not allocate and its work is bounded (the QP has an iteration limit).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <random>

#include "adaptation/neural_regulator.h"
#include "control/robot_io.h"
#include "ik/qp_ik.h"
#include "lip/footstep_controller.h"
#include "lip/lip_model.h"
#include "lip/step_gains.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "trajectory/swing_trajectory.h"

namespace lipwalk::control {

struct JointGains {
  double kp_Nm_per_rad = 0.0;
  double kd_Nms_per_rad = 0.0;
};

enum class VelocitySource {
  kAngularMomentum,  // ALIP: L about the contact point / (m z0); smooth under leg swing
  kComVelocity,      // the CoM velocity itself; jumps when the 12.9 kg leg swings
};

enum class ReferenceIntegration {
  kPreviousReference,  // q_d <- q_d + dt qdot_d, re-synchronized at stance switches
  kMeasured,           // q_d = q + dt qdot_d (the paper's text)
};

// The command envelope: a command outside it (or not finite: taken as 0) is clamped to it
// before the rate limit, and every tick that needed the clamp is counted
// (ControllerTelemetry::command_clamps); the walk runner prints one warning line per run.
// The defaults are the largest commands `lipwalk experiment envelope` walked for 20 s, each
// ramped to at these rate limits from stepping in place, with every smaller command walked too
// (README, "Speed envelope"): forward 1.0 (1.1 fell), backward 0.8 (0.9 fell), sideways 0.6 and
// yaw rate 1.0 (the largest tried), also 1.0 rad/s while walking at 0.5 m/s. Combinations beyond
// those (say vx 1.0 with vy 0.6) were not swept.
struct CommandEnvelope {
  double max_forward_mps = 1.0;
  double max_backward_mps = 0.8;   // |vx| for vx < 0
  double max_lateral_mps = 0.6;    // |vy|
  double max_yaw_rate_radps = 1.0;
  double acceleration_limit_mps2 = 0.5;      // rate limit on vx and vy
  double yaw_acceleration_limit_radps2 = 1.0;
};

struct WalkingSettings {
  double control_dt_s = 0.001;
  // Gait and LIP template.
  double step_time_s = 0.3;
  double step_width_m = 0.22;
  double com_height_m = 0.95;
  double swing_clearance_m = 0.09;
  double landing_depth_m = 0.003;
  // Earliest contact-triggered switch, fraction of T. At 0.6 the swing foot's first contact
  // (~0.83 T, while it was still 4-5 cm short of its target and the LIP prediction assumed T)
  // ended the step: every step landed ~4 cm off the plan in the same direction, a mismatch
  // xi = B * 4 cm that the deadbeat law turns into a -0.17 m/s bias, and the early load of a
  // still-moving leg saturated the hips. Waiting for 0.95 T lets the foot finish its motion
  // (a brief double support) and keeps the step time at what the LIP plans with.
  double touchdown_min_phase = 0.95;
  double late_touchdown_phase = 1.3;  // switch without contact at this fraction of T
  double swing_target_freeze_phase = 0.85;  // the landing point stops moving after this phase
  // The swing foot's horizontal motion runs on a faster clock than its vertical one and reaches
  // the landing point at this fraction of the swing; the last part of the swing only lowers the
  // foot. The foot then arrives over its target before it can touch (it touched at ~0.83 T
  // while still 4-5 cm short), and the sideways / fore-aft motion is over before the impact.
  // 0.85 rather than 0.7: a faster swing is a larger yaw reaction on the stance foot (the leg
  // accelerates forward 0.2 m beside it); ramping to 1.0 m/s at 0.1 m/s^2, 0.7 fell at 14.9 s
  // and 0.85 walked 70 s (both with hip yaw 600/30).
  double swing_horizontal_finish_phase = 0.85;
  double stand_s = 1.0;
  double step_in_place_s = 2.0;
  // While turning, the step is planned (LIP state, targets, placement) in the heading frame of
  // touchdown plus this many steps: the CoM velocity keeps its world direction through a stance
  // while the heading turns by yaw_rate * T, so a step planned in the heading of the moment
  // leaves a lateral velocity error of about -v sin(yaw_rate T) every step. Half a step past
  // touchdown is the mean heading of the next stance. Measured at vx 0.5, 1 rad/s (mean vy in the
  // heading frame over 10 s): the heading now -0.131 m/s, at touchdown (0) -0.099, 0.5 -0.023,
  // 1.0 +0.052.
  double turn_lookahead_steps = 0.5;
  CommandEnvelope envelope;
  // Footstep control.
  // Sagittal adaptation on by default: the template alone (with the defaults below) walks at
  // -0.035 m/s for a 0 command and 0.106 m/s for 0.2 (the deadbeat law leaves
  // e_inf = (I + A + BK) xi for the robot/LIP mismatch xi); with the regulator: -0.003 / 0.156 /
  // 0.208 / 0.261 / 0.313 m/s for 0 / 0.15 / 0.2 / 0.25 / 0.3 (last 10 s of 20 s segments).
  bool adapt_sagittal = true;
  bool adapt_frontal = true;
  // Weights (on p, on v) of the sagittal pre-impact error the regulator descends, |diag(w) e|^2.
  // One correction per step cannot null both components of a mismatch outside span(B); the
  // compromise of equal weights left a -0.006 m/s walk with a zero command (0.36 m a minute).
  // Measured at a zero command over 40 s: (1, 1) -0.0055 m/s, (0, 1) -0.012, (1, 0) +0.077,
  // (1.1, 1) -0.004, (1.2, 1) -0.003 m/s.
  Eigen::Vector2d sagittal_error_weights{1.2, 1.0};
  VelocitySource velocity_source = VelocitySource::kAngularMomentum;
  lip::StepGainConfig sagittal_gain;  // deadbeat (the paper) unless LQR is chosen
  lip::StepGainConfig frontal_gain;
  // phi_max 0.10 m: the sagittal mismatch to cancel is about 5-8 cm per step at 0.2-0.3 m/s
  // (0.05 capped the correction: 0.12 m/s for a 0.2 command).
  adaptation::RegulatorConfig regulator = [] {
    adaptation::RegulatorConfig config;
    config.phi_max_m = 0.10;
    return config;
  }();
  double max_step_length_m = 0.6;
  double min_step_width_m = 0.08;
  double max_step_width_m = 0.5;
  // Inverse kinematics and joint control.
  ik::IkSettings ik;
  ReferenceIntegration reference_integration = ReferenceIntegration::kPreviousReference;
  double max_reference_offset_rad = 0.5;
  JointGains hip_roll{500, 100};
  // Hip yaw 600/30, not 300/10: the hip yaws hold the torso's yaw against the swing leg's
  // reaction. With 300/10 the torso yawed +-0.2 rad each step at 0.8 m/s, the swing foot landed
  // 0.2 rad off its heading and the stance foot slipped 0.13 rad in yaw per step; the ramp to
  // 1.2 m/s fell at 13.3 s (600/30: +-0.08 rad, 0.06 rad landing, 0.06 rad slip, at 8-9 s).
  JointGains hip_yaw{600, 30};
  JointGains hip_pitch{600, 100};
  JointGains knee{600, 100};
  JointGains ankle{200, 5};
  JointGains arm{100, 10};
  double stance_kd_ramp_s = 0.015;
  // Feed-forward torque of the swing leg (and, while standing, of nothing): the rows of the
  // inverse dynamics M(q) qddot_d + c(q, qdot) for the swing leg's joints, qddot_d the low-passed
  // rate of change of the IK's qdot_d. Without it the PD alone must produce the torque that
  // accelerates the 12.9 kg leg and holds it against gravity: at Kp 600 that costs about 0.05 rad
  // of hip lag, 4-5 cm at the foot, and an early (and forward) touchdown.
  bool swing_feedforward = true;
  double feedforward_acceleration_filter_s = 0.01;  // time constant of the qddot_d low-pass
  double feedforward_scale = 1.0;
  double damping_mode_kd_Nms_per_rad = 20.0;
};

// Velocities in the heading frame H (x forward along the commanded heading, z up), yaw rate
// about z.
struct WalkCommand {
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double yaw_rate_radps = 0.0;
};


// A measurement with a NaN or Inf anywhere is not used: the controller holds the last torques
// for that tick and counts it. After this many invalid measurements in a row (10 ms at 1 kHz)
// it goes to damping mode for good (a broken sensor, not a glitch); in damping mode a joint
// whose measured rate is not finite gets zero torque.
inline constexpr int kMaxConsecutiveInvalidMeasurements = 10;

enum class GaitMode { kStanding, kStepping, kDamping };

// What the controller knows and decided this tick, for logs and tests.
struct ControllerTelemetry {
  GaitMode mode = GaitMode::kStanding;
  robot::Side stance = robot::Side::kLeft;
  double time_in_step_s = 0.0;
  int steps = 0;
  WalkCommand command_applied;          // after the start-up sequence and the rate limit
  Eigen::Vector2d lip_x = Eigen::Vector2d::Zero();  // sagittal (p, v) rel. stance foot, now
  Eigen::Vector2d lip_y = Eigen::Vector2d::Zero();  // frontal
  Eigen::Vector2d x_pre = Eigen::Vector2d::Zero();  // predicted pre-impact states
  Eigen::Vector2d y_pre = Eigen::Vector2d::Zero();
  Eigen::Vector2d x_star = Eigen::Vector2d::Zero();  // their targets
  Eigen::Vector2d y_star = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;  // commanded heading: the integral of the applied yaw rate
  double u_x_m = 0.0;
  double u_y_m = 0.0;
  double phi_x_m = 0.0;
  double phi_y_m = 0.0;
  // Pre-impact errors measured at the last touchdown (the paper's ||e||).
  Eigen::Vector2d last_error_x = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_error_y = Eigen::Vector2d::Zero();
  Eigen::Vector3d stance_foot_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d swing_target_W = Eigen::Vector3d::Zero();     // landing point
  Eigen::Vector3d swing_reference_W = Eigen::Vector3d::Zero();  // trajectory sample now
  Eigen::Vector3d swing_foot_W = Eigen::Vector3d::Zero();       // measured
  // Counters of every safety action taken (none is silent).
  int qp_failures = 0;
  int torque_saturations = 0;
  int footstep_clamps = 0;
  int reference_clamps = 0;
  int late_touchdowns = 0;
  int invalid_measurements = 0;
  int consecutive_invalid_measurements = 0;  // now; reaching kMax... means damping mode
  bool invalid_measurement_fault = false;    // damping mode was entered for invalid measurements
  int command_clamps = 0;                    // ticks whose command was outside the envelope
  WalkCommand command_requested;             // the last command given to Step(), before clamping
};

class WalkingController {
 public:
  // `rng` draws the regulators' fixed input weights; it is not kept.
  WalkingController(const robot::RobotModel& model, const WalkingSettings& settings,
                    std::mt19937_64& rng);

  // One control tick. The first call starts the start-up sequence (stand, then step in place,
  // then follow the command).
  const TorqueCommand& Step(const Measurement& measurement, const WalkCommand& command);

  // Fail safe: from now on only joint damping (no position control), for a fall or a fault.
  void EnterDampingMode() { telemetry_.mode = GaitMode::kDamping; }
  // A clean stop: the command ramps to zero (at the acceleration limit) and the robot steps in
  // place; stopped() once it has and three more steps have settled it.
  void RequestStop() { stop_requested_ = true; }
  bool stopped() const { return stopped_; }

  const ControllerTelemetry& telemetry() const { return telemetry_; }
  const ik::IkResult& last_ik() const { return *last_ik_; }
  const robot::Kinematics& kinematics() const { return kinematics_; }
  const JointVector& joint_reference_rad() const { return joint_reference_; }
  const WalkingSettings& settings() const { return settings_; }

 private:
  struct PlaneRegulator {
    adaptation::NeuralRegulator network;
    adaptation::Hidden hidden_this_step;  // from the last Evaluate of the running step
    adaptation::Hidden hidden_last_step;  // the one whose phi placed the foot last touchdown
    bool has_last_step = false;
  };

  bool LoadMeasurement(const Measurement& measurement);
  void StartStepping();
  void SwitchStance();
  void UpdateCommand(const WalkCommand& command);
  void PlanStep();
  void FillIkTargets(ik::IkTargets* targets);
  void IntegrateReferences(const Eigen::VectorXd& qvel_desired, const JointVector& q);
  void ComputeTorques(const Eigen::VectorXd& qvel_desired, const JointVector& q,
                      const JointVector& qdot);
  double Regulate(PlaneRegulator* regulator, bool enabled, const Eigen::Vector2d& x_pre,
                  double mirror);
  void Learn(PlaneRegulator* regulator, const Eigen::Vector2d& error, double mirror);
  // The planned end of this step, from now (0 once it is due).
  double TimeToTouchdown_s() const;
  // The commanded heading `lookahead_s` from now, at the current yaw rate.
  double HeadingAhead_rad(double lookahead_s) const;
  Eigen::Vector2d LipVelocity() const;
  const JointGains& GainsFor(int actuator) const;

  void ComputeFeedforward(const Eigen::VectorXd& qvel_desired);

  const robot::RobotModel* model_;
  WalkingSettings settings_;
  robot::RobotData dynamics_data_;  // the controller's own mjData for the inverse dynamics
  Eigen::VectorXd qvel_desired_previous_;
  Eigen::VectorXd qacc_desired_;
  Eigen::VectorXd feedforward_;  // nv
  bool has_previous_qvel_desired_ = false;
  lip::LipParams lip_params_;
  lip::StepToStep step_map_;
  Eigen::RowVector2d sagittal_K_;
  Eigen::RowVector2d frontal_K_;
  robot::Kinematics kinematics_;
  ik::QpInverseKinematics ik_;
  PlaneRegulator sagittal_regulator_;
  PlaneRegulator frontal_regulator_;
  const ik::IkResult* last_ik_ = nullptr;

  Eigen::VectorXd qpos_;
  Eigen::VectorXd qvel_;
  Eigen::VectorXd qpos_reference_;  // full-size configuration the IK integrates from
  JointVector joint_reference_ = JointVector::Zero();
  JointVector measured_q_ = JointVector::Zero();
  JointVector measured_qdot_ = JointVector::Zero();
  TorqueCommand torque_;

  bool started_ = false;
  double start_time_s_ = 0.0;
  double time_s_ = 0.0;
  Eigen::Vector3d stand_com_W_ = Eigen::Vector3d::Zero();
  bool stop_requested_ = false;
  bool stopped_ = false;
  int steps_since_stop_ = 0;
  double step_start_offset_s_ = 0.0;  // the first step starts half-way (see StartStepping)
  double time_since_touchdown_s_ = 0.0;
  bool swing_target_frozen_ = false;
  lip::SagittalFootstepLaw sagittal_law_;
  lip::FrontalFootstepLaw frontal_law_;
  trajectory::SwingTrajectory swing_;
  bool foot_contact_[2] = {true, true};
  ControllerTelemetry telemetry_;
};

}  // namespace lipwalk::control
