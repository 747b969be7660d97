// `lipwalk walk` as the real binary: bad input of every kind gets one clear message naming the
// problem and exit code 2, and leaves no output that looks complete.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "../common/run_command.h"

namespace lipwalk::app {
namespace {

namespace fs = std::filesystem;
using lipwalk::testing::RunLipwalk;

fs::path TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("lipwalk_cli_walk_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path WriteFile(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

struct BadInput {
  const char* name;
  std::string yaml;      // the configuration file's text (empty: use `args` only)
  std::string args;      // extra flags
  std::string expected;  // in the message
  int exit_code;
};

class WalkBadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(WalkBadInputTest, ClearMessageNonZeroExitNoCompleteOutput) {
  const BadInput& input = GetParam();
  const fs::path dir = TempDir(input.name);
  std::string args = "walk --quiet --out " + (dir / "out").string() + " " + input.args;
  if (!input.yaml.empty()) args += " --config " + WriteFile(dir, "bad.yaml", input.yaml).string();
  const auto run = RunLipwalk(args);
  EXPECT_EQ(run.exit_code, input.exit_code) << run.err;
  EXPECT_NE(run.err.find(input.expected), std::string::npos) << run.err;
  // One message, not a stack of them.
  EXPECT_LE(std::count(run.err.begin(), run.err.end(), '\n'), 2) << run.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "log.csv"));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, WalkBadInputTest,
    ::testing::Values(
        BadInput{"MalformedYaml", "sim: {duration_s: 3\n", "", "bad.yaml", 2},
        BadInput{"UnknownKey", "gait:\n  step_tme_s: 0.3\n", "", "gait.step_tme_s: unknown key", 2},
        BadInput{"WrongType", "sim:\n  duration_s: abc\n", "", "sim.duration_s", 2},
        BadInput{"OutOfRange", "gait:\n  step_time_s: 0.9\n", "", "out of range", 2},
        BadInput{"YawRateOutOfRange", "command:\n  - {t_s: 0, yaw_rate_radps: 3}\n", "",
                 "command[0].yaw_rate_radps: 3 is out of range [-1, 1]", 2},
        BadInput{"MissingModel", "", "--set sim.model=/nonexistent/scene.xml --duration 1",
                 "/nonexistent/scene.xml", 2},
        BadInput{"BrokenModel", "", "--set sim.model=/etc/hostname --duration 1",
                 "could not be loaded", 2},
        BadInput{"UnknownOverride", "", "--set gait.nope=1", "gait.nope", 2},
        BadInput{"NegativeDuration", "", "--duration -3",
                 "--duration: -3 is out of range: must be > 0", 2},
        BadInput{"UnknownFlag", "", "--bogus", "--bogus", 2}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

TEST(WalkCommandTest, MissingConfigFileIsNamed) {
  const auto run = RunLipwalk("walk --quiet --config /nonexistent/walk.yaml");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("/nonexistent/walk.yaml"), std::string::npos) << run.err;
}

TEST(WalkCommandTest, WritesTheThreeOutputsAndTheSummaryOnStdout) {
  const fs::path dir = TempDir("ok");
  const auto run = RunLipwalk("walk --quiet --duration 2 --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("\"fell\": false"), std::string::npos) << run.out;
  for (const char* name : {"log.csv", "summary.json", "config.yaml"}) {
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  }
  // The effective configuration loads back as a configuration.
  const auto again =
      RunLipwalk("walk --quiet --duration 1 --config " + (dir / "config.yaml").string() +
                 " --out " + (dir / "again").string());
  EXPECT_EQ(again.exit_code, 0) << again.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lipwalk::app
