#pragma once
// MuJoCo's renderer (mjv scene + mjr context) for one model, with a camera that follows the
// robot's torso and text overlays. Needs a current OpenGL context (render/gl_context.h).

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "robot/robot_model.h"

namespace lipwalk::render {

// Two-column text (labels left, values right) in one corner of the image.
struct OverlayText {
  int corner = mjGRID_TOPLEFT;  // mjGRID_*
  std::string labels;           // lines separated by '\n'
  std::string values;
};

class SceneRenderer {
 public:
  // `offscreen`: render into MuJoCo's offscreen buffer, whose size is the model's
  // <visual><global offwidth offheight>; otherwise into the window's framebuffer.
  SceneRenderer(const robot::RobotModel& model, bool offscreen);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // The offscreen buffer's size as allocated (0 x 0 if the context has none).
  int offscreen_width() const { return context_.offWidth; }
  int offscreen_height() const { return context_.offHeight; }

  // The tracking camera: distance, azimuth, elevation around the torso.
  mjvCamera& camera() { return camera_; }
  // Puts the camera's look-at point on the torso now (no glide from the origin).
  void CenterOn(const mjData& d);

  // Draws the scene of the positions in `d` (copied first: MuJoCo's scene update needs a mutable
  // mjData) into `viewport`, then the overlays.
  void Render(const mjData& d, const mjrRect& viewport, const std::vector<OverlayText>& overlays);

  // The pixels of `viewport` of the buffer just drawn, RGB, bottom row first.
  void ReadPixels(const mjrRect& viewport, std::vector<unsigned char>* rgb);

 private:
  const robot::RobotModel* model_;
  robot::RobotData scratch_;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjvPerturb perturb_;
  mjrContext context_;
};

}  // namespace lipwalk::render
