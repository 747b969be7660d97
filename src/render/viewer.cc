#include "render/viewer.h"
#include "sim/world.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

#include "common/error.h"
#include "render/ffmpeg_output.h"
#include "render/gl_context.h"
#include "render/scene_renderer.h"
#include "robot/robot_model.h"
#include "sim/walk_session.h"

namespace lipwalk::render {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kCommandStep_mps = 0.05;
constexpr double kMaxVx_mps = 1.5;  // the configuration's ranges (src/config/walk_config.cc)
constexpr double kMaxVy_mps = 0.6;
constexpr double kPushForce_N = 150.0;
constexpr double kPushDuration_s = 0.1;
constexpr double kVelocityFilter_s = 0.5;
constexpr double kFrameTime_s = 1.0 / 60.0;
// Wall-clock budget for simulating one frame's worth of time; beyond it the viewer goes on in slow
// motion instead of falling ever further behind. Generous because software OpenGL (Xvfb) draws
// only a few frames per second, and each frame then has a few hundred ms to catch up.
constexpr double kMaxSimulationPerFrame_s = 0.15;

std::string Format(const char* format, double a, double b = 0.0) {
  char text[96];
  std::snprintf(text, sizeof(text), format, a, b);
  return text;
}

// The renderer's own copy of the model: the geometry of the simulated world.
robot::RobotModel LoadRenderModel(const sim::WalkConfig& scenario) {
  return robot::RobotModel::Load(sim::ScenePath(scenario), scenario.robot);
}

// The session's scenario: the world of the configuration, the first command, no end; the keys
// add commands and pushes to its schedule as they come.
sim::WalkConfig InteractiveScenario(const sim::WalkConfig& configured) {
  sim::WalkConfig scenario = configured;
  const sim::CommandSegment& first = configured.command.front();
  scenario.command = {sim::CommandSegment{0.0, first.vx_mps, first.vy_mps, 0.0}};
  scenario.disturbances.clear();
  scenario.world.measurement_fault = sim::MeasurementFault{};
  scenario.sim.stop_at_end_s = 0.0;
  return scenario;
}

class Viewer {
 public:
  explicit Viewer(const ViewerOptions& options)
      : options_(options),
        scenario_(InteractiveScenario(options.scenario)),
        render_model_(LoadRenderModel(options.scenario)),
        window_(
            WindowOptions{options.width, options.height,
                          "lipwalk view: arrows command, P push, Space pause, R reset, Esc quit",
                          true},
            "lipwalk view"),
        renderer_(render_model_, /*offscreen=*/false) {
    glfwSetWindowUserPointer(window_.get(), this);
    glfwSetKeyCallback(window_.get(), [](GLFWwindow* window, int key, int, int action, int mods) {
      static_cast<Viewer*>(glfwGetWindowUserPointer(window))->OnKey(key, action, mods);
    });
    glfwSetScrollCallback(window_.get(), [](GLFWwindow* window, double, double dy) {
      static_cast<Viewer*>(glfwGetWindowUserPointer(window))->OnScroll(dy);
    });
    glfwSwapInterval(1);
    Reset();
  }

  ViewerResult Run();

 private:
  void Reset();
  void Tick();
  void AdvanceToWallClock();
  void Draw(const mjrRect& viewport);
  void OnKey(int key, int action, int mods);
  void OnScroll(double dy);
  double time_since_reset() const { return session_->time_s(); }
  // Fell, damped for a moment, now lying still: nothing left to simulate until a reset.
  bool stopped() const { return session_->done(); }
  // The keys' command from now on.
  void CommandChanged() {
    session_->schedule().AddCommand(
        sim::CommandSegment{session_->time_s(), command_.vx_mps, command_.vy_mps, 0.0});
  }
  bool exit_due() const {
    return options_.exit_after_s > 0.0 &&
           (time_since_reset() >= options_.exit_after_s - 1e-9 || stopped());
  }

