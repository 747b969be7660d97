#pragma once
// The OpenGL context of the renderer and the viewer: a GLFW window on an X display (a hidden one
// for offscreen video). Headless machines run under a virtual display:
//   xvfb-run -a -s "-screen 0 1280x1024x24" lipwalk video ...
// No global state of ours: GLFW's own (glfwInit) is owned by the window, one per process.

#include <string>

struct GLFWwindow;

namespace lipwalk::render {

struct WindowOptions {
  int width = 1280;
  int height = 720;
  std::string title = "lipwalk";
  bool visible = true;  // false: a hidden window, only for its OpenGL context (offscreen video)
};

// The command line that runs `what` under a virtual X display, for error messages.
std::string XvfbHint(const std::string& what);

class GlWindow {
 public:
  // Throws lipwalk::RunError when there is no X display (DISPLAY unset), when GLFW cannot start
  // or the window cannot be made; the message says how to run under Xvfb. `what` names the
  // command for that message (e.g. "lipwalk video").
  GlWindow(const WindowOptions& options, const std::string& what);
  ~GlWindow();
  GlWindow(const GlWindow&) = delete;
  GlWindow& operator=(const GlWindow&) = delete;

  GLFWwindow* get() const { return window_; }
  // The framebuffer size in pixels (may differ from the window size on HiDPI screens).
  void FramebufferSize(int* width, int* height) const;

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace lipwalk::render
