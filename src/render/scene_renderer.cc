#include "render/scene_renderer.h"

#include "common/error.h"

namespace lipwalk::render {
namespace {

constexpr int kMaxGeoms = 2000;

}  // namespace

SceneRenderer::SceneRenderer(const robot::RobotModel& model, bool offscreen)
    : model_(&model), scratch_(model) {
  const mjModel& m = model.mj();
  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjv_defaultPerturb(&perturb_);
  mjr_defaultContext(&context_);
  mjv_makeScene(&m, &scene_, kMaxGeoms);
  mjr_makeContext(&m, &context_, mjFONTSCALE_150);
  mjr_setBuffer(offscreen ? mjFB_OFFSCREEN : mjFB_WINDOW, &context_);
  if (offscreen && context_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw RunError("the OpenGL context has no offscreen framebuffer for MuJoCo's renderer");
  }
  // No floor reflection: it draws the scene twice, which software OpenGL (Xvfb, llvmpipe) pays
  // for with about half the frame time, for a floor whose reflectance is 0.05. Shadows stay:
  // they show when a foot is on the ground.
  scene_.flags[mjRND_REFLECTION] = 0;
  camera_.type = mjCAMERA_TRACKING;
  camera_.trackbodyid = model.torso_body();
  camera_.distance = 3.2;
  camera_.azimuth = 135.0;  // in front of the robot and to its right (it walks along +x)
  camera_.elevation = -12.0;
}

SceneRenderer::~SceneRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void SceneRenderer::CenterOn(const mjData& d) {
  const int body = model_->torso_body();
  for (int i = 0; i < 3; ++i) camera_.lookat[i] = d.xpos[3 * body + i];
}

void SceneRenderer::Render(const mjData& d, const mjrRect& viewport,
                           const std::vector<OverlayText>& overlays) {
  const mjModel& m = model_->mj();
  // The scene is drawn from a copy: the positions, then the position-dependent quantities
  // (a full mj_copyData would move MuJoCo's ~11 MB stack every frame).
  mjData& copy = scratch_.mj();
  copy.time = d.time;
  mju_copy(copy.qpos, d.qpos, m.nq);
  mju_copy(copy.mocap_pos, d.mocap_pos, 3 * m.nmocap);
  mju_copy(copy.mocap_quat, d.mocap_quat, 4 * m.nmocap);
  mj_kinematics(&m, &copy);
  mj_comPos(&m, &copy);
  mj_camlight(&m, &copy);
  mjv_updateScene(&m, &copy, &option_, &perturb_, &camera_, mjCAT_ALL, &scene_);
  mjr_render(viewport, &scene_, &context_);
  for (const OverlayText& text : overlays) {
    mjr_overlay(mjFONT_NORMAL, text.corner, viewport, text.labels.c_str(), text.values.c_str(),
                &context_);
  }
}

void SceneRenderer::ReadPixels(const mjrRect& viewport, std::vector<unsigned char>* rgb) {
  rgb->resize(static_cast<std::size_t>(3) * viewport.width * viewport.height);
  mjr_readPixels(rgb->data(), nullptr, viewport, &context_);
}

}  // namespace lipwalk::render
