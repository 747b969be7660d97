// The stand-in's low-level API over MuJoCo (see standin_control.h for how it runs). The robot's
// side of Agility's protocol, simulated: it starts streaming once a client has sent a command,
// applies only commands with apply_command = true (otherwise its own controller holds it: here a
// joint PD on the `stand` keyframe, standing in for Agility's), clamps to its limits, and reports
// the limits roadrunner recorded from a live connection (the facts sheet, §4).

#include "lowlevelapi.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "control/robot_io.h"
#include "hardware/llapi_names.h"
#include "hardware/llapi_standin/standin_control.h"
#include "robot/robot_model.h"
#include "sim/mujoco_robot.h"

namespace lipwalk::hardware::standin {
namespace {

// Physics steps per published observation: the drives' law is evaluated at every one (2 kHz),
// the client's commands arrive at 1 kHz.
constexpr int kStepsPerCommand = kPhysicsStepsPerCommand;
// Agility's own controller while the client does not apply commands (its standing gains as
// roadrunner recorded them).
constexpr double kHoldKp_Nm_per_rad = 1000.0;
constexpr double kHoldKd_Nms_per_rad = 30.0;
constexpr double kErrorShutdownDelay_s = 1.0;  // not known for the real robot; a stand-in value

// Per motor, LLAPI order: torque (N m), damping (N m s/rad), velocity (rad/s) limits.
struct Limit {
  double torque, damping, velocity;
};
constexpr Limit kGear80{126.682458, 66.849046, 4.5814};
constexpr Limit kGear50Hip{79.176536, 26.112909, 7.3303};
constexpr Limit kGear16{216.927898, 38.05002, 8.5084};
constexpr Limit kGear16Knee{231.31695, 38.05002, 8.5084};
constexpr Limit kToe{41.975942, 28.553161, 11.5191};
constexpr std::array<Limit, NUM_MOTORS> kLimits = {
    kGear80,    kGear50Hip, kGear16,     kGear16Knee, kToe,       kToe,    kGear80,
    kGear50Hip, kGear16,    kGear16Knee, kToe,        kToe,       kGear80, kGear80,
    kGear50Hip, kGear80,    kGear80,     kGear80,     kGear50Hip, kGear80};

struct StandIn {
  std::string scene_path;
  std::unique_ptr<robot::RobotModel> model;
  std::unique_ptr<sim::MujocoRobot> robot;
  std::array<int, NUM_MOTORS> actuator{};  // LLAPI motor -> model actuator
  std::array<int, NUM_JOINTS> joint_qpos{};
  std::array<int, NUM_JOINTS> joint_dof{};
  std::array<double, NUM_MOTORS> stand_rad{};
  std::array<std::array<double, NUM_MOTORS>, kStepsPerCommand> applied_Nm{};
  llapi_limits_t limits{};
  llapi_observation_t latest{};
  llapi_command_t last_command{};
  const control::Measurement* measurement = nullptr;
  bool fresh = false;
  bool client_open = false;  // between llapi_init and llapi_free
  bool heard_client = false;
  bool dropped = false;
  bool frozen = false;
  bool error = false;
  long received = 0;
  long applied = 0;
};

StandIn& State() {
  static StandIn state;
  return state;
}

bool Streaming(const StandIn& s) {
  return s.client_open && s.robot != nullptr && s.heard_client && !s.dropped;
}

void Publish(StandIn& s) {
  const control::Measurement& m = *s.measurement;
  const mjData& d = s.robot->data().mj();
  llapi_observation_t& o = s.latest;
  o.time = m.time_s;
  o.error = s.error;
  for (int k = 0; k < 3; ++k) {
    o.base.translation[k] = d.qpos[k];
    o.base.linear_velocity[k] = d.qvel[k];
    o.base.angular_velocity[k] = d.qvel[3 + k];
    o.imu.angular_velocity[k] = m.imu_angular_velocity_B(k);
    o.imu.linear_acceleration[k] = m.imu_linear_acceleration_B(k);
    o.imu.magnetic_field[k] = 0.0;  // not simulated
  }
  o.base.orientation = {d.qpos[3], d.qpos[4], d.qpos[5], d.qpos[6]};
  o.imu.orientation = {m.imu_orientation_W.w(), m.imu_orientation_W.x(), m.imu_orientation_W.y(),
                       m.imu_orientation_W.z()};
  for (int i = 0; i < NUM_MOTORS; ++i) {
    const robot::JointIndex& joint = s.model->actuated(s.actuator[i]);
    o.motor.position[i] = d.qpos[joint.qpos_address];
    o.motor.velocity[i] = d.qvel[joint.dof_address];
    o.motor.torque[i] = m.joint_torque_Nm(s.actuator[i]);
  }
  for (int j = 0; j < NUM_JOINTS; ++j) {
    o.joint.position[j] = d.qpos[s.joint_qpos[j]];
    o.joint.velocity[j] = d.qvel[s.joint_dof[j]];
  }
  o.battery_charge = 100;
  s.fresh = true;
}

// One physics step under the drives: the command's law, or the robot's own standing hold.
void StepDrives(StandIn& s, const llapi_command_t& command, int step) {
  const mjData& d = s.robot->data().mj();
  control::TorqueCommand torque;
  for (int i = 0; i < NUM_MOTORS; ++i) {
    const robot::JointIndex& joint = s.model->actuated(s.actuator[i]);
    const double q = d.qpos[joint.qpos_address];
    const double qdot = d.qvel[joint.dof_address];
    double tau = 0.0;
    if (command.apply_command) {
      const llapi_motor_t& motor = command.motors[i];
      const double damping = std::clamp(motor.damping, 0.0, s.limits.damping_limit[i]);
      tau = motor.torque + damping * (motor.velocity - qdot);
    } else {
      tau = kHoldKp_Nm_per_rad * (s.stand_rad[i] - q) - kHoldKd_Nms_per_rad * qdot;
    }
    if (!std::isfinite(tau)) tau = 0.0;
    tau = std::clamp(tau, -s.limits.torque_limit[i], s.limits.torque_limit[i]);
    s.applied_Nm[step][i] = tau;
    torque.torque_Nm(s.actuator[i]) = tau;
  }
  s.robot->Write(torque);
  s.measurement = &s.robot->Read();
}

int FindJoint(const robot::RobotModel& model, const char* name) {
  const int id = mj_name2id(&model.mj(), mjOBJ_JOINT, name);
  if (id < 0) throw std::runtime_error(std::string("no joint '") + name + "'");
  return id;
}

void Start(StandIn& s) {
  const std::string path = s.scene_path.empty()
                               ? robot::RobotModel::DefaultScenePath(robot::RobotKind::kDigitV3)
                               : s.scene_path;
  s.model = std::make_unique<robot::RobotModel>(
      robot::RobotModel::Load(path, robot::RobotKind::kDigitV3));
  const double timestep = s.model->mj().opt.timestep;
  s.robot = std::make_unique<sim::MujocoRobot>(*s.model, timestep);
  for (int i = 0; i < NUM_MOTORS; ++i) {
    const int id = FindJoint(*s.model, LlapiMotorNames()[i].mjcf);
    s.actuator[i] = -1;
    for (int a = 0; a < control::kActuatorCount; ++a) {
      if (s.model->actuated(a).joint_id == id) s.actuator[i] = a;
    }
    if (s.actuator[i] < 0)
      throw std::runtime_error("joint '" + std::string(LlapiMotorNames()[i].mjcf) +
                               "' has no motor");
    s.stand_rad[i] = s.robot->data().mj().qpos[s.model->actuated(s.actuator[i]).qpos_address];
    s.limits.torque_limit[i] = kLimits[i].torque;
    s.limits.damping_limit[i] = kLimits[i].damping;
    s.limits.velocity_limit[i] = kLimits[i].velocity;
  }
  for (int j = 0; j < NUM_JOINTS; ++j) {
    const int id = FindJoint(*s.model, LlapiJointNames()[j].mjcf);
    s.joint_qpos[j] = s.model->mj().jnt_qposadr[id];
    s.joint_dof[j] = s.model->mj().jnt_dofadr[id];
  }
  s.measurement = &s.robot->Read();
  Publish(s);
}

}  // namespace

void SetScene(const std::string& path) { State().scene_path = path; }
void DropConnection(bool dropped) { State().dropped = dropped; }
void FreezeObservations(bool frozen) { State().frozen = frozen; }
void SetErrorFlag(bool error) { State().error = error; }
const sim::MujocoRobot* Robot() { return State().robot.get(); }
const llapi_command_t& LastCommand() { return State().last_command; }
const llapi_limits_t& Limits() { return State().limits; }
long CommandsReceived() { return State().received; }
long CommandsApplied() { return State().applied; }
const double* AppliedTorques(int step) { return State().applied_Nm.at(step).data(); }

}  // namespace lipwalk::hardware::standin

