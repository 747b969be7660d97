// The hardware backend (LlapiRobot) through lipwalk's MuJoCo stand-in of the low-level API: the
// same backend code as on a robot, through the same C calls. What is checked: the limits read at
// connection, the measurement equal to the simulated robot's state through the maps (also a
// permuted, signed map), the commands as the drives get them (with the Kd in the controller the
// torque at the sample is exactly the controller's; with it in the drives their damping and
// velocity target are the controller's), no heap in Read()/Write(), and the watchdog: a dropped
// link, a stale stream and the error flag each lead to damping, counted. The closed-loop tests
// run the controller 1.5-3 s (stand, then step in place) and check the calls and that it did not
// fall; the walking itself is checked in tests/sim.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>
#include <thread>

#include "../common/heap_counter.h"
#include "common/error.h"
#include "config/walk_config.h"
#include "control/walking_controller.h"
#include "hardware/hardware_run.h"
#include "hardware/llapi_robot.h"
#include "hardware/llapi_standin/standin_control.h"
#include "sim/walk_judge.h"

extern "C" {
#include "lowlevelapi.h"
}

namespace lipwalk::hardware {
namespace {

using Clock = std::chrono::steady_clock;

class LlapiRobotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    standin::DropConnection(false);
    standin::FreezeObservations(false);
    standin::SetErrorFlag(false);
  }
  void TearDown() override { SetUp(); }

  const robot::RobotModel model_ = robot::RobotModel::Load(
      robot::RobotModel::DefaultScenePath(robot::RobotKind::kDigitV3), robot::RobotKind::kDigitV3);
};

config::WalkConfig HardwareConfig() {
  config::WalkConfig config = config::RobotDefaults(robot::RobotKind::kDigitV3);
  // The stand-in's base estimate is the simulator's state, standing in for Agility's.
  config.estimator = estimation::EstimatorKind::kRobot;
  return config;
}

TEST_F(LlapiRobotTest, ReadsTheLimitsAndWarnsExactlyWhereTheyDifferFromTheModels) {
  LlapiRobot robot(model_, LlapiSettings{}, LlapiMaps::ForModel(model_));
  robot.Connect();
  const llapi_limits_t* limits = llapi_get_limits();
  ASSERT_NE(limits, nullptr);
  int differing = 0;
  for (int i = 0; i < kLlapiMotorCount; ++i) {
    const int a = robot.maps().motors()[i].model_index;
    const double model_limit = model_.actuated(a).torque_limit_Nm;
    EXPECT_EQ(robot.robot_torque_limit_Nm()(a), limits->torque_limit[i]);
    EXPECT_EQ(robot.damping_limit_Nms()(a), limits->damping_limit[i]);
    EXPECT_EQ(robot.torque_limit_Nm()(a), std::min(limits->torque_limit[i], model_limit));
    if (std::abs(limits->torque_limit[i] - model_limit) > 0.01 * model_limit) ++differing;
  }
  EXPECT_EQ(static_cast<int>(robot.limit_warnings().size()), differing);
}

