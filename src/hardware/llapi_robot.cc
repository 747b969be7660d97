#include "hardware/llapi_robot.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <thread>

#include "common/error.h"

// Agility's header (or lipwalk's stand-in of it) is C; its functions have C linkage.
extern "C" {
#include "lowlevelapi.h"
}

namespace lipwalk::hardware {
namespace {

// The layout the facts sheet measured for Agility's header (x86-64): a header that differs is
// not the API this backend was written for.
static_assert(NUM_MOTORS == kLlapiMotorCount && NUM_JOINTS == kLlapiJointCount);
static_assert(sizeof(llapi_observation_t) == 872);
static_assert(offsetof(llapi_observation_t, motor.position) == 224);
static_assert(offsetof(llapi_observation_t, joint.position) == 704);
static_assert(sizeof(llapi_limits_t) == 480);
static_assert(sizeof(llapi_command_t) == 485);

std::string Format(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

}  // namespace

struct LlapiRobot::Api {
  llapi_observation_t observation{};
  llapi_command_t command{};
};

const char* FaultCauseName(FaultCause cause) {
  switch (cause) {
    case FaultCause::kNone: return "none";
    case FaultCause::kStaleObservation: return "stale_observation";
    case FaultCause::kErrorFlag: return "error_flag";
    case FaultCause::kConnectionLost: return "connection_lost";
    case FaultCause::kReadError: return "read_error";
    case FaultCause::kInvalidTorque: return "invalid_torque";
    case FaultCause::kSlowTick: return "slow_tick";
    case FaultCause::kEndOfRun: return "end_of_run";
  }
  return "unknown";
}

LlapiRobot::LlapiRobot(const robot::RobotModel& model, const LlapiSettings& settings,
                       const LlapiMaps& maps)
    : model_(&model), settings_(settings), maps_(maps), api_(std::make_unique<Api>()) {
  if (!(settings.stale_timeout_s > 0.0) || !(settings.connect_timeout_s > 0.0)) {
    throw InputError("llapi settings: stale_timeout_s " + Format(settings.stale_timeout_s) +
                     " and connect_timeout_s " + Format(settings.connect_timeout_s) +
                     " must be > 0");
  }
  if (!(settings.drive_damping_fraction >= 0.0 && settings.drive_damping_fraction <= 1.0) ||
      !(settings.fault_damping_fraction > 0.0 && settings.fault_damping_fraction <= 1.0)) {
    throw InputError("llapi settings: drive_damping_fraction " +
                     Format(settings.drive_damping_fraction) + " must be in [0, 1], " +
                     "fault_damping_fraction " + Format(settings.fault_damping_fraction) +
                     " in (0, 1] (fractions of the drives' damping limits)");
  }
}

LlapiRobot::~LlapiRobot() {
  if (initialized_) llapi_free();
}

void LlapiRobot::Connect() {
  llapi_init_custom(settings_.address.c_str(), settings_.listen_port, settings_.send_port);
  initialized_ = true;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(settings_.connect_timeout_s));
  bool observed = false;
  // Agility's idiom: the robot answers a client that sends (unapplied) commands.
  while (Clock::now() < deadline) {
    SendIdle();
    if (llapi_get_observation(&api_->observation) == 1) observed = true;
    if (observed && llapi_get_limits() != nullptr) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const std::string robot_name = settings_.address + ":" + std::to_string(settings_.send_port);
  if (!observed) {
    throw RunError("no observation from the robot at " + robot_name + " within " +
                   Format(settings_.connect_timeout_s) + " s (listening on port " +
                   std::to_string(settings_.listen_port) +
                   "; is the robot's [lowlevelapi] enabled with listen-port " +
                   std::to_string(settings_.send_port) + ", send-port " +
                   std::to_string(settings_.listen_port) + "?)");
  }
  if (llapi_get_limits() == nullptr) {
    throw RunError("the robot at " + robot_name + " sent observations but no motor limits within " +
                   Format(settings_.connect_timeout_s) + " s");
  }
  ReadLimits();
  Convert();
  last_new_observation_ = Clock::now();
  have_observation_ = true;
}

void LlapiRobot::ReadLimits() {
  const llapi_limits_t& limits = *llapi_get_limits();
  limit_warnings_.clear();
  for (int i = 0; i < kLlapiMotorCount; ++i) {
    const int a = maps_.motors()[i].model_index;
    const double model_limit = model_->actuated(a).torque_limit_Nm;
    const double robot_limit = limits.torque_limit[i];
    robot_torque_limit_(a) = robot_limit;
    damping_limit_(a) = std::max(0.0, limits.damping_limit[i]);
    drive_damping_[i] = settings_.drive_damping_fraction * damping_limit_(a);
    fault_damping_[i] = settings_.fault_damping_fraction * damping_limit_(a);
    const std::string motor =
        "motor " + std::to_string(i) + " (" + LlapiMotorNames()[i].llapi + ")";
    if (!(robot_limit > 0.0)) {
      // The stream's comment block lacked it (reads 0): the model's limit is all we have.
      torque_limit_(a) = model_limit;
      limit_warnings_.push_back(motor +
                                ": the robot sent no torque limit; clamping at the model's " +
                                Format(model_limit) + " N m");
      continue;
    }
    torque_limit_(a) = std::min(robot_limit, model_limit);
    if (std::abs(robot_limit - model_limit) > settings_.limit_mismatch_fraction * model_limit) {
      limit_warnings_.push_back(motor + ": the robot's torque limit " + Format(robot_limit) +
                                " N m differs from the model's " + Format(model_limit) +
                                " N m (model file '" + model_->path() +
                                "'); clamping at the smaller");
    }
  }
}

void LlapiRobot::Raise(FaultCause cause, bool active, bool* was_active, int* counter) {
  if (active && !*was_active) {
    ++*counter;
    EnterDamping(cause);
  }
  *was_active = active;
}

void LlapiRobot::Convert() {
  const llapi_observation_t& o = api_->observation;
  control::Measurement& m = measurement_;
  m.time_s = o.time;
  maps_.MotorPositionsToModel(o.motor.position, &m.joint_position_rad);
  maps_.MotorRatesToModel(o.motor.velocity, &m.joint_velocity_radps);
  maps_.MotorRatesToModel(o.motor.torque, &m.joint_torque_Nm);
  maps_.JointPositionsToModel(o.joint.position, &m.passive_position_rad);
  maps_.JointRatesToModel(o.joint.velocity, &m.passive_velocity_radps);
  m.imu_orientation_W = Eigen::Quaterniond(o.imu.orientation.w, o.imu.orientation.x,
                                           o.imu.orientation.y, o.imu.orientation.z);
  m.imu_angular_velocity_B = Eigen::Map<const Eigen::Vector3d>(o.imu.angular_velocity);
  m.imu_linear_acceleration_B = Eigen::Map<const Eigen::Vector3d>(o.imu.linear_acceleration);
  m.base_estimate_valid = true;  // Agility's estimator, flagged as such
  m.base_position_W = Eigen::Map<const Eigen::Vector3d>(o.base.translation);
  m.base_linear_velocity_W = Eigen::Map<const Eigen::Vector3d>(o.base.linear_velocity);
  info_.time_s = o.time;
  info_.error = o.error;
  info_.battery_percent = o.battery_charge;
  info_.base_orientation_W = Eigen::Quaterniond(o.base.orientation.w, o.base.orientation.x,
                                                o.base.orientation.y, o.base.orientation.z);
}

const control::Measurement& LlapiRobot::Read() {
  fresh_ = false;
  llapi_observation_t& o = api_->observation;
  const int status = llapi_get_observation(&o);
  const Clock::time_point now = Clock::now();
  if (status < 0) {
    ++counters_.read_errors;
    EnterDamping(FaultCause::kReadError);
  }
  // New data whose clock moved: a repeated message is not a new sample.
  if (status == 1 && (!have_observation_ || o.time != info_.time_s)) {
    fresh_ = true;
    last_new_observation_ = now;
    have_observation_ = true;
    ++counters_.observations;
    Convert();
  } else {
    ++counters_.reads_without_data;
  }
  if (have_observation_) {
    const bool stale = std::chrono::duration<double>(now - last_new_observation_).count() >
                       settings_.stale_timeout_s;
    Raise(FaultCause::kStaleObservation, stale, &stale_active_, &counters_.stale_observation);
    Raise(FaultCause::kErrorFlag, info_.error, &error_active_, &counters_.error_flag);
    Raise(FaultCause::kConnectionLost, !llapi_connected(), &disconnected_active_,
          &counters_.connection_lost);
  }
  return measurement_;
}

void LlapiRobot::EnterDamping(FaultCause cause) {
  if (fault_ == FaultCause::kNone) fault_ = cause;
}

void LlapiRobot::SendIdle() {
  llapi_command_t& c = api_->command;
  for (int i = 0; i < kLlapiMotorCount; ++i) {
    c.motors[i].torque = 0.0;
    c.motors[i].velocity = 0.0;
    c.motors[i].damping = 0.0;
  }
  c.fallback_opmode = static_cast<int32_t>(settings_.fallback_opmode);
  c.apply_command = false;
  llapi_send_command(&c);
}

void LlapiRobot::SendDamping() {
  llapi_command_t& c = api_->command;
  for (int i = 0; i < kLlapiMotorCount; ++i) {
    c.motors[i].torque = 0.0;
    c.motors[i].velocity = 0.0;
    c.motors[i].damping = fault_damping_[i];
  }
  c.fallback_opmode = static_cast<int32_t>(OpMode::kDamping);
  c.apply_command = true;
  ++counters_.damping_ticks;
  llapi_send_command(&c);
}

void LlapiRobot::Write(const control::TorqueCommand& command) {
  if (!initialized_) throw RunError("LlapiRobot::Write before Connect()");
  const bool valid =
      command.torque_Nm.allFinite() &&
      (!command.damping_commanded ||
       (command.damping_Nms_per_rad.allFinite() && command.velocity_target_radps.allFinite() &&
        (command.damping_Nms_per_rad.array() >= 0.0).all()));
  if (!faulted() && !valid) {
    ++counters_.invalid_torque;
    EnterDamping(FaultCause::kInvalidTorque);
  }
  if (faulted()) {
    SendDamping();
    return;
  }
  llapi_command_t& c = api_->command;
  double torque_Nm[kLlapiMotorCount];
  double velocity_target_radps[kLlapiMotorCount];
  maps_.MotorRatesToLlapi(command.torque_Nm, torque_Nm);
  maps_.MotorRatesToLlapi(command.velocity_target_radps, velocity_target_radps);
  const llapi_observation_t& o = api_->observation;
  for (int i = 0; i < kLlapiMotorCount; ++i) {
    const int model_index = maps_.motors()[i].model_index;
    const double limit = torque_limit_(model_index);
    double tau = torque_Nm[i];
    if (std::abs(tau) > limit) {
      tau = std::clamp(tau, -limit, limit);
      ++counters_.torque_clamps;
    }
    c.motors[i].torque = tau;
    // The controller's own drive damping (pd.damping_in_drive), within the drive's limit.
    if (command.damping_commanded) {
      double damping = command.damping_Nms_per_rad(model_index);
      if (damping > damping_limit_(model_index)) {
        damping = damping_limit_(model_index);
        ++counters_.damping_clamps;
      }
      c.motors[i].velocity = velocity_target_radps[i];
      c.motors[i].damping = damping;
      continue;
    }
    // A motor commanded exactly zero is limp by design (the stance ankle): no drive damping.
    const bool damp = tau != 0.0 && drive_damping_[i] > 0.0;
    c.motors[i].velocity = damp ? o.motor.velocity[i] : 0.0;
    c.motors[i].damping = damp ? drive_damping_[i] : 0.0;
  }
  c.fallback_opmode = static_cast<int32_t>(settings_.fallback_opmode);
  c.apply_command = true;
  llapi_send_command(&c);
}

}  // namespace lipwalk::hardware
