// `lipwalk view`: the robot walking in real time in a window, the command from the keyboard
// (see src/render/viewer.h for the keys). `--exit-after S --screenshot FILE` runs S simulated
// seconds and saves the window as a PNG: how the tests and scripts/check_viewer.sh check it
// under Xvfb.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/walk_setup.h"
#include "common/error.h"
#include "config/walk_config.h"
#include "render/viewer.h"

namespace lipwalk::app {
namespace {

struct ViewOptions {
  std::string config_path;
  std::vector<std::string> overrides;
  double exit_after_s = 0.0;
  std::string screenshot_path;
  int width = 1280;
  int height = 720;
};

int RunViewCommand(const ViewOptions& options) {
  const config::WalkConfig walk_config =
      ResolveWalkConfig(options.config_path, options.overrides, 0.0);
  if (!options.screenshot_path.empty()) {  // before the window opens, not after the run
    const std::filesystem::path folder =
        std::filesystem::path(options.screenshot_path).parent_path();
    CheckWritableFolder(folder.empty() ? std::filesystem::path(".") : folder, "--screenshot");
  }
  render::ViewerOptions viewer;
  viewer.scenario = walk_config;
  viewer.settings = walk_config;
  viewer.width = options.width;
  viewer.height = options.height;
  viewer.exit_after_s = options.exit_after_s;
  viewer.screenshot_path = options.screenshot_path;
  const render::ViewerResult result = render::RunViewer(viewer);
  nlohmann::json out = {{"time_s", result.time_s},
                        {"fell", result.fell},
                        {"steps", result.steps},
                        {"frames", result.frames}};
  if (!options.screenshot_path.empty()) out["screenshot"] = options.screenshot_path;
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace

void RegisterViewCommand(CLI::App& app) {
  auto options = std::make_shared<ViewOptions>();
  CLI::App* view = app.add_subcommand(
      "view",
      "Watch the robot walk in a window, in real time: Up/Down vx, Left/Right vy, "
      "P push (Shift+P the other way), Space pause, R reset, Esc quit.");
  view->add_option("--config", options->config_path,
                   "YAML configuration (see configs/): the robot, gains and the starting command")
      ->check(CLI::ExistingFile);
  view->add_option("--set", options->overrides,
                   "override one key, e.g. --set gait.step_time_s=0.32 (repeatable)");
  CLI::Option* exit_after =
      view->add_option("--exit-after", options->exit_after_s,
                       "quit after this many simulated seconds (for tests and scripts)")
          ->check(PositiveNumber());
  view->add_option("--screenshot", options->screenshot_path,
                   "with --exit-after: save the window as this PNG file at the end")
      ->needs(exit_after);
  view->add_option("--width", options->width, "window width in pixels")
      ->check(CLI::Range(320, 3840))
      ->capture_default_str();
  view->add_option("--height", options->height, "window height in pixels")
      ->check(CLI::Range(240, 2160))
      ->capture_default_str();
  view->callback([options]() {
    const int code = RunViewCommand(*options);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace lipwalk::app
