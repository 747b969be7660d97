#include "hardware/hardware_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "robot/robot_model.h"

namespace lipwalk::hardware {
namespace {

using Clock = std::chrono::steady_clock;

void CheckRunnable(const config::WalkConfig& config, const HardwareOptions& options) {
  if (config.robot != robot::RobotKind::kDigitV3) {
    throw InputError(options.source + ": robot: " + robot::RobotKindName(config.robot) +
                     "; the low-level API drives Digit v3 (robot: digit_v3)");
  }
  if (!options.dry_run && config.estimator == estimation::EstimatorKind::kTruth) {
    throw InputError(
        options.source +
        ": estimator: truth is the simulator's state, which a robot does not give; use "
        "estimator: onboard or estimator: robot (Agility's own estimate)");
  }
  if (!(options.duration_s > 0.0)) {
    throw InputError("--duration " + std::to_string(options.duration_s) + ": must be > 0 s");
  }
}

double Degrees(double rad) { return rad * 180.0 / M_PI; }

// One dry-run line: what a person checks before handing the robot over (clock, error flag,
// battery, torso attitude and height, the knees and heel springs, the watchdog).
void PrintObservation(std::FILE* out, const LlapiRobot& robot, const control::Measurement& m) {
  const ObservationInfo& info = robot.info();
  const Eigen::Quaterniond& q = m.imu_orientation_W;
  // Z-Y-X angles, each in its full range (Eigen's eulerAngles folds the first into [0, pi]).
  const double yaw =
      std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
  const double pitch = std::asin(std::clamp(2 * (q.w() * q.y() - q.z() * q.x()), -1.0, 1.0));
  const double roll =
      std::atan2(2 * (q.w() * q.x() + q.y() * q.z()), 1 - 2 * (q.x() * q.x() + q.y() * q.y()));
  std::fprintf(out,
               "t %9.3f s  error %d  battery %3d%%  base z %6.3f m  imu yaw/pitch/roll %7.2f "
               "%7.2f %7.2f deg  knee L/R %7.3f %7.3f rad  heel spring L/R %7.4f %7.4f rad  "
               "watchdog %s\n",
               info.time_s, info.error ? 1 : 0, info.battery_percent, m.base_position_W.z(),
               Degrees(yaw), Degrees(pitch), Degrees(roll), m.joint_position_rad(3),
               m.joint_position_rad(9), m.passive_position_rad(4), m.passive_position_rad(9),
               robot.faulted() ? FaultCauseName(robot.fault()) : "ok");
  std::fflush(out);
}

}  // namespace

HardwareReport RunHardware(const config::WalkConfig& config, const HardwareOptions& options) {
  CheckRunnable(config, options);
  const std::string scene = config.sim.model.empty()
                                ? robot::RobotModel::DefaultScenePath(robot::RobotKind::kDigitV3)
                                : config.sim.model;
  const robot::RobotModel model = robot::RobotModel::Load(scene, robot::RobotKind::kDigitV3);
  const LlapiMaps maps = LlapiMaps::ForModel(model);
  LlapiRobot robot(model, options.llapi, maps);
  // Everything is built before connecting: the watchdog's clock starts with the connection.
  std::mt19937_64 regulator_rng(config.sim.seed);
  std::unique_ptr<control::WalkingController> controller;
  if (!options.dry_run) {
    controller = std::make_unique<control::WalkingController>(model, config, regulator_rng);
  }
  robot.Connect();

  HardwareReport report;
  report.dry_run = options.dry_run;
  report.limit_warnings = robot.limit_warnings();
  for (const std::string& warning : robot.limit_warnings()) {
    std::fprintf(stderr, "lipwalk hardware: warning: %s\n", warning.c_str());
  }
  report.first_time_s = robot.info().time_s;

  RealTimeLoop loop(config.control_period_s);
  const long max_ticks = std::lround(options.duration_s / loop.period_s());
  const long end_ticks = std::lround(options.end_damping_s / loop.period_s());
  const long print_every =
      std::max(1L, static_cast<long>(std::lround(options.print_period_s / loop.period_s())));
  control::TorqueCommand last_torque;  // zero until the controller's first step
  bool controller_damping = false;
  long ticks_after_fault = 0;
  long tick = 0;

  loop.Run(max_ticks, options.stop, [&]() {
    const Clock::time_point begin = Clock::now();
    const control::Measurement& m = robot.Read();
    if (options.dry_run) {
      robot.SendIdle();  // keeps the stream alive; the robot applies nothing
      if (tick % print_every == 0) PrintObservation(options.out, robot, m);
    } else {
      if (robot.faulted() && !controller_damping) {
        controller->EnterDampingMode();
        controller_damping = true;
      }
      if (robot.fresh() && !robot.faulted()) {
        const config::CommandSegment segment =
            config::CommandAt(config.command, m.time_s - report.first_time_s);
        control::WalkCommand command;
        command.vx_mps = segment.vx_mps;
        command.vy_mps = segment.vy_mps;
        command.yaw_rate_radps = segment.yaw_rate_radps;
        last_torque = controller->Step(m, command);
        ++report.controller_steps;
      }
      if (report.controller_steps > 0 || robot.faulted()) {
        robot.Write(last_torque);  // damping instead, once faulted
      } else {
        robot.SendIdle();  // never apply torques the controller did not compute
      }
    }
    const double work_s = std::chrono::duration<double>(Clock::now() - begin).count();
    if (work_s > options.max_tick_s) {
      ++report.slow_ticks;
      if (!options.dry_run) robot.EnterDamping(FaultCause::kSlowTick);
    }
    if (robot.faulted() && report.fault_tick < 0) report.fault_tick = tick;
    if (options.on_tick) options.on_tick(tick, robot);
    ++tick;
    if (robot.faulted() && options.stop_after_fault && !options.dry_run) {
      return ++ticks_after_fault < end_ticks;
    }
    return true;
  });
  // The end (duration, SIGINT or a fault): leave the robot in damping.
  if (!options.dry_run) {
    robot.EnterDamping(robot.faulted() ? robot.fault() : FaultCause::kEndOfRun);
    RealTimeLoop end_loop(config.control_period_s);
    end_loop.Run(end_ticks, nullptr, [&]() {
      robot.Read();
      robot.Write(last_torque);
      return true;
    });
    report.telemetry = controller->telemetry();
  }
  report.ticks = tick;
  report.loop = loop.stats();
  report.watchdog = robot.counters();
  report.fault = robot.fault();
  report.last_time_s = robot.info().time_s;
  return report;
}

std::string HardwareReportJson(const HardwareReport& r) {
  nlohmann::json j;
  j["dry_run"] = r.dry_run;
  j["ticks"] = r.ticks;
  j["robot_time_s"] = {{"first", r.first_time_s}, {"last", r.last_time_s}};
  j["loop"] = {{"ticks", r.loop.ticks},
               {"overruns", r.loop.overruns},
               {"missed_periods", r.loop.missed_periods},
               {"max_tick_s", r.loop.max_tick_s},
               {"mean_tick_s", r.loop.ticks > 0 ? r.loop.total_tick_s / r.loop.ticks : 0.0},
               {"elapsed_s", r.loop.elapsed_s}};
  const WatchdogCounters& w = r.watchdog;
  j["watchdog"] = {{"stale_observation", w.stale_observation},  {"error_flag", w.error_flag},
                   {"connection_lost", w.connection_lost},      {"read_errors", w.read_errors},
                   {"invalid_torque", w.invalid_torque},        {"slow_ticks", r.slow_ticks},
                   {"damping_ticks", w.damping_ticks},          {"torque_clamps", w.torque_clamps},
                   {"damping_clamps", w.damping_clamps},        {"observations", w.observations},
                   {"reads_without_data", w.reads_without_data}};
  j["fault"] = FaultCauseName(r.fault);
  j["fault_tick"] = r.fault_tick;
  j["controller_steps"] = r.controller_steps;
  j["limit_warnings"] = r.limit_warnings;
  if (!r.dry_run) {
    j["controller"] = {{"steps", r.telemetry.steps},
                       {"qp_failures", r.telemetry.qp_failures},
                       {"torque_saturations", r.telemetry.torque_saturations},
                       {"invalid_measurements", r.telemetry.invalid_measurements}};
  }
  return j.dump(2);
}

}  // namespace lipwalk::hardware
