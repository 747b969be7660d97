#include "render/viewer.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include "common/error.h"
#include "render/ffmpeg_output.h"
#include "render/gl_context.h"
#include "render/scene_renderer.h"
#include "robot/robot_model.h"
#include "sim/mujoco_robot.h"

namespace lipwalk::render {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kCommandStep_mps = 0.05;
constexpr double kMaxVx_mps = 1.5;  // the configuration's ranges (src/config/walk_config.cc)
constexpr double kMaxVy_mps = 0.6;
constexpr double kPushForce_N = 150.0;
constexpr double kPushDuration_s = 0.1;
constexpr double kDampingAfterFall_s = 0.5;  // as the walk runner: damp, then stop simulating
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

robot::RobotModel LoadWorld(const sim::WalkScenario& scenario) {
  robot::RobotModel world = robot::RobotModel::Load(
      scenario.model_path.empty() ? robot::RobotModel::DefaultScenePath() : scenario.model_path);
  mjModel& m = world.mutable_mj();
  for (int geom : {world.floor_geom(), world.foot_geom(robot::Side::kLeft),
                   world.foot_geom(robot::Side::kRight)}) {
    m.geom_friction[3 * geom] = scenario.friction;
  }
  return world;
}

class Viewer {
 public:
  explicit Viewer(const ViewerOptions& options)
      : options_(options),
        world_(LoadWorld(options.scenario)),
        controller_model_(robot::RobotModel::Load(world_.path())),
        window_(WindowOptions{options.width, options.height,
                              "lipwalk view: arrows command, P push, Space pause, R reset, Esc quit",
                              true},
                "lipwalk view"),
        renderer_(world_, /*offscreen=*/false) {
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
  double time_since_reset() const { return robot_->data().mj().time - reset_time_s_; }
  // Fell, damped for a moment, now lying still: nothing left to simulate until a reset.
  bool stopped() const {
    return fell_ && robot_->data().mj().time >= fall_time_s_ + kDampingAfterFall_s;
  }
  bool exit_due() const {
    return options_.exit_after_s > 0.0 &&
           (time_since_reset() >= options_.exit_after_s - 1e-9 || stopped());
  }

  ViewerOptions options_;
  robot::RobotModel world_;
  const robot::RobotModel controller_model_;
  GlWindow window_;  // before the renderer: it needs the OpenGL context
  SceneRenderer renderer_;
  std::unique_ptr<sim::MujocoRobot> robot_;
  std::unique_ptr<control::WalkingController> controller_;

  control::WalkCommand command_;
  bool paused_ = false;
  bool fell_ = false;
  double fall_time_s_ = -1.0;
  double reset_time_s_ = 0.0;
  double push_until_s_ = -1.0;
  double push_force_y_N_ = 0.0;
  Eigen::Vector2d filtered_velocity_ = Eigen::Vector2d::Zero();
  // Real-time pacing: the simulated and the wall time at the last synchronisation.
  double sync_sim_s_ = 0.0;
  Clock::time_point sync_wall_;
  bool resync_ = true;
  int frames_ = 0;
};

void Viewer::Reset() {
  robot_ = std::make_unique<sim::MujocoRobot>(world_);  // at the stand key
  std::mt19937_64 rng(options_.scenario.regulator_seed);
  controller_ =
      std::make_unique<control::WalkingController>(controller_model_, options_.settings, rng);
  const sim::CommandSegment& first = options_.scenario.command.front();
  command_ = control::WalkCommand{first.vx_mps, first.vy_mps};
  fell_ = false;
  fall_time_s_ = -1.0;
  push_until_s_ = -1.0;
  reset_time_s_ = robot_->data().mj().time;
  filtered_velocity_.setZero();
  resync_ = true;
  // Positions of the stand pose for drawing (mj_step1 recomputes them; no dynamics touched).
  mj_kinematics(&world_.mj(), &robot_->data().mj());
  mj_comPos(&world_.mj(), &robot_->data().mj());
  renderer_.CenterOn(robot_->data().mj());
}

void Viewer::Tick() {
  sim::MujocoRobot& robot = *robot_;
  robot.BeginTick();
  const control::Measurement& measurement = robot.Read();
  const bool pushing = measurement.time_s < push_until_s_;
  robot.SetTorsoForce(Eigen::Vector3d(0.0, pushing ? push_force_y_N_ : 0.0, 0.0));
  const control::TorqueCommand& torque = controller_->Step(measurement, command_);
  robot.Write(torque);
  robot.FinishTick();

  const mjData& d = robot.data().mj();
  const double alpha = std::min(1.0, robot.control_dt_s() / kVelocityFilter_s);
  filtered_velocity_ += alpha * (Eigen::Vector2d(d.qvel[0], d.qvel[1]) - filtered_velocity_);
  if (!fell_ && sim::TorsoFallen(d)) {
    fell_ = true;
    fall_time_s_ = d.time;
    controller_->EnterDampingMode();
  }
}

void Viewer::AdvanceToWallClock() {
  const Clock::time_point now = Clock::now();
  const mjData& d = robot_->data().mj();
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
  const mjData& d = robot_->data().mj();
  const control::ControllerTelemetry& telemetry = controller_->telemetry();
  std::string status = telemetry.mode == control::GaitMode::kStanding   ? "standing"
                       : telemetry.mode == control::GaitMode::kStepping ? "stepping"
                                                                        : "damping";
  if (fell_) status = "FELL (R resets)";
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
                 "\n" + robot::SideName(telemetry.stance) + "\n" +
                 std::to_string(telemetry.steps) + "\n" + status;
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
        push_force_y_N_ = (mods & GLFW_MOD_SHIFT) ? -kPushForce_N : kPushForce_N;
        push_until_s_ = robot_->data().mj().time + kPushDuration_s;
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
    case GLFW_KEY_ESCAPE:
      glfwSetWindowShouldClose(window_.get(), GLFW_TRUE);
      break;
    default:
      break;
  }
  // Commands stay on the 0.05 grid despite floating-point sums.
  command_.vx_mps = std::round(command_.vx_mps / kCommandStep_mps) * kCommandStep_mps;
  command_.vy_mps = std::round(command_.vy_mps / kCommandStep_mps) * kCommandStep_mps;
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
  result.fell = fell_;
  result.steps = controller_->telemetry().steps;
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