using lipwalk::hardware::standin::StandIn;
using lipwalk::hardware::standin::State;

extern "C" {

void llapi_init(const char* pub_addr) { llapi_init_custom(pub_addr, 25501, 25500); }

void llapi_init_custom(const char* pub_addr, int listen_port, int send_port) {
  StandIn& s = State();
  // A new client meets a new simulated robot, standing at its keyframe.
  s.robot.reset();
  s.model.reset();
  s.measurement = nullptr;
  s.fresh = false;
  s.heard_client = false;
  s.received = 0;
  s.applied = 0;
  s.last_command = llapi_command_t{};
  s.client_open = true;
  std::fprintf(stderr,
               "llapi stand-in: a simulated Digit v3 (MuJoCo), not a robot: commands 'to' %s:%d, "
               "observations 'on' 0.0.0.0:%d (no network used)\n",
               pub_addr == nullptr ? "(null)" : pub_addr, send_port, listen_port);
  try {
    lipwalk::hardware::standin::Start(s);
  } catch (const std::exception& e) {
    // A C function cannot throw: the robot just never answers, as an unreachable one would.
    std::fprintf(stderr, "llapi stand-in: cannot start the simulated robot: %s\n", e.what());
    s.robot.reset();
    s.model.reset();
  }
}

void llapi_free(void) {
  // The client goes away; the simulated robot stays (a test inspects it after the run) until the
  // next llapi_init.
  StandIn& s = State();
  s.client_open = false;
  s.heard_client = false;
}

int llapi_get_observation(llapi_observation_t* obs) {
  StandIn& s = State();
  if (obs == nullptr) return -1;
  if (!Streaming(s) || s.frozen || !s.fresh) return 0;
  *obs = s.latest;
  s.fresh = false;
  return 1;
}

const llapi_limits_t* llapi_get_limits(void) {
  const StandIn& s = State();
  return Streaming(s) ? &s.limits : nullptr;
}

double llapi_get_error_shutdown_delay(void) {
  return Streaming(State()) ? lipwalk::hardware::standin::kErrorShutdownDelay_s : -1.0;
}

void llapi_send_command(llapi_command_t* cmd) {
  StandIn& s = State();
  if (!s.client_open || s.robot == nullptr || s.dropped || cmd == nullptr) return;  // lost
  s.heard_client = true;
  s.last_command = *cmd;
  ++s.received;
  if (cmd->apply_command) ++s.applied;
  for (int k = 0; k < lipwalk::hardware::standin::kStepsPerCommand; ++k) {
    lipwalk::hardware::standin::StepDrives(s, *cmd, k);
  }
  lipwalk::hardware::standin::Publish(s);
}

bool llapi_connected(void) { return Streaming(State()); }

}  // extern "C"
