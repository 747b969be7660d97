#include "render/ffmpeg_output.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "common/error.h"

namespace lipwalk::render {
namespace {

std::string RequireFfmpeg() {
  std::string ffmpeg = FindOnPath("ffmpeg");
  if (ffmpeg.empty()) {
    throw RunError(
        "ffmpeg is not installed (not found on PATH): it encodes the frames; install "
        "the Debian package ffmpeg (scripts/install-deps.sh does)");
  }
  return ffmpeg;
}

std::string RawInput(int width, int height, int fps) {
  std::ostringstream args;
  args << " -hide_banner -loglevel error -y -f rawvideo -pixel_format rgb24 -video_size " << width
       << "x" << height << " -framerate " << fps << " -i - -vf vflip";
  return args.str();
}

// pclose's status as a message, "" on success.
std::string ExitProblem(int status) {
  if (status == -1) return "could not wait for ffmpeg";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFEXITED(status)) return "ffmpeg exited with code " + std::to_string(WEXITSTATUS(status));
  return "ffmpeg was stopped by a signal";
}

// Ignores SIGPIPE while a pipe to ffmpeg is open: if ffmpeg dies, writes fail with EPIPE and
// are reported, instead of the signal killing lipwalk.
void IgnoreSigpipe(struct sigaction* previous) {
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, previous);
}

}  // namespace

std::string FindOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

std::string ShellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

Mp4Writer::Mp4Writer(const std::string& path, int width, int height, int fps)
    : path_(path),
      partial_(path + ".partial"),
      frame_bytes_(static_cast<std::size_t>(3) * width * height) {
  const std::string ffmpeg = RequireFfmpeg();
  std::error_code error;
  std::filesystem::remove(path_, error);  // never leave an old video beside a new run
  const std::string command = ShellQuote(ffmpeg) + RawInput(width, height, fps) +
                              " -c:v libx264 -pix_fmt yuv420p -f mp4 " + ShellQuote(partial_);
  IgnoreSigpipe(&previous_sigpipe_);
  pipe_ = popen(command.c_str(), "w");
  if (pipe_ == nullptr) {
    sigaction(SIGPIPE, &previous_sigpipe_, nullptr);
    throw RunError("cannot start ffmpeg: " + command);
  }
}

Mp4Writer::~Mp4Writer() {
  if (pipe_ != nullptr) {
    Close();  // an unfinished video: whatever ffmpeg says, it is removed
    std::error_code error;
    std::filesystem::remove(partial_, error);
  }
}

std::string Mp4Writer::Close() {
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  sigaction(SIGPIPE, &previous_sigpipe_, nullptr);
  return ExitProblem(status);
}

void Mp4Writer::Write(const std::vector<unsigned char>& rgb) {
  if (pipe_ == nullptr) throw RunError("video '" + path_ + "' is already finished");
  if (rgb.size() != frame_bytes_) throw RunError("video frame of the wrong size");
  if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size()) {
    throw RunError("ffmpeg stopped accepting frames for '" + path_ + "' (see its messages above)");
  }
  ++frames_;
}

void Mp4Writer::Finish() {
  if (pipe_ == nullptr) return;
  const std::string problem = Close();
  std::error_code error;
  if (!problem.empty()) {
    std::filesystem::remove(partial_, error);
    throw RunError(problem + " while writing '" + path_ + "'");
  }
  std::filesystem::rename(partial_, path_, error);
  if (error)
    throw RunError("cannot rename '" + partial_ + "' to '" + path_ + "': " + error.message());
}

void WritePng(const std::string& path, int width, int height,
              const std::vector<unsigned char>& rgb) {
  const std::string ffmpeg = RequireFfmpeg();
  const std::string partial = path + ".partial";
  const std::string command = ShellQuote(ffmpeg) + RawInput(width, height, 1) +
                              " -frames:v 1 -c:v png -f image2 -update 1 " + ShellQuote(partial);
  struct sigaction previous {};
  IgnoreSigpipe(&previous);
  FILE* pipe = popen(command.c_str(), "w");
  if (pipe == nullptr) {
    sigaction(SIGPIPE, &previous, nullptr);
    throw RunError("cannot start ffmpeg: " + command);
  }
  const bool written = std::fwrite(rgb.data(), 1, rgb.size(), pipe) == rgb.size();
  const std::string problem = ExitProblem(pclose(pipe));
  sigaction(SIGPIPE, &previous, nullptr);
  std::error_code error;
  if (!written || !problem.empty()) {
    std::filesystem::remove(partial, error);
    throw RunError("cannot write the screenshot '" + path + "': " +
                   (problem.empty() ? std::string("ffmpeg did not take the image") : problem));
  }
  std::filesystem::rename(partial, path, error);
  if (error)
    throw RunError("cannot rename '" + partial + "' to '" + path + "': " + error.message());
}

}  // namespace lipwalk::render