  ViewerOptions options_;
  const sim::WalkConfig scenario_;
  const robot::RobotModel render_model_;
  GlWindow window_;  // before the renderer: it needs the OpenGL context
  SceneRenderer renderer_;
  std::unique_ptr<sim::WalkSession> session_;  // the walk runner's loop, a new one per reset

  control::WalkCommand command_;  // shown; the session's schedule holds it
  bool paused_ = false;
  double push_until_s_ = -1.0;
  Eigen::Vector2d filtered_velocity_ = Eigen::Vector2d::Zero();
  // Real-time pacing: the simulated and the wall time at the last synchronisation.
  double sync_sim_s_ = 0.0;
  Clock::time_point sync_wall_;
  bool resync_ = true;
  int frames_ = 0;
};

void Viewer::Reset() {
  sim::RunOptions run_options;
  run_options.endless = true;
  session_ = std::make_unique<sim::WalkSession>(scenario_, options_.settings, run_options);
  const sim::CommandSegment& first = scenario_.command.front();
  command_ = control::WalkCommand{first.vx_mps, first.vy_mps};
  push_until_s_ = -1.0;
  filtered_velocity_.setZero();
  resync_ = true;
  // Positions of the stand pose for drawing (mj_step1 recomputes them; no dynamics touched).
  sim::MujocoRobot& robot = session_->robot();
  mj_kinematics(&robot.model().mj(), &robot.data().mj());
  mj_comPos(&robot.model().mj(), &robot.data().mj());
  renderer_.CenterOn(session_->state());
}

void Viewer::Tick() {
  session_->Tick();
  const mjData& d = session_->state();
  const double alpha = std::min(1.0, session_->robot().control_dt_s() / kVelocityFilter_s);
  filtered_velocity_ += alpha * (Eigen::Vector2d(d.qvel[0], d.qvel[1]) - filtered_velocity_);
}

void Viewer::AdvanceToWallClock() {
  const Clock::time_point now = Clock::now();
  const mjData& d = session_->state();
  if (resync_) {
    sync_sim_s_ = d.time;
    sync_wall_ = now;
    resync_ = false;
    return;
  }
  const double target_s = sync_sim_s_ + std::chrono::duration<double>(now - sync_wall_).count();
  while (d.time < target_s) {
    if (stopped() || exit_due()) return;
    Tick();
    if (std::chrono::duration<double>(Clock::now() - now).count() > kMaxSimulationPerFrame_s) {
      resync_ = true;  // slower than real time: go on in slow motion rather than fall behind
      return;
    }
  }
}

void Viewer::Draw(const mjrRect& viewport) {
  const mjData& d = session_->state();
  const control::ControllerTelemetry& telemetry = session_->telemetry();
  std::string status = telemetry.mode == control::GaitMode::kStanding   ? "standing"
                       : telemetry.mode == control::GaitMode::kStepping ? "stepping"
                                                                        : "damping";
  if (session_->judge().fell()) status = "FELL (R resets)";
  if (paused_) status += ", PAUSED";
  if (d.time < push_until_s_) status += ", PUSH";
  OverlayText state;
  state.corner = mjGRID_TOPLEFT;
  state.labels = "time\ncommand vx, vy\nfollowing\nbase velocity\nstance\nsteps\nstatus";
  state.values = Format("%.2f s", time_since_reset()) + "\n" +
                 Format("%+.2f, %+.2f m/s", command_.vx_mps, command_.vy_mps) + "\n" +
                 Format("%+.2f, %+.2f m/s", telemetry.command_applied.vx_mps,
                        telemetry.command_applied.vy_mps) +
                 "\n" + Format("%+.2f, %+.2f m/s", filtered_velocity_.x(), filtered_velocity_.y()) +
                 "\n" + robot::SideName(telemetry.stance) + "\n" + std::to_string(telemetry.steps) +
                 "\n" + status;
  OverlayText keys;
  keys.corner = mjGRID_BOTTOMLEFT;
  keys.labels = "Up / Down\nLeft / Right\nP / Shift+P\nSpace\nR\nEsc";
  keys.values = "vx +/- 0.05\nvy +/- 0.05\npush left / right\npause\nreset\nquit";
  renderer_.Render(d, viewport, {state, keys});
}

void Viewer::OnKey(int key, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  switch (key) {
    case GLFW_KEY_UP:
      command_.vx_mps = std::min(kMaxVx_mps, command_.vx_mps + kCommandStep_mps);
      break;
    case GLFW_KEY_DOWN:
      command_.vx_mps = std::max(-kMaxVx_mps, command_.vx_mps - kCommandStep_mps);
      break;
    case GLFW_KEY_LEFT:
      command_.vy_mps = std::min(kMaxVy_mps, command_.vy_mps + kCommandStep_mps);
      break;
    case GLFW_KEY_RIGHT:
      command_.vy_mps = std::max(-kMaxVy_mps, command_.vy_mps - kCommandStep_mps);
      break;
    case GLFW_KEY_P:
      if (action == GLFW_PRESS) {
        const double force_y_N = (mods & GLFW_MOD_SHIFT) ? -kPushForce_N : kPushForce_N;
        session_->schedule().AddPush(
            sim::Disturbance{session_->time_s(), {0.0, force_y_N, 0.0}, kPushDuration_s});
        push_until_s_ = session_->time_s() + kPushDuration_s;
      }
      break;
    case GLFW_KEY_SPACE:
      if (action == GLFW_PRESS) {
        paused_ = !paused_;
        resync_ = true;
      }
      break;
    case GLFW_KEY_R:
      if (action == GLFW_PRESS) Reset();
      break;
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window_.get(), GLFW_TRUE); break;
    default: break;
  }
  // Commands stay on the 0.05 grid despite floating-point sums.
  command_.vx_mps = std::round(command_.vx_mps / kCommandStep_mps) * kCommandStep_mps;
  command_.vy_mps = std::round(command_.vy_mps / kCommandStep_mps) * kCommandStep_mps;
  if (key == GLFW_KEY_UP || key == GLFW_KEY_DOWN || key == GLFW_KEY_LEFT || key == GLFW_KEY_RIGHT) {
    CommandChanged();
  }
}