TEST_F(LlapiRobotTest, MeasurementIsTheSimulatedRobotsStateThroughTheMaps) {
  std::mt19937_64 rng(5);
  // The identity of our model, then a permuted map with signs and offsets (a different model).
  std::array<int, kLlapiMotorCount> order{};
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  LlapiMaps::MotorTable motors{};
  for (int i = 0; i < kLlapiMotorCount; ++i) {
    motors[i] = ChannelMap{order[i], i % 3 == 0 ? -1.0 : 1.0, 0.1 * (i % 4)};
  }
  LlapiMaps::JointTable joints = LlapiMaps::ForModel(model_).joints();
  std::swap(joints[0], joints[7]);
  joints[2].sign = -1.0;
  joints[3].offset_rad = 0.25;
  for (const LlapiMaps& maps :
       {LlapiMaps::ForModel(model_), LlapiMaps(motors, joints, "permuted")}) {
    LlapiRobot robot(model_, LlapiSettings{}, maps);
    robot.Connect();
    robot.SendIdle();  // lock step: the next observation comes after a command
    for (int tick = 0; tick < 50; ++tick) {
      const control::Measurement& m = robot.Read();
      ASSERT_TRUE(robot.fresh());
      const mjData& d = standin::Robot()->data().mj();
      EXPECT_EQ(m.time_s, d.time);
      for (int i = 0; i < kLlapiMotorCount; ++i) {
        // LLAPI motor i is Digit's joint named i; in the measurement it sits at the map's index.
        const ChannelMap& c = maps.motors()[i];
        const int joint = mj_name2id(&model_.mj(), mjOBJ_JOINT, LlapiMotorNames()[i].mjcf);
        EXPECT_DOUBLE_EQ(m.joint_position_rad(c.model_index),
                         c.sign * d.qpos[model_.mj().jnt_qposadr[joint]] + c.offset_rad);
        EXPECT_DOUBLE_EQ(m.joint_velocity_radps(c.model_index),
                         c.sign * d.qvel[model_.mj().jnt_dofadr[joint]]);
      }
      for (int j = 0; j < kLlapiJointCount; ++j) {
        const ChannelMap& c = maps.joints()[j];
        const int joint = mj_name2id(&model_.mj(), mjOBJ_JOINT, LlapiJointNames()[j].mjcf);
        EXPECT_DOUBLE_EQ(m.passive_position_rad(c.model_index),
                         c.sign * d.qpos[model_.mj().jnt_qposadr[joint]] + c.offset_rad);
      }
      EXPECT_DOUBLE_EQ(m.imu_orientation_W.w(), d.qpos[3]);
      EXPECT_DOUBLE_EQ(m.imu_orientation_W.z(), d.qpos[6]);
      EXPECT_TRUE(m.base_estimate_valid);
      // A torque per model actuator reaches the LLAPI motor the map names, with its sign; so do
      // a velocity target (signed) and a damping (not) when the command brings its own.
      control::TorqueCommand command;
      command.damping_commanded = tick % 2 == 1;
      for (int a = 0; a < control::kActuatorCount; ++a) {
        command.torque_Nm(a) = 0.01 * (a + 1);
        command.velocity_target_radps(a) = 0.02 * (a + 1);
        command.damping_Nms_per_rad(a) = 0.1 * (a + 1);
      }
      robot.Write(command);
      for (int i = 0; i < kLlapiMotorCount; ++i) {
        const ChannelMap& c = maps.motors()[i];
        const llapi_motor_t& sent = standin::LastCommand().motors[i];
        EXPECT_DOUBLE_EQ(sent.torque, c.sign * command.torque_Nm(c.model_index));
        if (command.damping_commanded) {
          EXPECT_DOUBLE_EQ(sent.velocity, c.sign * command.velocity_target_radps(c.model_index));
          EXPECT_DOUBLE_EQ(sent.damping, command.damping_Nms_per_rad(c.model_index));
        }
      }
    }
    EXPECT_FALSE(robot.faulted());
  }
}

// Runs the controller 1.5 s in lock step (stand, then stepping in place: limp ankles) and hands
// each tick's controller command, measurement and the command sent to `check(motor, ...)`.
template <class Check>
void StandAndStep(const robot::RobotModel& model, const config::WalkConfig& config,
                  const LlapiSettings& settings, Check check) {
  LlapiRobot robot(model, settings, LlapiMaps::ForModel(model));
  std::mt19937_64 rng(1);
  control::WalkingController controller(model, config, rng);
  robot.Connect();   // after the controller's construction: the watchdog runs from here
  robot.SendIdle();  // lock step: the next observation comes after a command
  for (int tick = 0; tick < 1500; ++tick) {
    const control::Measurement& m = robot.Read();
    ASSERT_TRUE(robot.fresh());
    const control::TorqueCommand& command = controller.Step(m, control::WalkCommand{});
    robot.Write(command);
    const llapi_command_t& sent = standin::LastCommand();
    ASSERT_TRUE(sent.apply_command);
    EXPECT_EQ(sent.fallback_opmode, static_cast<int>(OpMode::kDamping));
    for (int i = 0; i < kLlapiMotorCount; ++i) {  // the identity map: LLAPI i is actuator i
      const double limit = robot.torque_limit_Nm()(i);
      ASSERT_DOUBLE_EQ(sent.motors[i].torque, std::clamp(command.torque_Nm(i), -limit, limit))
          << "motor " << i << " tick " << tick;
      check(i, command, m, sent.motors[i], robot);
    }
  }
  EXPECT_FALSE(robot.faulted());
  EXPECT_EQ(robot.counters().damping_clamps, 0);
  EXPECT_FALSE(sim::TorsoFallen(standin::Robot()->base_state()));
}

