#pragma once
// One walk in simulation, a tick at a time: the scenario's world in MuJoCo (MujocoRobot), the
// walking controller, and the closed loop (WalkLoop) with its parts in this order: the fault
// injector and the command schedule before the step; the judge, the estimation score, the log, the
// caller's hook and the console messages after it. RunWalk is `while (!done()) Tick(); Finish();`;
// the viewer and the video drive the same session.

#include <functional>
#include <memory>
#include <random>
#include <string>

#include <mujoco/mujoco.h>

#include "control/walking_controller.h"
#include "sim/command_schedule.h"
#include "sim/console_messages.h"
#include "sim/estimation_score.h"
#include "sim/measurement_fault.h"
#include "sim/mujoco_robot.h"
#include "sim/scenario.h"
#include "sim/walk_judge.h"
#include "sim/walk_log.h"
#include "sim/walk_loop.h"
#include "sim/walk_summary.h"
#include "sim/world.h"

namespace lipwalk::sim {

struct RunOptions {
  std::string out_dir;  // empty: no files (tests)
  bool progress = false;
  // Called after every control tick (1 kHz) with the simulated state and the controller's
  // telemetry, e.g. to render a video. Empty: not called (no cost).
  std::function<void(const mjData&, const control::ControllerTelemetry&)> on_tick;
  // No end: the scenario's duration is ignored and done() only after a fall or fault stop; no
  // velocity samples are kept (the segments of the summary stay empty). For the viewer.
  bool endless = false;
  // Keeps the log's rows in memory (WalkLogRecorder, the rows log.csv would have), with or
  // without out_dir: for the Python binding's Simulation.log().
  bool record_log = false;
};

class WalkSession {
 public:
  // Loads the models, builds the robot and the controller; with options.out_dir, creates the
  // folder, removes an old log.csv / summary.json and starts log.csv.partial. Throws
  // InputError / RunError. The walk is `scenario`'s sim, command, disturbances and world
  // sections; the controller runs with `settings` (usually the same configuration).
  WalkSession(const WalkConfig& scenario, const control::WalkingSettings& settings,
              const RunOptions& options);
  WalkSession(const WalkSession&) = delete;
  WalkSession& operator=(const WalkSession&) = delete;
  ~WalkSession();

  void Tick();
  // The scenario's duration is run, or the judge ended the run (fall or fault stop).
  bool done() const;
  // The summary; with out_dir, renames log.csv into place and writes summary.json. Once.
  WalkSummary Finish();

  // For the viewer and the video.
  const mjData& state() const { return robot_.data().mj(); }
  MujocoRobot& robot() { return robot_; }
  const control::WalkingController& controller() const { return controller_; }
  const control::ControllerTelemetry& telemetry() const { return controller_.telemetry(); }
  CommandSchedule& schedule() { return schedule_; }
  const WalkJudge& judge() const { return judge_; }
  const WalkLoop& loop() const { return loop_; }
  double time_s() const { return robot_.time_s(); }
  // With options.record_log; null otherwise.
  const WalkLogRecorder* recorded_log() const { return recorder_.get(); }
  const robot::RobotModel& controller_model() const { return models_.controller; }

 private:
  class TickHook;

  WalkConfig scenario_;
  control::WalkingSettings settings_;
  RunOptions options_;
  WalkModels models_;
  MujocoRobot robot_;
  std::mt19937_64 regulator_rng_;
  control::WalkingController controller_;
  WalkLoop loop_;
  MeasurementFaultInjector fault_;
  CommandSchedule schedule_;
  WalkJudge judge_;
  EstimationScore estimation_score_;
  std::unique_ptr<WalkLog> log_;               // with out_dir
  std::unique_ptr<WalkLogRecorder> recorder_;  // with options.record_log
  std::unique_ptr<TickHook> hook_;             // with options.on_tick
  ConsoleMessages console_;
  long total_ticks_;
  std::chrono::steady_clock::time_point wall_start_;
};

}  // namespace lipwalk::sim
