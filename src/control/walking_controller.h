#pragma once
// The walking controller of the paper, wired from its stages (see ../../README.md, "Controller"):
//
//   CommandShaper (envelope, rate limit, heading) -> VelocityTrim (integral on the walked speed)
//   -> GaitPhase (stance switch) ->
//   LipStateEstimator (LIP state, end-of-step prediction) -> FootstepPlanner (u = u* + K (x - x*)
//   + phi per plane, neural regulators on both planes) -> TaskReferences (CoM height, torso
//   upright, Bezier swing foot to u) -> QP inverse kinematics -> JointOutput (q_d, PD with
//   feed-forward, stance ankle limp).
//
// One Step() per control period, on the measurement's clock. Everything is allocated at
// construction; Step() does not allocate and its work is bounded (the QP has an iteration limit).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <random>

#include "control/command_shaper.h"
#include "control/footstep_planner.h"
#include "control/gait_phase.h"
#include "control/gravity_compensation.h"
#include "control/ground_estimator.h"
#include "control/joint_output.h"
#include "control/lip_state.h"
#include "control/robot_io.h"
#include "control/task_references.h"
#include "control/velocity_trim.h"
#include "control/walking_settings.h"
#include "estimation/state_estimator.h"
#include "ik/qp_ik.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace lipwalk::control {

// A measurement with a NaN or Inf anywhere is not used: the controller holds the last torques
// for that tick and counts it. After this many invalid measurements in a row (10 ms at 1 kHz)
// it goes to damping mode for good (a broken sensor, not a glitch); in damping mode a joint
// whose measured rate is not finite gets zero torque.
inline constexpr int kMaxConsecutiveInvalidMeasurements = 10;

// What the controller knows and decided this tick, for logs and tests.
struct ControllerTelemetry {
  GaitMode mode = GaitMode::kStanding;
  robot::Side stance = robot::Side::kLeft;
  double time_in_step_s = 0.0;
  int steps = 0;
  WalkCommand command_applied;  // after the start-up sequence and the rate limit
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
  Eigen::Vector2d ground_slope_W = Eigen::Vector2d::Zero();  // the fitted ground's dz/dx, dz/dy
  double ground_height_offset_m = 0.0;  // the CoM height reference's jump still to take in
  int early_touchdowns = 0;             // steps ended on contact above the planned landing
  int retimed_steps = 0;                // steps that ended at an adapted time (gait.timing.adapt)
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
  Eigen::Vector2d velocity_trim_H_mps = Eigen::Vector2d::Zero();  // added to the applied command
  int velocity_trim_limits = 0;   // touchdowns at which the speed trim reached its bound
  WalkCommand command_requested;  // the last command given to Step(), before clamping
};

class WalkingController {
 public:
  // `rng` draws the regulators' fixed input weights; it is not kept. `truth`: the simulator's
  // state, required (and only used) with `estimator: truth`; not owned.
  WalkingController(const robot::RobotModel& model, const WalkingSettings& settings,
                    std::mt19937_64& rng, const estimation::TruthSource* truth = nullptr);

  // One control tick. The first call starts the start-up sequence (stand, then step in place,
  // then follow the command).
  const TorqueCommand& Step(const Measurement& measurement, const WalkCommand& command);

  // Fail safe: from now on only joint damping (no position control), for a fall or a fault.
  void EnterDampingMode();
  // A clean stop: the command ramps to zero (at the acceleration limit) and the robot steps in
  // place; stopped() once it has and three more steps have settled it.
  void RequestStop() { gait_.RequestStop(); }
  bool stopped() const { return gait_.stopped(); }

  const ControllerTelemetry& telemetry() const { return telemetry_; }
  const ik::IkResult& last_ik() const { return *last_ik_; }
  const robot::Kinematics& kinematics() const { return kinematics_; }
  const estimation::StateEstimator& estimator() const { return estimator_; }
  const JointVector& joint_reference_rad() const { return output_.reference_rad(); }
  const WalkingSettings& settings() const { return settings_; }

 private:
  bool LoadMeasurement(const Measurement& measurement);
  const TorqueCommand& HandleInvalidMeasurement(const Measurement& measurement);
  void Start();
  void StartSwing();
  // `following_command`: past the start-up and not stopping (the speed trim learns only then).
  void EndStep(bool following_command);
  void PlanStep();
  // The step time the LIP plans for: gait.planned_touchdown_phase of the nominal T.
  double PlannedStepTime_s() const {
    return settings_.gait.planned_touchdown_phase * gait_.nominal_step_time_s();
  }
  bool SwingContactIsEarly() const;
  void FillIkTargets(ik::IkTargets* targets);
  void ComputeFeedforward(const Eigen::VectorXd& qvel_desired, double dt_s);
  void PublishTelemetry();

  const robot::RobotModel* model_;
  WalkingSettings settings_;
  robot::Kinematics kinematics_;
  estimation::StateEstimator estimator_;
  CommandShaper command_;
  VelocityTrim trim_;
  GaitPhase gait_;
  GroundEstimator ground_;
  LipStateEstimator lip_;
  FootstepPlanner footsteps_;
  TaskReferences references_;
  ik::QpInverseKinematics ik_;
  JointOutput output_;
  GravityCompensation gravity_;
  const ik::IkResult* last_ik_ = nullptr;

  // The swing leg's inverse-dynamics feed-forward.
  Eigen::VectorXd qvel_desired_previous_;
  Eigen::VectorXd qacc_desired_;
  Eigen::VectorXd feedforward_;               // nv
  Eigen::VectorXd feedforward_acceleration_;  // nv: what gravity_ is given
  bool has_previous_qvel_desired_ = false;

  Eigen::VectorXd qpos_;
  Eigen::VectorXd qvel_;
  Eigen::VectorXd qpos_reference_;  // full-size configuration the IK integrates from
  JointVector measured_q_ = JointVector::Zero();
  JointVector measured_qdot_ = JointVector::Zero();
  bool foot_contact_[2] = {true, true};
  double swing_contact_s_ = 0.0;   // how long the swing foot's contact has lasted (early contact)
  bool foothold_pending_ = false;  // the new stance sole becomes a foothold once settled

  bool started_ = false;
  double start_time_s_ = 0.0;
  double last_measurement_time_s_ = 0.0;
  Eigen::Vector3d stand_com_W_ = Eigen::Vector3d::Zero();
  ControllerTelemetry telemetry_;
};

}  // namespace lipwalk::control
