#pragma once
// Frames out through ffmpeg (Debian package ffmpeg), run as a child process reading raw RGB from
// a pipe: an H.264 MP4 for videos, a PNG for screenshots. MuJoCo's pixels come bottom row
// first, so ffmpeg flips them (vflip). Outputs are written under a temporary name and renamed
// when complete, so an interrupted run never leaves a file that looks finished.

#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

namespace lipwalk::render {

// The path of `program` found on PATH, or "" if there is none.
std::string FindOnPath(const std::string& program);

// `text` quoted for /bin/sh.
std::string ShellQuote(const std::string& text);

class Mp4Writer {
 public:
  // Starts ffmpeg writing `path` (through `path`.partial). Throws lipwalk::RunError if ffmpeg is
  // not installed or cannot start.
  Mp4Writer(const std::string& path, int width, int height, int fps);
  // Without Finish(): stops ffmpeg and removes the partial file.
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  // One frame: width*height*3 bytes, RGB, bottom row first.
  void Write(const std::vector<unsigned char>& rgb);
  // Waits for ffmpeg, checks it succeeded, renames the file to its final name.
  void Finish();
  int frames() const { return frames_; }

 private:
  std::string Close();  // "" or what went wrong
  std::string path_;
  std::string partial_;
  std::size_t frame_bytes_;
  FILE* pipe_ = nullptr;
  int frames_ = 0;
  struct sigaction previous_sigpipe_ {};
};

// Writes one RGB image (bottom row first) as a PNG at `path`. Throws lipwalk::RunError.
void WritePng(const std::string& path, int width, int height,
              const std::vector<unsigned char>& rgb);

}  // namespace lipwalk::render
