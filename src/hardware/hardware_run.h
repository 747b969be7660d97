#pragma once
// `lipwalk hardware`: the walking controller on a robot through the low-level API (LlapiRobot)
// in the 1 kHz real-time loop, or a dry run that only reads. Per tick: Read(); on a watchdog fault
// the controller goes to damping mode too (the backend already sends the drives' damping); no
// new observation this tick: the last torques are sent again (the controller steps only on new
// samples); else Step() on the configuration's command schedule (its time from the first
// observation) and Write(); until the controller's first step the robot only gets commands it
// does not apply. A tick whose work exceeds max_tick_s is a fault (damping), counted.
// The run ends after duration_s, at `stop` (SIGINT), or after a fault; it then sends damping for
// end_damping_s so the robot is left in damping, not in whatever the last torques did.

#include <atomic>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "config/walk_config.h"
#include "control/walking_controller.h"
#include "hardware/llapi_robot.h"
#include "hardware/realtime_loop.h"

namespace lipwalk::hardware {

struct HardwareOptions {
  std::string source = "--config";  // names the configuration in error messages
  LlapiSettings llapi;
  double duration_s = 10.0;     // of the loop after connecting
  bool dry_run = false;         // read and print, command nothing (apply_command = false)
  double print_period_s = 0.1;  // dry run: one line per period (10 Hz)
  // A tick's work beyond this is a fault: half of the robot's 50 ms LLAPI timeout, after which
  // it disables itself anyway.
  double max_tick_s = 0.025;
  double end_damping_s = 0.2;
  bool stop_after_fault = true;  // end the run (after end_damping_s) once faulted
  std::FILE* out = stdout;       // dry-run lines and the start-up messages
  const std::atomic<bool>* stop = nullptr;
  // Called after each tick (tests inject faults through it); empty: not called.
  std::function<void(long tick, const LlapiRobot& robot)> on_tick;
};

struct HardwareReport {
  bool dry_run = false;
  long ticks = 0;
  LoopStats loop;
  WatchdogCounters watchdog;
  FaultCause fault = FaultCause::kNone;
  long fault_tick = -1;       // the tick the fault was seen at
  int slow_ticks = 0;         // ticks over max_tick_s
  long controller_steps = 0;  // Step() calls (fresh observations, no fault)
  double first_time_s = 0.0;  // the robot's clock at connection and at the end
  double last_time_s = 0.0;
  std::vector<std::string> limit_warnings;
  control::ControllerTelemetry telemetry;  // not in a dry run
};

// Throws InputError for a configuration the hardware cannot run (not robot: digit_v3, or
// estimator: truth, which only a simulator has), RunError when the robot does not answer.
HardwareReport RunHardware(const config::WalkConfig& config, const HardwareOptions& options);

// The report as JSON (one object).
std::string HardwareReportJson(const HardwareReport& report);

}  // namespace lipwalk::hardware
