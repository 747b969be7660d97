#pragma once
// A walk rendered to MP4 while it runs: called after every tick of the walk (`lipwalk video`
// ticks a sim::WalkSession and calls OnTick; sim::RunOptions::on_tick works too), it renders
// offscreen at a fixed frame rate with a camera following the torso, overlays the time and the
// command, and pipes the frames to ffmpeg.
//
// Frame k shows the state at t = k / fps (k = 0 .. round(duration * fps) - 1), so a run of
// D seconds gives exactly round(D * fps) frames (fewer if the robot fell and the run stopped).

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "control/walking_controller.h"
#include "render/ffmpeg_output.h"
#include "render/gl_context.h"
#include "render/scene_renderer.h"
#include "robot/robot_model.h"
#include "sim/walk_runner.h"

namespace lipwalk::render {

struct VideoSettings {
  std::string path;  // the MP4 file
  int width = 1280;
  int height = 720;
  int fps = 30;
  double duration_s = 0.0;  // the run's simulated length: the number of frames
};

// Throws lipwalk::InputError unless width x height fits the model's offscreen buffer
// (<visual><global offwidth offheight> of the scene) and the frame rate is usable.
void ValidateVideoSettings(const mjModel& model, const VideoSettings& settings);

class WalkVideo {
 public:
  // Opens the OpenGL context (throws lipwalk::RunError without an X display) and starts ffmpeg.
  // `schedule` is the scenario's command schedule, shown on the video.
  WalkVideo(const robot::RobotModel& model, const VideoSettings& settings,
            std::vector<sim::CommandSegment> schedule);

  // After every control tick of the walk.
  void OnTick(const mjData& d, const control::ControllerTelemetry& telemetry);

  // Ends the video and renames it into place; returns the number of frames.
  int Finish();
  int frames() const { return writer_.frames(); }

 private:
  VideoSettings settings_;
  std::vector<sim::CommandSegment> schedule_;
  long max_frames_;
  GlWindow window_;  // first: the renderer needs its OpenGL context
  SceneRenderer renderer_;
  Mp4Writer writer_;
  std::vector<unsigned char> pixels_;
  Eigen::Vector2d filtered_velocity_ = Eigen::Vector2d::Zero();
  double last_time_s_ = -1.0;
};

}  // namespace lipwalk::render
