#pragma once
// The hardware backend: control::RobotInterface over Agility's low-level API (LLAPI), the C
// library of lowlevelapi.h. Built against Agility's library when CMake is given
// -DLIPWALK_LLAPI_DIR=<folder>, else against lipwalk's MuJoCo stand-in of the same functions
// (src/hardware/llapi_standin), so that this very code runs in CI.
//
// Read() polls the newest observation and maps it to the model's order (LlapiMaps); Write() maps
// the joint torques back, clamps them to the smaller of the robot's limits (llapi_get_limits) and
// the model's, and sends them. A command with damping_commanded (pd.damping_in_drive) brings its
// own velocity targets and dampings: they are sent as they are, a damping above the robot's limit
// clamped and counted. Otherwise the PD split is ours: the torque goes as the drive's
// feed-forward, and on every motor not commanded exactly zero (the controller's limp stance ankle)
// the drive also gets damping about the velocity measured this tick (velocity target = that
// velocity), so the drive, at its own rate, damps what moves between our ticks and during the
// link's latency while at the sample the torque is exactly the controller's. A watchdog latches
// damping mode (zero torque, the drives' damping, fallback_opmode Damping) on: no new observation
// for stale_timeout_s, the observation's error flag, a lost connection, a failed read, or an
// invalid command (a non-finite torque, velocity target or damping, a negative damping; counted
// as invalid_torque); each cause is counted. Read() and Write() allocate nothing and never block.

#include <array>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "control/robot_io.h"
#include "hardware/llapi_maps.h"
#include "robot/robot_model.h"

namespace lipwalk::hardware {

// Agility's LLAPIOpMode values (the facts sheet, §1), as sent in fallback_opmode.
enum class OpMode : int { kDisabled = 0, kDamping = 1, kLocomotion = 2 };

struct LlapiSettings {
  std::string address = "127.0.0.1";  // the robot's PC (10.10.1.1 on Digit, else Agility's sim)
  int listen_port = 25501;
  int send_port = 25500;
  double connect_timeout_s = 1.0;  // for the first observation and the limits
  double stale_timeout_s = 0.010;  // no new observation for this long: damping
  // Drive damping on moving motors, a fraction of each motor's damping limit (0 turns it off);
  // Agility: ~20 % of the limit is "reasonable in most situations". Not used for a command that
  // brings its own damping (damping_commanded: pd.damping_in_drive, Digit v3's default).
  double drive_damping_fraction = 0.05;
  double fault_damping_fraction = 0.2;  // damping mode
  OpMode fallback_opmode = OpMode::kDamping;
  double limit_mismatch_fraction = 0.01;  // a warning when robot and model differ by more
};

// How many times each watchdog cause fired (rising edges) and how long damping mode lasted.
struct WatchdogCounters {
  int stale_observation = 0;
  int error_flag = 0;
  int connection_lost = 0;
  int read_errors = 0;
  int invalid_torque = 0;
  long damping_ticks = 0;       // Write() calls that sent damping
  long torque_clamps = 0;       // motor-ticks clamped to the limits
  long damping_clamps = 0;      // motor-ticks whose drive damping exceeded the drive's limit
  long observations = 0;        // new observations read
  long reads_without_data = 0;  // Read() calls with no new observation
};

// Where and why the watchdog stopped the controller.
enum class FaultCause : int {
  kNone = 0,
  kStaleObservation,
  kErrorFlag,
  kConnectionLost,
  kReadError,
  kInvalidTorque,
  kSlowTick,  // the run's tick took longer than its bound (hardware_run.h)
  kEndOfRun   // not a fault: the run ended and left the robot in damping
};
const char* FaultCauseName(FaultCause cause);

// The observation's fields that are not in the Measurement.
struct ObservationInfo {
  double time_s = 0.0;
  bool error = false;
  int battery_percent = 0;
  Eigen::Quaterniond base_orientation_W = Eigen::Quaterniond::Identity();
};

class LlapiRobot final : public control::RobotInterface {
 public:
  // Nothing is sent before Connect(). The model must outlive the robot.
  LlapiRobot(const robot::RobotModel& model, const LlapiSettings& settings, const LlapiMaps& maps);
  ~LlapiRobot() override;  // llapi_free
  LlapiRobot(const LlapiRobot&) = delete;
  LlapiRobot& operator=(const LlapiRobot&) = delete;

  // llapi_init_custom, then commands with apply_command = false until the first observation and
  // the limits arrive. Throws RunError naming the address after connect_timeout_s.
  void Connect();

  const control::Measurement& Read() override;
  // Applies the torques (joint side, the model's actuator order), or damping once faulted.
  void Write(const control::TorqueCommand& command) override;
  // A command the robot does not apply (apply_command = false): keeps the stream alive without
  // controlling anything (dry run, and the hand-over before the controller starts).
  void SendIdle();
  // Damping mode from now on (also what the watchdog does); `cause` is recorded if first.
  void EnterDamping(FaultCause cause);

  bool faulted() const { return fault_ != FaultCause::kNone; }
  FaultCause fault() const { return fault_; }
  const WatchdogCounters& counters() const { return counters_; }
  const ObservationInfo& info() const { return info_; }
  bool fresh() const { return fresh_; }  // the last Read() got a new observation
  // Per model actuator (joint side): the robot's limits and the ones Write() clamps to.
  const control::JointVector& robot_torque_limit_Nm() const { return robot_torque_limit_; }
  const control::JointVector& torque_limit_Nm() const { return torque_limit_; }
  const control::JointVector& damping_limit_Nms() const { return damping_limit_; }
  // One line per motor whose robot and model torque limits differ.
  const std::vector<std::string>& limit_warnings() const { return limit_warnings_; }
  const LlapiMaps& maps() const { return maps_; }

 private:
  struct Api;  // the LLAPI structs, kept out of this header
  using Clock = std::chrono::steady_clock;

  void ReadLimits();
  void Convert();  // the observation held to the measurement
  void SendDamping();
  void Raise(FaultCause cause, bool active, bool* was_active, int* counter);

  const robot::RobotModel* model_;
  LlapiSettings settings_;
  LlapiMaps maps_;
  std::unique_ptr<Api> api_;
  bool initialized_ = false;
  control::Measurement measurement_;
  ObservationInfo info_;
  bool fresh_ = false;
  bool have_observation_ = false;
  Clock::time_point last_new_observation_{};
  FaultCause fault_ = FaultCause::kNone;
  bool stale_active_ = false;
  bool error_active_ = false;
  bool disconnected_active_ = false;
  WatchdogCounters counters_;
  control::JointVector robot_torque_limit_ = control::JointVector::Zero();
  control::JointVector torque_limit_ = control::JointVector::Zero();
  control::JointVector damping_limit_ = control::JointVector::Zero();
  std::array<double, kLlapiMotorCount> drive_damping_{};  // LLAPI order
  std::array<double, kLlapiMotorCount> fault_damping_{};
  std::vector<std::string> limit_warnings_;
};

}  // namespace lipwalk::hardware