TEST_F(LlapiRobotTest, TheDrivesGetTheControllersTorqueAtTheSampleAndDampingBetween) {
  config::WalkConfig config = HardwareConfig();
  config.pd.damping_in_drive = false;  // the controller's torque holds its Kd term
  LlapiSettings settings;
  ASSERT_GT(settings.drive_damping_fraction, 0.0);
  int limp = 0;
  int damped = 0;
  StandAndStep(model_, config, settings,
               [&](int i, const control::TorqueCommand& command, const control::Measurement& m,
                   const llapi_motor_t& sent, const LlapiRobot& robot) {
                 // First physics step: the drive's damping acts about the measured velocity, so
                 // the torque applied is exactly the one sent.
                 EXPECT_NEAR(standin::AppliedTorques(0)[i], sent.torque, 1e-9) << "motor " << i;
                 EXPECT_EQ(command.damping_Nms_per_rad(i), 0.0);
                 if (sent.torque == 0.0) {
                   ++limp;
                   EXPECT_EQ(sent.damping, 0.0);  // a limp ankle stays limp
                 } else {
                   ++damped;
                   EXPECT_DOUBLE_EQ(sent.damping,
                                    settings.drive_damping_fraction * robot.damping_limit_Nms()(i));
                   EXPECT_DOUBLE_EQ(sent.velocity, m.joint_velocity_radps(i));
                 }
               });
  EXPECT_GT(limp, 0);  // stepping in place did limp the stance ankle
  EXPECT_GT(damped, 0);
}

TEST_F(LlapiRobotTest, TheControllersKdGoesToTheDrivesDampingAndVelocityTarget) {
  const config::WalkConfig config = HardwareConfig();
  ASSERT_TRUE(config.pd.damping_in_drive);  // Digit v3's default
  int limp = 0;
  int damped = 0;
  StandAndStep(model_, config, LlapiSettings{},
               [&](int i, const control::TorqueCommand& command, const control::Measurement& m,
                   const llapi_motor_t& sent, const LlapiRobot& robot) {
                 EXPECT_DOUBLE_EQ(sent.damping, command.damping_Nms_per_rad(i)) << "motor " << i;
                 EXPECT_LE(sent.damping, robot.damping_limit_Nms()(i));
                 // No damping of the backend's own: the limp stance ankle (and a Kd ramping in
                 // after touchdown) gets none.
                 if (sent.torque == 0.0 && sent.damping == 0.0) ++limp;
                 if (sent.damping > 0.0) ++damped;
                 EXPECT_DOUBLE_EQ(sent.velocity, command.velocity_target_radps(i));
                 // First physics step: the drive's law at the velocity the controller measured
                 // (the stand-in's encoders are exact), clamped to the drive's own limit.
                 const double limit = robot.robot_torque_limit_Nm()(i);
                 const double law = std::clamp(
                     sent.torque + sent.damping * (sent.velocity - m.joint_velocity_radps(i)),
                     -limit, limit);
                 EXPECT_NEAR(standin::AppliedTorques(0)[i], law, 1e-9) << "motor " << i;
               });
  EXPECT_GT(limp, 0);
  EXPECT_GT(damped, 0);
}

