#pragma once
// `lipwalk view`: a window showing the robot walking in real time under the walking controller,
// the command changed from the keyboard:
//   Up / Down      vx + / - 0.05 m/s          Left / Right   vy + / - 0.05 m/s (+y is left)
//   P / Shift+P    push the torso 150 N to the left / right for 0.1 s
//   Space          pause / resume              R              reset (new controller, stand key)
//   Esc            quit                        mouse wheel    zoom
// The command, the time, the measured base velocity, the stance foot and the fall status are
// drawn on screen. The loop is the walk runner's (a sim::WalkSession: the configured world, the
// same fall criterion and fail-safe, no end time); the keys add commands and pushes to its
// schedule instead of the configured ones.
//
// For tests: `exit_after_s` > 0 runs that many simulated seconds, saves a screenshot of the
// window (PNG) if a path is given, and returns.

#include <string>

#include "control/walking_controller.h"
#include "sim/walk_runner.h"

namespace lipwalk::render {

struct ViewerOptions {
  // The world (model, friction, regulator seed) and the command at start: the scenario's first
  // command segment. Its schedule and pushes are not replayed: the keys drive the command.
  sim::WalkConfig scenario;
  control::WalkingSettings settings;
  int width = 1280;
  int height = 720;
  double exit_after_s = 0.0;    // 0: until the window is closed
  std::string screenshot_path;  // with exit_after_s: the window's image at the end, PNG
};

struct ViewerResult {
  double time_s = 0.0;  // simulated time since the last reset
  bool fell = false;
  int steps = 0;
  int frames = 0;
};

// Throws lipwalk::RunError without an X display (the message says how to run under Xvfb).
ViewerResult RunViewer(const ViewerOptions& options);

}  // namespace lipwalk::render
