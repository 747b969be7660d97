#include "sim/walk_session.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "common/error.h"

namespace lipwalk::sim {
namespace {

using Clock = std::chrono::steady_clock;

// Creates the output folder and removes the outputs of an earlier run: never leave an old
// result beside a new run.
void PrepareOutputDir(const std::string& out_dir) {
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) {
    throw RunError("cannot create output folder '" + out_dir + "': " + error.message());
  }
  for (const char* name : {"log.csv", "summary.json"}) {
    std::filesystem::remove(std::filesystem::path(out_dir) / name, error);
  }
}

void WriteSummaryJson(const std::filesystem::path& out_dir, const WalkSummary& summary) {
  std::ofstream json(out_dir / "summary.json.partial");
  json << SummaryJson(summary) << "\n";
  json.close();
  std::filesystem::rename(out_dir / "summary.json.partial", out_dir / "summary.json");
}

}  // namespace

// RunOptions::on_tick as a loop part.
class WalkSession::TickHook final : public LoopPart {
 public:
  TickHook(const RunOptions& options, const MujocoRobot& robot)
      : on_tick_(options.on_tick), robot_(&robot) {}
  void AfterTick(const TickContext& tick) override {
    on_tick_(robot_->data().mj(), tick.controller->telemetry());
  }

 private:
  std::function<void(const mjData&, const control::ControllerTelemetry&)> on_tick_;
  const MujocoRobot* robot_;
};

WalkSession::WalkSession(const WalkConfig& scenario, const control::WalkingSettings& settings,
                         const RunOptions& options)
    : scenario_(scenario),
      settings_(settings),
      options_(options),
      models_(LoadWalkModels(scenario)),
      robot_(models_.world, settings.control_period_s),
      regulator_rng_(settings.regulator.seed),
      controller_(models_.controller, settings, regulator_rng_, &robot_),
      loop_(robot_, controller_, settings.control_period_s),
      fault_(scenario.world.measurement_fault),
      schedule_(scenario, &robot_),
      judge_(scenario, robot_.base_state(), !options.endless, settings.control_period_s),
      estimation_score_(robot_.base_state(), scenario.sim.duration_s),
      console_(settings.envelope, judge_, scenario.sim.duration_s, options.progress),
      total_ticks_(std::lround(scenario.sim.duration_s / robot_.control_dt_s())) {
  robot_.SetSensors(scenario.world.sensors, scenario.sim.seed);
  robot_.SetActuationDelay(scenario.world.actuation_delay_ticks);
  if (!options.out_dir.empty()) {
    PrepareOutputDir(options.out_dir);
    log_ = std::make_unique<WalkLog>(std::filesystem::path(options.out_dir) / "log.csv",
                                     models_.controller, scenario.sim.log_rate_hz,
                                     robot_.control_dt_s());
  }
  if (options.record_log) {
    recorder_ = std::make_unique<WalkLogRecorder>(models_.controller, scenario.sim.log_rate_hz,
                                                  robot_.control_dt_s(), total_ticks_);
  }
  if (options.on_tick) hook_ = std::make_unique<TickHook>(options, robot_);
  // The fault corrupts what the schedule and the controller see this tick; the judge decides
  // (and may enter damping mode) before the log records the tick.
  loop_.Add(&fault_);
  loop_.Add(&schedule_);
  loop_.Add(&judge_);
  loop_.Add(&estimation_score_);
  if (log_) loop_.Add(log_.get());
  if (recorder_) loop_.Add(recorder_.get());
  if (hook_) loop_.Add(hook_.get());
  loop_.Add(&console_);
  wall_start_ = Clock::now();
}

WalkSession::~WalkSession() = default;

void WalkSession::Tick() { loop_.Tick(); }

bool WalkSession::done() const {
  return judge_.done() || (!options_.endless && loop_.ticks() >= total_ticks_);
}

WalkSummary WalkSession::Finish() {
  WalkSummary summary = judge_.Verdict(robot_.base_state());
  summary.steps = controller_.telemetry().steps;
  summary.stopped = controller_.stopped();
  summary.counters = controller_.telemetry();
  summary.estimator = config::ToString(settings_.estimator);
  summary.estimation = estimation_score_.Result();
  summary.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start_).count();
  const double wall_s = std::max(summary.wall_time_s, 1e-9);
  summary.realtime_factor = summary.duration_s / wall_s;
  summary.controller_share = loop_.timing().controller_s / wall_s;
  summary.physics_share = robot_.physics_seconds() / wall_s;
  summary.max_loop_closure_error_m = robot_.max_closure_error_m();
  summary.tick_overruns = loop_.timing().overruns;
  summary.max_tick_s = loop_.timing().max_tick_s;
  if (log_) {
    log_->Commit();
    log_.reset();
    WriteSummaryJson(options_.out_dir, summary);
  }
  return summary;
}

}  // namespace lipwalk::sim
