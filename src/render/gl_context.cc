#include "render/gl_context.h"

#include <GLFW/glfw3.h>

#include <cstdlib>

#include "common/error.h"

namespace lipwalk::render {
namespace {

std::string GlfwErrorText() {
  const char* description = nullptr;
  const int code = glfwGetError(&description);
  if (code == GLFW_NO_ERROR) return "no GLFW error reported";
  return std::string(description != nullptr ? description : "unknown GLFW error") +
         " (GLFW error " + std::to_string(code) + ")";
}

}  // namespace

std::string XvfbHint(const std::string& what) {
  return "run it under a virtual display: xvfb-run -a -s \"-screen 0 1280x1024x24\" " + what +
         " ... (Debian package xvfb)";
}

GlWindow::GlWindow(const WindowOptions& options, const std::string& what) {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || display[0] == '\0') {
    throw RunError(what + " needs an X display for OpenGL and DISPLAY is not set; " +
                   XvfbHint(what));
  }
  if (glfwInit() != GLFW_TRUE) {
    throw RunError(what + ": cannot start GLFW on display '" + display + "': " + GlfwErrorText() +
                   "; " + XvfbHint(what));
  }
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, options.visible ? 4 : 0);  // offscreen: MuJoCo's own multisampling
  window_ =
      glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (window_ == nullptr && options.visible) {
    glfwWindowHint(GLFW_SAMPLES, 0);  // some virtual displays offer no multisampled visual
    window_ =
        glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  }
  if (window_ == nullptr) {
    const std::string error = GlfwErrorText();
    glfwTerminate();
    throw RunError(what + ": cannot create an OpenGL window on display '" + display +
                   "': " + error + "; " + XvfbHint(what));
  }
  glfwMakeContextCurrent(window_);
}

GlWindow::~GlWindow() {
  if (window_ != nullptr) glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlWindow::FramebufferSize(int* width, int* height) const {
  glfwGetFramebufferSize(window_, width, height);
}

}  // namespace lipwalk::render