TEST_F(LlapiRobotTest, ADampingAboveTheDrivesLimitIsClampedAndCounted) {
  LlapiRobot robot(model_, LlapiSettings{}, LlapiMaps::ForModel(model_));
  robot.Connect();
  robot.SendIdle();
  robot.Read();
  control::TorqueCommand command;
  command.torque_Nm.setConstant(1.0);
  command.damping_commanded = true;
  command.damping_Nms_per_rad = 2.0 * robot.damping_limit_Nms();
  command.damping_Nms_per_rad(3) = 0.5 * robot.damping_limit_Nms()(3);  // one within the limit
  robot.Write(command);
  for (int i = 0; i < kLlapiMotorCount; ++i) {
    const double expected = (i == 3 ? 0.5 : 1.0) * robot.damping_limit_Nms()(i);
    EXPECT_DOUBLE_EQ(standin::LastCommand().motors[i].damping, expected) << "motor " << i;
  }
  EXPECT_EQ(robot.counters().damping_clamps, kLlapiMotorCount - 1);
  EXPECT_FALSE(robot.faulted());
}

TEST_F(LlapiRobotTest, ANonFiniteOrNegativeDampingLatchesDamping) {
  for (const double bad : {std::nan(""), -1.0}) {
    LlapiRobot robot(model_, LlapiSettings{}, LlapiMaps::ForModel(model_));
    robot.Connect();
    robot.SendIdle();
    robot.Read();
    control::TorqueCommand command;
    command.damping_commanded = true;
    command.damping_Nms_per_rad.setConstant(1.0);
    command.damping_Nms_per_rad(5) = bad;
    robot.Write(command);
    EXPECT_TRUE(robot.faulted()) << bad;
    EXPECT_EQ(robot.counters().invalid_torque, 1);
    EXPECT_EQ(standin::LastCommand().fallback_opmode, static_cast<int>(OpMode::kDamping));
  }
}

