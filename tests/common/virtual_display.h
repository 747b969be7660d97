#pragma once
// Test helper: a virtual X display (Xvfb on a free display number chosen by Xvfb itself through
// -displayfd) for tests that run `lipwalk video` or `lipwalk view` on a headless machine. Started
// directly rather than through xvfb-run: concurrent xvfb-run calls race on display numbers and on
// their temporary folders, and xvfb-run then replaces lipwalk's exit code with its own. For the
// test targets that link lipwalk_render (render, app).

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "render/ffmpeg_output.h"

namespace lipwalk::testing {

class VirtualDisplay {
 public:
  VirtualDisplay() = default;
  VirtualDisplay(const VirtualDisplay&) = delete;
  VirtualDisplay& operator=(const VirtualDisplay&) = delete;
  ~VirtualDisplay() { Stop(); }

  // Returns "" when a display is available (DISPLAY was set, or Xvfb started and DISPLAY now
  // names it), else why there is none.
  std::string Start() {
    const char* display = std::getenv("DISPLAY");
    if (display != nullptr && display[0] != '\0') return "";
    const std::string xvfb = render::FindOnPath("Xvfb");
    if (xvfb.empty()) return "Xvfb is not installed (Debian package xvfb) and DISPLAY is unset";
    int fds[2];
    if (pipe(fds) != 0) return "pipe failed";
    pid_ = fork();
    if (pid_ < 0) return "fork failed";
    if (pid_ == 0) {
      close(fds[0]);
      const std::string fd = std::to_string(fds[1]);
      execl(xvfb.c_str(), "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x1024x24",
            "-nolisten", "tcp", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fds[1]);
    // Xvfb writes the display number it chose once it accepts connections.
    std::string number;
    pollfd ready{fds[0], POLLIN, 0};
    while (poll(&ready, 1, 10000) > 0) {
      char c = 0;
      if (read(fds[0], &c, 1) != 1 || c == '\n') break;
      number += c;
    }
    close(fds[0]);
    if (number.empty()) {
      Stop();
      return "Xvfb did not start";
    }
    setenv("DISPLAY", (":" + number).c_str(), 1);
    return "";
  }

  void Stop() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
      pid_ = -1;
      unsetenv("DISPLAY");
    }
  }

 private:
  pid_t pid_ = -1;
};

}  // namespace lipwalk::testing
