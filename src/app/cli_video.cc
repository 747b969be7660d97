// `lipwalk video`: the walk of `lipwalk walk` (same runner, same outputs), rendered offscreen
// with MuJoCo's renderer while it runs and encoded by ffmpeg to DIR/walk.mp4: a camera
// following the torso, the time and the command overlaid. Needs an X display for the OpenGL
// context; on a headless machine: xvfb-run -a -s "-screen 0 1280x1024x24" lipwalk video ...

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/walk_setup.h"
#include "common/error.h"
#include "config/walk_config.h"
#include "render/walk_video.h"
#include "robot/robot_model.h"
#include "sim/walk_runner.h"
#include "sim/world.h"

namespace lipwalk::app {
namespace {

struct VideoOptions {
  std::string config_path;
  std::string out_dir = "out/video";
  std::vector<std::string> overrides;
  double duration_s = 0.0;  // 0: as configured
  int fps = 30;
  int width = 1280;
  int height = 720;
  bool quiet = false;
};

int RunVideoCommand(const VideoOptions& options) {
  const config::WalkConfig walk_config =
      ResolveWalkConfig(options.config_path, options.overrides, options.duration_s);
  // The renderer's own copy of the model: same geometry as the simulated world.
  const robot::RobotModel model =
      robot::RobotModel::Load(sim::ScenePath(walk_config), walk_config.robot);
  render::VideoSettings video_settings;
  video_settings.path = (std::filesystem::path(options.out_dir) / "walk.mp4").string();
  video_settings.width = options.width;
  video_settings.height = options.height;
  video_settings.fps = options.fps;
  video_settings.duration_s = walk_config.sim.duration_s;
  render::ValidateVideoSettings(model.mj(), video_settings);

  PrepareOutputFolder(options.out_dir, "--out");
  render::WalkVideo video(model, video_settings, walk_config.command);
  {
    std::ofstream effective(std::filesystem::path(options.out_dir) / "config.yaml");
    if (!effective) throw InputError("--out '" + options.out_dir + "': folder is not writable");
    effective << "# The effective configuration of this run (defaults filled in).\n"
              << config::ToYaml(walk_config);
  }
  sim::RunOptions run_options;
  run_options.out_dir = options.out_dir;
  run_options.progress = !options.quiet;
  // The walk runner's loop, a frame rendered after each tick that is due one.
  sim::WalkSession session(walk_config, walk_config, run_options);
  while (!session.done()) {
    session.Tick();
    video.OnTick(session.state(), session.telemetry());
  }
  const sim::WalkSummary summary = session.Finish();
  const int frames = video.Finish();

  nlohmann::json out = nlohmann::json::parse(sim::SummaryJson(summary));
  out["video"] = {{"path", video_settings.path},
                  {"frames", frames},
                  {"fps", options.fps},
                  {"width", options.width},
                  {"height", options.height}};
  std::cout << out.dump(2) << "\n";
  if (!options.quiet) {
    std::cerr << "lipwalk: wrote " << video_settings.path << " (" << frames << " frames, "
              << options.fps << " fps, " << options.width << "x" << options.height << ") and "
              << options.out_dir << "/{log.csv,summary.json,config.yaml}"
              << (summary.fell ? "; the robot FELL" : "; no fall") << "\n";
  }
  return summary.fell ? 3 : 0;
}

}  // namespace

void RegisterVideoCommand(CLI::App& app) {
  auto options = std::make_shared<VideoOptions>();
  CLI::App* video = app.add_subcommand(
      "video",
      "Walk as `lipwalk walk` and render it to DIR/walk.mp4 (MuJoCo offscreen + ffmpeg; "
      "needs an X display, e.g. xvfb-run -a -s \"-screen 0 1280x1024x24\"). Exit code 3 "
      "if it fell.");
  video->add_option("--config", options->config_path, "YAML configuration (see configs/)")
      ->check(CLI::ExistingFile);
  video->add_option("--out", options->out_dir, "output folder")->capture_default_str();
  video->add_option("--set", options->overrides,
                    "override one key, e.g. --set gait.step_time_s=0.32 (repeatable)");
  video
      ->add_option("--duration", options->duration_s,
                   "simulated seconds (overrides sim.duration_s)")
      ->check(PositiveNumber());
  video->add_option("--fps", options->fps, "frames per second of the video")
      ->check(CLI::Range(1, 240))
      ->capture_default_str();
  video
      ->add_option("--width", options->width,
                   "pixels, even, at most the model's offscreen width (offwidth)")
      ->capture_default_str();
  video
      ->add_option("--height", options->height,
                   "pixels, even, at most the model's offscreen height (offheight)")
      ->capture_default_str();
  video->add_flag("--quiet", options->quiet, "no progress lines");
  video->callback([options]() {
    const int code = RunVideoCommand(*options);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace lipwalk::app