TEST_F(LlapiRobotTest, ReadAndWriteAllocateNothing) {
  if (!test_support::HeapCounter::Available()) GTEST_SKIP() << "malloc not counted here";
  LlapiRobot robot(model_, LlapiSettings{}, LlapiMaps::ForModel(model_));
  robot.Connect();
  control::TorqueCommand command;
  control::TorqueCommand drive_command;  // the drives' own damping and velocity targets
  drive_command.damping_commanded = true;
  drive_command.torque_Nm.setConstant(0.5);
  drive_command.velocity_target_radps.setConstant(0.1);
  drive_command.damping_Nms_per_rad.setConstant(1.0);
  robot.Read();
  robot.Write(command);
  test_support::HeapCounter::Start();
  for (int tick = 0; tick < 100; ++tick) {
    robot.Read();
    robot.Write(tick % 2 == 0 ? command : drive_command);
  }
  standin::FreezeObservations(true);  // the watchdog's path too
  for (int tick = 0; tick < 30; ++tick) {
    robot.Read();
    robot.Write(command);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(test_support::HeapCounter::Stop(), 0);
  EXPECT_TRUE(robot.faulted());
}

TEST_F(LlapiRobotTest, ClosedLoopRunsTheControllerThroughTheApiWithoutFalling) {
  HardwareOptions options;
  options.duration_s = 3.0;
  options.out = stderr;
  // This checks the loop through the API, not the wall clock: under AddressSanitizer on a shared
  // machine a tick can exceed the 25 ms bound (the slow-tick fault has its own test below).
  options.max_tick_s = 1.0;
  const HardwareReport report = RunHardware(HardwareConfig(), options);
  const long end_ticks = std::lround(options.end_damping_s / 0.001);
  EXPECT_EQ(report.fault, FaultCause::kEndOfRun);  // no watchdog fault
  EXPECT_EQ(report.fault_tick, -1);
  EXPECT_EQ(report.ticks, 3000);
  // Lock step: a new observation after every command, so the controller stepped on every tick
  // but the first (Connect() had read the last one).
  EXPECT_EQ(report.controller_steps, report.ticks - 1);
  EXPECT_EQ(report.watchdog.observations, report.ticks - 1 + end_ticks);
  EXPECT_EQ(report.watchdog.stale_observation + report.watchdog.connection_lost +
                report.watchdog.error_flag + report.watchdog.read_errors,
            0);
  EXPECT_GT(report.telemetry.steps, 0);  // it stepped in place
  EXPECT_EQ(report.telemetry.qp_failures, 0);
  // 3 s of robot time for 3 s of loop (lock step), and the robot still up.
  EXPECT_NEAR(report.last_time_s - report.first_time_s, (report.ticks + end_ticks - 1) * 0.001,
              1e-9);
  EXPECT_FALSE(sim::TorsoFallen(standin::Robot()->base_state()));
  // The run ends in damping: the last command is the drives' damping only.
  const llapi_command_t& last = standin::LastCommand();
  EXPECT_EQ(last.fallback_opmode, static_cast<int>(OpMode::kDamping));
  for (int i = 0; i < kLlapiMotorCount; ++i) {
    EXPECT_EQ(last.motors[i].torque, 0.0);
    EXPECT_GT(last.motors[i].damping, 0.0);
  }
  std::printf("closed loop 3 s: overruns %ld, max tick %.3f ms, mean tick %.3f ms\n",
              report.loop.overruns, 1e3 * report.loop.max_tick_s,
              1e3 * report.loop.total_tick_s / report.loop.ticks);
}

TEST_F(LlapiRobotTest, ATickOverItsBoundIsASlowTickFaultAndEndsInDamping) {
  HardwareOptions options;
  options.duration_s = 1.0;
  options.out = stderr;
  options.max_tick_s = 1e-9;  // every tick's work is longer than this
  const HardwareReport report = RunHardware(HardwareConfig(), options);
  EXPECT_EQ(report.fault, FaultCause::kSlowTick);
  EXPECT_EQ(report.fault_tick, 0);
  EXPECT_GE(report.slow_ticks, 1);
  const long end_ticks = std::lround(options.end_damping_s / 0.001);
  EXPECT_EQ(report.ticks, end_ticks);  // stopped after the fault, end_damping_s in damping
  const llapi_command_t& last = standin::LastCommand();
  EXPECT_EQ(last.fallback_opmode, static_cast<int>(OpMode::kDamping));
  for (int i = 0; i < kLlapiMotorCount; ++i) EXPECT_EQ(last.motors[i].torque, 0.0);
}

// A fault injected after tick `at` (through the run's hook) and what the run did with it.
struct InjectedRun {
  HardwareReport report;
  Clock::time_point before_last_fresh_read{};  // before the Read() of tick `at`
  Clock::time_point fault_seen{};
  long applied_after_fault = 0;
};

InjectedRun RunWithFault(long at, const std::function<void()>& inject,
                         const std::function<void()>& undo = {}) {
  InjectedRun run;
  HardwareOptions options;
  options.duration_s = 1.0;
  options.out = stderr;
  long applied_at_fault = 0;
  options.on_tick = [&](long tick, const LlapiRobot& robot) {
    if (tick == at - 1) run.before_last_fresh_read = Clock::now();
    if (tick == at) inject();
    if (tick == at + 20 && undo) undo();
    if (robot.faulted() && run.fault_seen == Clock::time_point{}) {
      run.fault_seen = Clock::now();
      applied_at_fault = standin::CommandsApplied();
    }
  };
  run.report = RunHardware(HardwareConfig(), options);
  run.applied_after_fault = standin::CommandsApplied() - applied_at_fault;
  return run;
}

void ExpectLeftInDamping(const LlapiSettings& settings) {
  const llapi_command_t& last = standin::LastCommand();
  EXPECT_TRUE(last.apply_command);
  EXPECT_EQ(last.fallback_opmode, static_cast<int>(OpMode::kDamping));
  const llapi_limits_t* limits = &standin::Limits();
  for (int i = 0; i < kLlapiMotorCount; ++i) {
    EXPECT_EQ(last.motors[i].torque, 0.0);
    EXPECT_EQ(last.motors[i].velocity, 0.0);
    EXPECT_DOUBLE_EQ(last.motors[i].damping,
                     settings.fault_damping_fraction * limits->damping_limit[i]);
  }
}

TEST_F(LlapiRobotTest, ADroppedConnectionLeadsToDampingAndIsCounted) {
  const long at = 300;
  const InjectedRun run = RunWithFault(
      at, [] { standin::DropConnection(true); }, [] { standin::DropConnection(false); });
  EXPECT_EQ(run.report.fault, FaultCause::kConnectionLost);
  EXPECT_EQ(run.report.fault_tick, at + 1);  // seen at the next Read()
  EXPECT_EQ(run.report.watchdog.connection_lost, 1);
  EXPECT_EQ(run.report.controller_steps, at);  // ticks 1..at; it never stepped again
  EXPECT_GT(run.report.watchdog.damping_ticks, 0);
  EXPECT_GT(run.applied_after_fault, 0);  // damping commands reached the robot once it was back
  ExpectLeftInDamping(LlapiSettings{});
}

TEST_F(LlapiRobotTest, AStaleObservationStreamLeadsToDampingAfterTenMillisecondsAndIsCounted) {
  const long at = 300;
  const InjectedRun run = RunWithFault(at, [] { standin::FreezeObservations(true); });
  EXPECT_EQ(run.report.fault, FaultCause::kStaleObservation);
  EXPECT_EQ(run.report.watchdog.stale_observation, 1);
  EXPECT_EQ(run.report.watchdog.connection_lost, 0);  // the link was up all along
  // The last new observation was read in tick `at`; the fault needs 10 ms without one.
  EXPECT_GE(std::chrono::duration<double>(run.fault_seen - run.before_last_fresh_read).count(),
            LlapiSettings{}.stale_timeout_s);
  EXPECT_GT(run.report.fault_tick, at + 1);
  // Until then the last torques were held, the controller not stepped on old data.
  EXPECT_EQ(run.report.controller_steps, at);
  EXPECT_GT(run.applied_after_fault, 0);
  ExpectLeftInDamping(LlapiSettings{});
}

TEST_F(LlapiRobotTest, TheObservationsErrorFlagLeadsToDampingAndIsCounted) {
  const long at = 300;
  const InjectedRun run = RunWithFault(at, [] { standin::SetErrorFlag(true); });
  EXPECT_EQ(run.report.fault, FaultCause::kErrorFlag);
  // Tick `at` had sent its command; the first observation with the flag follows tick at + 1's.
  EXPECT_EQ(run.report.fault_tick, at + 2);
  EXPECT_EQ(run.report.watchdog.error_flag, 1);
  ExpectLeftInDamping(LlapiSettings{});
}

TEST_F(LlapiRobotTest, ADryRunReadsButNeverHasACommandApplied) {
  HardwareOptions options;
  options.dry_run = true;
  options.duration_s = 0.3;
  options.out = stderr;
  const HardwareReport report = RunHardware(HardwareConfig(), options);
  EXPECT_EQ(report.ticks, 300);
  EXPECT_GT(standin::CommandsReceived(), report.ticks);  // the stream was kept alive
  EXPECT_EQ(standin::CommandsApplied(), 0);
  EXPECT_EQ(report.controller_steps, 0);
  EXPECT_EQ(report.fault, FaultCause::kNone);
}

TEST_F(LlapiRobotTest, NoRobotIsARunErrorNamingTheAddress) {
  standin::DropConnection(true);
  LlapiSettings settings;
  settings.address = "10.10.1.1";
  settings.connect_timeout_s = 0.05;
  LlapiRobot robot(model_, settings, LlapiMaps::ForModel(model_));
  try {
    robot.Connect();
    FAIL() << "connected to a dropped link";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("10.10.1.1:25500"), std::string::npos) << e.what();
  }
}

TEST_F(LlapiRobotTest, TheConfigurationMustBeDigitV3OnAnEstimateARobotHas) {
  HardwareOptions options;
  config::WalkConfig truth = HardwareConfig();
  truth.estimator = estimation::EstimatorKind::kTruth;
  EXPECT_THROW(RunHardware(truth, options), InputError);
  EXPECT_THROW(RunHardware(config::RobotDefaults(robot::RobotKind::kDigitLike), options),
               InputError);
}

}  // namespace
}  // namespace lipwalk::hardware
