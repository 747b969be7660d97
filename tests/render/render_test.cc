// `lipwalk video` and `lipwalk view` as the real binary, under a virtual X display: the video has
// one frame per 1/fps of simulated time (checked with ffprobe), the viewer's screenshot shows the
// robot, and the errors a user can hit (no display, a size beyond the offscreen buffer) say what
// to do.
//
// With DISPLAY unset the suite starts its own Xvfb (on a free display number, -displayfd) and
// stops it at the end; without Xvfb or ffmpeg installed the tests that need them are skipped.

#include <gtest/gtest.h>
#include <unistd.h>
#include "../common/run_command.h"
#include "../common/virtual_display.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "render/ffmpeg_output.h"

namespace lipwalk::render {
namespace {

namespace fs = std::filesystem;

using Outcome = lipwalk::testing::CommandOutcome;
inline Outcome Shell(const std::string& command) { return lipwalk::testing::RunCommand(command); }
inline Outcome Lipwalk(const std::string& args) { return lipwalk::testing::RunLipwalk(args); }

class TempDir {
 public:
  TempDir() {
    char path[] = "/tmp/lipwalk_render_XXXXXX";
    if (mkdtemp(path) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = path;
  }
  ~TempDir() {
    std::error_code error;
    fs::remove_all(path_, error);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

using lipwalk::testing::VirtualDisplay;

class RenderCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { display_problem_ = new std::string(display_.Start()); }
  static void TearDownTestSuite() {
    display_.Stop();
    delete display_problem_;
    display_problem_ = nullptr;
  }
  void SetUp() override {
    if (!display_problem_->empty()) GTEST_SKIP() << *display_problem_;
    if (FindOnPath("ffmpeg").empty() || FindOnPath("ffprobe").empty()) {
      GTEST_SKIP() << "ffmpeg/ffprobe are not installed (Debian package ffmpeg)";
    }
  }

  static VirtualDisplay display_;
  static std::string* display_problem_;
};

VirtualDisplay RenderCli::display_;
std::string* RenderCli::display_problem_ = nullptr;

TEST_F(RenderCli, VideoHasOneFramePerPeriodOfSimulatedTime) {
  TempDir dir;
  // 640x360 keeps the software renderer quick; the frame count does not depend on the size.
  const Outcome run =
      Lipwalk("video --duration 2 --fps 30 --width 640 --height 360 --quiet --out " +
              ShellQuote(dir.path().string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const fs::path video = dir.path() / "walk.mp4";
  ASSERT_TRUE(fs::exists(video));
  EXPECT_FALSE(fs::exists(dir.path() / "walk.mp4.partial"));
  EXPECT_TRUE(fs::exists(dir.path() / "log.csv"));  // the same outputs as `lipwalk walk`
  EXPECT_TRUE(fs::exists(dir.path() / "summary.json"));
  const nlohmann::json out = nlohmann::json::parse(run.out);
  EXPECT_EQ(out["video"]["frames"], 60);
  EXPECT_FALSE(out["fell"].get<bool>());

  // Frames at t = k / fps, k = 0 .. 59: exactly duration * fps of them, as ffmpeg decodes them.
  const Outcome probe = Shell(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height,r_frame_rate -of csv=p=0 " +
      ShellQuote(video.string()));
  ASSERT_EQ(probe.exit_code, 0) << probe.err;
  EXPECT_EQ(probe.out, "640,360,30/1,60\n");
}

TEST_F(RenderCli, ViewerScreenshotShowsTheRobot) {
  TempDir dir;
  const fs::path shot = dir.path() / "view.png";
  const Outcome run = Lipwalk("view --exit-after 1 --screenshot " + ShellQuote(shot.string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_TRUE(fs::exists(shot));
  EXPECT_FALSE(fs::exists(shot.string() + ".partial"));
  const nlohmann::json out = nlohmann::json::parse(run.out);
  EXPECT_NEAR(out["time_s"].get<double>(), 1.0, 1e-6);
  EXPECT_FALSE(out["fell"].get<bool>());

  const Outcome size = Shell("ffprobe -v error -show_entries stream=width,height -of csv=p=0 " +
                             ShellQuote(shot.string()));
  ASSERT_EQ(size.exit_code, 0) << size.err;
  int width = 0;
  int height = 0;
  ASSERT_EQ(std::sscanf(size.out.c_str(), "%d,%d", &width, &height), 2) << size.out;
  EXPECT_EQ(width, 1280);
  EXPECT_EQ(height, 720);
  const Outcome decoded =
      Shell("ffmpeg -v error -i " + ShellQuote(shot.string()) + " -f rawvideo -pix_fmt rgb24 -");
  ASSERT_EQ(decoded.exit_code, 0) << decoded.err;
  ASSERT_EQ(decoded.out.size(), static_cast<std::size_t>(3) * width * height);

  // Not uniform: the most common color (the floor or the sky) is far from all of the image.
  std::map<int, int> histogram;
  // The robot: its feet are the only saturated colors in the scene (orange and blue; the floor,
  // the sky and the overlays are grays), and the tracking camera keeps it in the middle.
  int saturated = 0;
  long saturated_x_sum = 0;
  const auto* pixels = reinterpret_cast<const unsigned char*>(decoded.out.data());
  for (int i = 0; i < width * height; ++i) {
    const int r = pixels[3 * i];
    const int g = pixels[3 * i + 1];
    const int b = pixels[3 * i + 2];
    ++histogram[(r << 16) | (g << 8) | b];
    if (std::max({r, g, b}) - std::min({r, g, b}) > 60) {
      ++saturated;
      saturated_x_sum += i % width;
    }
  }
  int most_common = 0;
  for (const auto& entry : histogram) most_common = std::max(most_common, entry.second);
  EXPECT_LT(most_common, width * height / 2);
  EXPECT_GT(histogram.size(), 100u);
  ASSERT_GT(saturated, 300) << "the robot's feet are not in the screenshot";
  const double mean_x = static_cast<double>(saturated_x_sum) / saturated;
  EXPECT_GT(mean_x, width / 3.0);
  EXPECT_LT(mean_x, 2.0 * width / 3.0);
}

TEST(RenderCliErrors, VideoBeyondTheOffscreenBufferIsRejected) {
  TempDir dir;
  const Outcome run = Lipwalk("video --duration 0.1 --width 1920 --height 1080 --out " +
                              ShellQuote(dir.path().string()));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("1280x720"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("offwidth"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir.path() / "walk.mp4"));
}

TEST(RenderCliErrors, VideoSaysHowToRunUnderXvfb) {
  TempDir dir;
  const Outcome run = Shell("DISPLAY= " + std::string(LIPWALK_BINARY) +
                            " video --duration 0.1 --out " + ShellQuote(dir.path().string()));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("DISPLAY is not set"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("xvfb-run -a -s \"-screen 0 1280x1024x24\""), std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(dir.path() / "walk.mp4"));
}

TEST(RenderCliErrors, ViewerSaysHowToRunUnderXvfb) {
  const Outcome run = Shell("DISPLAY= " + std::string(LIPWALK_BINARY) + " view --exit-after 1");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("xvfb-run"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace lipwalk::render
