// `lipwalk report` and `lipwalk experiment` as the real binary: clear messages and non-zero exits
// for a missing folder or an unknown experiment, and the plots + report.md of a short real walk
// (skipped, with a message, when /usr/bin/python3 has no matplotlib).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include "../common/run_command.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace lipwalk::app {
namespace {

namespace fs = std::filesystem;

using Outcome = lipwalk::testing::CommandOutcome;
using lipwalk::testing::RunLipwalk;

fs::path TempDir(const std::string& stem) {
  char path[256];
  std::snprintf(path, sizeof(path), "/tmp/lipwalk_%s_XXXXXX", stem.c_str());
  if (mkdtemp(path) == nullptr) throw std::runtime_error("mkdtemp failed");
  return path;
}

bool PlottingAvailable() {
  return lipwalk::testing::RunCommand("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null")
             .exit_code == 0;
}

TEST(ReportCommand, MissingFolderFailsWithAClearMessage) {
  const Outcome run = RunLipwalk("report /nonexistent/lipwalk_run");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("/nonexistent/lipwalk_run"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("not a folder"), std::string::npos) << run.err;
}

TEST(ReportCommand, FolderWithoutLogFailsWithAClearMessage) {
  const fs::path dir = TempDir("report_empty");
  const Outcome run = RunLipwalk("report " + dir.string());
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("log.csv"), std::string::npos) << run.err;
  fs::remove_all(dir);
}

TEST(ReportCommand, LogLackingColumnsFailsNamingThem) {
  if (!PlottingAvailable()) GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib/numpy";
  const fs::path dir = TempDir("report_bad");
  std::ofstream(dir / "log.csv") << "t,base_x\n0.0,0.0\n";
  const Outcome run = RunLipwalk("report " + dir.string());
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("lacks the column(s)"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("lateral_error"), std::string::npos) << run.err;
  fs::remove_all(dir);
}

TEST(ReportCommand, ShortRealRunGetsItsPlotsAndReport) {
  if (!PlottingAvailable()) {
    GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib/numpy (Debian: python3-matplotlib "
                    "python3-numpy, see scripts/install-deps.sh)";
  }
  const fs::path dir = TempDir("report_run");
  const Outcome walk = RunLipwalk("walk --duration 4 --out " + dir.string() + " --quiet");
  ASSERT_TRUE(walk.exit_code == 0 || walk.exit_code == 3) << walk.err;  // a fall still logs
  const Outcome report = RunLipwalk("report " + dir.string());
  ASSERT_EQ(report.exit_code, 0) << report.err << report.out;
  for (const char* png :
       {"velocity.png", "phase_portraits.png", "lateral_lip.png", "footsteps.png", "torques.png"}) {
    const fs::path path = dir / "plots" / png;
    ASSERT_TRUE(fs::is_regular_file(path)) << path;
    std::ifstream file(path, std::ios::binary);
    char magic[8] = {};
    file.read(magic, sizeof(magic));
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << path;
    EXPECT_GT(fs::file_size(path), 10000u) << path;
  }
  std::ifstream markdown(dir / "report.md");
  std::stringstream text;
  text << markdown.rdbuf();
  for (const char* png :
       {"velocity.png", "phase_portraits.png", "lateral_lip.png", "footsteps.png", "torques.png"}) {
    EXPECT_NE(text.str().find(std::string("](plots/") + png + ")"), std::string::npos) << png;
  }
  EXPECT_NE(text.str().find("| steps |"), std::string::npos) << "the summary.json table";
  fs::remove_all(dir);
}

TEST(ExperimentCommand, UnknownNameFailsListingTheNames) {
  const Outcome run = RunLipwalk("experiment nope");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("'nope'"), std::string::npos) << run.err;
  for (const char* name :
       {"paper-velocity", "paper-lateral", "paper-periodicity", "paper-adaptation"}) {
    EXPECT_NE(run.err.find(name), std::string::npos) << name << "\n" << run.err;
  }
}

// The envelope sweep in its quick form: one command per direction, the results of every
// direction in results.json, and the same numbers whether the walks ran on one thread or two.
TEST(ExperimentCommand, EnvelopeQuickWritesEveryDirectionIndependentlyOfThreads) {
  const fs::path one = TempDir("envelope_1");
  const fs::path two = TempDir("envelope_2");
  const Outcome a =
      RunLipwalk("experiment envelope --quick --threads 1 --quiet --out " + one.string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const Outcome b =
      RunLipwalk("experiment envelope --quick --threads 2 --quiet --out " + two.string());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  auto load = [](const fs::path& path) {
    std::ifstream file(path);
    return nlohmann::json::parse(file);
  };
  const nlohmann::json results = load(one / "results.json");
  ASSERT_TRUE(results.contains("directions"));
  for (const char* direction : {"forward", "backward", "left", "right", "turn-left", "turn-right",
                                "turn-left-walking", "turn-right-walking"}) {
    ASSERT_TRUE(results["directions"].contains(direction)) << direction;
    const nlohmann::json& d = results["directions"][direction];
    ASSERT_EQ(d["levels"].size(), 1u) << direction;
    // The first level of every direction is an easy walk: it must not fall.
    EXPECT_FALSE(d["largest_walked"].is_null()) << direction;
  }
  EXPECT_EQ(load(one / "experiment.json")["runs"].size(), 8u);
  nlohmann::json runs_one = load(one / "experiment.json")["runs"];
  nlohmann::json runs_two = load(two / "experiment.json")["runs"];
  for (nlohmann::json* runs : {&runs_one, &runs_two}) {
    for (nlohmann::json& run : *runs) run["safety"].erase("max_tick_ms");  // wall clock
    for (nlohmann::json& run : *runs) run["safety"].erase("tick_overruns");
  }
  EXPECT_EQ(runs_one, runs_two);
  EXPECT_TRUE(fs::is_regular_file(one / "report.md"));
  fs::remove_all(one);
  fs::remove_all(two);
}

}  // namespace
}  // namespace lipwalk::app