void Viewer::OnScroll(double dy) {
  mjvCamera& camera = renderer_.camera();
  camera.distance = std::clamp(camera.distance * std::pow(0.9, dy), 1.0, 15.0);
}

ViewerResult Viewer::Run() {
  std::vector<unsigned char> pixels;
  while (!glfwWindowShouldClose(window_.get())) {
    const Clock::time_point frame_start = Clock::now();
    glfwPollEvents();
    if (!paused_) AdvanceToWallClock();
    int width = 0;
    int height = 0;
    window_.FramebufferSize(&width, &height);
    const mjrRect viewport{0, 0, width, height};
    Draw(viewport);
    ++frames_;
    const bool done = exit_due();
    if (done && !options_.screenshot_path.empty()) {
      renderer_.ReadPixels(viewport, &pixels);  // the back buffer, before the swap
      WritePng(options_.screenshot_path, width, height, pixels);
    }
    glfwSwapBuffers(window_.get());
    if (done) break;
    const double spent = std::chrono::duration<double>(Clock::now() - frame_start).count();
    if (spent < kFrameTime_s) {  // no vsync on virtual displays: do not spin
      std::this_thread::sleep_for(std::chrono::duration<double>(kFrameTime_s - spent));
    }
  }
  ViewerResult result;
  result.time_s = time_since_reset();
  result.fell = session_->judge().fell();
  result.steps = session_->telemetry().steps;
  result.frames = frames_;
  return result;
}

}  // namespace

ViewerResult RunViewer(const ViewerOptions& options) {
  if (options.scenario.command.empty()) throw InputError("the command schedule is empty");
  Viewer viewer(options);
  return viewer.Run();
}

}  // namespace lipwalk::render
