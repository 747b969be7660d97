#include "render/walk_video.h"

#include <cmath>
#include <cstdio>

#include "common/error.h"

namespace lipwalk::render {
namespace {

constexpr double kVelocityFilter_s = 0.5;  // time constant of the shown base velocity

const sim::CommandSegment& ActiveSegment(const std::vector<sim::CommandSegment>& schedule,
                                         double t_s) {
  std::size_t active = 0;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    if (schedule[i].t_s <= t_s) active = i;
  }
  return schedule[active];
}

const VideoSettings& Validated(const mjModel& model, const VideoSettings& settings) {
  ValidateVideoSettings(model, settings);
  return settings;
}

std::string Format(const char* format, double a, double b) {
  char text[64];
  std::snprintf(text, sizeof(text), format, a, b);
  return text;
}

}  // namespace

void ValidateVideoSettings(const mjModel& model, const VideoSettings& settings) {
  const int max_width = model.vis.global.offwidth;
  const int max_height = model.vis.global.offheight;
  if (settings.width < 16 || settings.height < 16 || settings.width > max_width ||
      settings.height > max_height) {
    throw InputError("--width " + std::to_string(settings.width) + " --height " +
                     std::to_string(settings.height) + ": the video must be from 16x16 up to " +
                     std::to_string(max_width) + "x" + std::to_string(max_height) +
                     ", the model's offscreen buffer (<visual><global offwidth offheight>)");
  }
  if (settings.width % 2 != 0 || settings.height % 2 != 0) {
    throw InputError("--width " + std::to_string(settings.width) + " --height " +
                     std::to_string(settings.height) +
                     ": both must be even (H.264 with yuv420p halves the color planes)");
  }
  if (settings.fps < 1 || settings.fps > 240) {
    throw InputError("--fps " + std::to_string(settings.fps) + ": must be in [1, 240]");
  }
}

WalkVideo::WalkVideo(const robot::RobotModel& model, const VideoSettings& settings,
                     std::vector<sim::CommandSegment> schedule)
    : settings_(Validated(model.mj(), settings)),
      schedule_(schedule.empty() ? std::vector<sim::CommandSegment>{sim::CommandSegment{}}
                                 : std::move(schedule)),
      max_frames_(std::lround(settings.duration_s * settings.fps)),
      window_(WindowOptions{settings.width, settings.height, "lipwalk video", false},
              "lipwalk video"),
      renderer_(model, /*offscreen=*/true),
      writer_(settings.path, settings.width, settings.height, settings.fps) {
  if (renderer_.offscreen_width() < settings.width ||
      renderer_.offscreen_height() < settings.height) {
    throw RunError("the offscreen buffer is only " + std::to_string(renderer_.offscreen_width()) +
                   "x" + std::to_string(renderer_.offscreen_height()));
  }
}

void WalkVideo::OnTick(const mjData& d, const control::ControllerTelemetry& telemetry) {
  const Eigen::Vector2d velocity(d.qvel[0], d.qvel[1]);
  if (last_time_s_ < 0.0) {
    filtered_velocity_ = velocity;
    renderer_.CenterOn(d);
  } else {
    const double alpha = std::min(1.0, (d.time - last_time_s_) / kVelocityFilter_s);
    filtered_velocity_ += alpha * (velocity - filtered_velocity_);
  }
  last_time_s_ = d.time;

  const long frame = writer_.frames();
  if (frame >= max_frames_) return;
  if (d.time + 1e-6 < static_cast<double>(frame) / settings_.fps) return;

  const sim::CommandSegment& command = ActiveSegment(schedule_, d.time);
  OverlayText state;
  state.corner = mjGRID_TOPLEFT;
  state.labels = "time\ncommand vx, vy\nfollowing\nbase velocity\nsteps";
  state.values = Format("%.2f s", d.time, 0.0) + "\n" +
                 Format("%+.2f, %+.2f m/s", command.vx_mps, command.vy_mps) + "\n" +
                 Format("%+.2f, %+.2f m/s", telemetry.command_applied.vx_mps,
                        telemetry.command_applied.vy_mps) +
                 "\n" + Format("%+.2f, %+.2f m/s", filtered_velocity_.x(), filtered_velocity_.y()) +
                 "\n" + std::to_string(telemetry.steps) +
                 (telemetry.mode == control::GaitMode::kDamping ? "  FELL" : "");
  const mjrRect viewport{0, 0, settings_.width, settings_.height};
  renderer_.Render(d, viewport, {state});
  renderer_.ReadPixels(viewport, &pixels_);
  writer_.Write(pixels_);
}

int WalkVideo::Finish() {
  writer_.Finish();
  return writer_.frames();
}

}  // namespace lipwalk::render
