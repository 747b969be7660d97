// `cmake --install` of this build into a fresh prefix, then the installed binary run from a
// folder outside the source and build trees with LIPWALK_DATA_DIR unset: it walks, reports and
// runs an experiment from P/share/lipwalk. That it reads the installed data and not the source
// tree compiled into it (src/common/data_dir.cc) is shown by breaking the installed copy: each
// command then fails naming the installed file, where the source tree would have worked.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../common/run_command.h"
#include "common/data_dir.h"

namespace lipwalk::app {
namespace {

namespace fs = std::filesystem;
using lipwalk::testing::CommandOutcome;
using lipwalk::testing::RunCommand;

fs::path MakeTempDir(const std::string& stem) {
  std::string path = "/tmp/lipwalk_" + stem + "_XXXXXX";
  if (mkdtemp(path.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return fs::canonical(path);
}

bool PlottingAvailable() {
  return RunCommand("/usr/bin/python3 -c 'import matplotlib, numpy'").exit_code == 0;
}

bool IsInside(const fs::path& path, const fs::path& folder) {
  const fs::path relative =
      fs::weakly_canonical(path).lexically_relative(fs::weakly_canonical(folder));
  return !relative.empty() && *relative.begin() != "..";
}

class InstallTest : public ::testing::Test {
 protected:
  void SetUp() override {
    prefix_ = MakeTempDir("install");
    elsewhere_ = MakeTempDir("elsewhere");
    const CommandOutcome install =
        RunCommand(std::string("'") + LIPWALK_CMAKE_COMMAND + "' --install '" + LIPWALK_BUILD_DIR +
                   "' --prefix '" + prefix_.string() + "'");
    ASSERT_EQ(install.exit_code, 0) << install.out << install.err;
  }
  void TearDown() override {
    fs::remove_all(prefix_);
    fs::remove_all(elsewhere_);
  }

  // The installed binary, started in `elsewhere_`, with no data folder given.
  CommandOutcome Installed(const std::string& args) const {
    return RunCommand("cd '" + elsewhere_.string() + "' && env -u LIPWALK_DATA_DIR '" +
                      (prefix_ / "bin" / "lipwalk").string() + "' " + args);
  }

  fs::path share() const { return prefix_ / "share" / "lipwalk"; }

  fs::path prefix_;
  fs::path elsewhere_;
};

TEST_F(InstallTest, LaysOutTheBinaryAndEveryDataFile) {
  EXPECT_TRUE(fs::is_regular_file(prefix_ / "bin" / "lipwalk"));
  // Every file of the source tree's models/, configs/ (with experiments/) and scripts/, same
  // bytes. The test binary's DataDir() is the source tree (LIPWALK_DATA_DIR unset under ctest).
  const fs::path source = DataDir();
  int files = 0;
  for (const char* folder : {"models", "configs", "scripts"}) {
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(source / folder)) {
      if (!entry.is_regular_file() ||
          entry.path().string().find("__pycache__") != std::string::npos) {
        continue;
      }
      const fs::path relative = entry.path().lexically_relative(source);
      const fs::path installed = share() / relative;
      ASSERT_TRUE(fs::is_regular_file(installed)) << relative;
      std::ifstream a(entry.path(), std::ios::binary);
      std::ifstream b(installed, std::ios::binary);
      EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}),
                std::string(std::istreambuf_iterator<char>(b), {}))
          << relative;
      ++files;
    }
  }
  EXPECT_GT(files, 10);
  EXPECT_TRUE(fs::is_regular_file(share() / "configs" / "experiments" / "paper-velocity.yaml"));
  // Only the binary, the data and (when built) the Python package: no static libraries,
  // headers or test programs.
  if (fs::exists(prefix_ / "lib")) {
    const fs::path package = prefix_ / "lib" / "python3" / "dist-packages" / "lipwalk";
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(prefix_ / "lib")) {
      if (entry.is_regular_file()) EXPECT_TRUE(IsInside(entry.path(), package)) << entry.path();
    }
  }
  EXPECT_FALSE(fs::exists(prefix_ / "include"));
  int installed_programs = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(prefix_ / "bin")) {
    (void)entry;
    ++installed_programs;
  }
  EXPECT_EQ(installed_programs, 1);
}

TEST_F(InstallTest, InstalledBinaryWalksReportsAndRunsExperimentsFromItsOwnData) {
  ASSERT_FALSE(IsInside(elsewhere_, DataDir()));
  ASSERT_FALSE(IsInside(elsewhere_, LIPWALK_BUILD_DIR));
  const fs::path run = prefix_ / "run";
  const CommandOutcome walk = Installed("walk --quiet --duration 3 --out '" + run.string() + "'");
  ASSERT_EQ(walk.exit_code, 0) << walk.err;
  for (const char* name : {"log.csv", "summary.json", "config.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(run / name)) << name;
  }
  if (PlottingAvailable()) {
    const CommandOutcome report = Installed("report '" + run.string() + "'");
    ASSERT_EQ(report.exit_code, 0) << report.err;
    EXPECT_TRUE(fs::is_regular_file(run / "report.md"));
    for (const char* png : {"velocity.png", "phase_portraits.png", "lateral_lip.png",
                            "footsteps.png", "torques.png"}) {
      EXPECT_TRUE(fs::is_regular_file(run / "plots" / png)) << png;
    }
    const fs::path experiment = prefix_ / "experiment";
    const CommandOutcome paper = Installed(
        "experiment paper-velocity --quiet --set "
        "sim.duration_s=2 --out '" +
        experiment.string() + "'");
    ASSERT_EQ(paper.exit_code, 0) << paper.err;
    EXPECT_TRUE(fs::is_regular_file(experiment / "results.json"));
    EXPECT_TRUE(fs::is_regular_file(experiment / "report.md"));
  } else {
    std::cerr << "/usr/bin/python3 lacks matplotlib/numpy: report and experiment not run\n";
  }
  // Nothing was written where the binary ran (the outputs went to --out).
  EXPECT_TRUE(fs::is_empty(elsewhere_));
}

TEST_F(InstallTest, InstalledBinaryReadsTheInstalledDataNotTheSourceTree) {
  // A broken installed scene: the walk fails naming it (the source tree's scene would walk).
  const fs::path scene = share() / "models" / "scene.xml";
  std::ofstream(scene, std::ios::trunc) << "not an MJCF model\n";
  const CommandOutcome walk =
      Installed("walk --quiet --duration 1 --out '" + (prefix_ / "run").string() + "'");
  EXPECT_NE(walk.exit_code, 0);
  EXPECT_NE(walk.err.find(scene.string()), std::string::npos) << walk.err;

  // The installed report script removed: `report` says which file is missing; exit 1, a broken
  // installation is not the user's input.
  const fs::path run = prefix_ / "run-for-report";
  fs::create_directories(run);
  std::ofstream(run / "log.csv") << "t\n0\n";
  const fs::path script = share() / "scripts" / "report.py";
  fs::remove(script);
  const CommandOutcome report = Installed("report '" + run.string() + "'");
  EXPECT_EQ(report.exit_code, 1) << report.err;
  EXPECT_NE(report.err.find(script.string()), std::string::npos) << report.err;

  // The installed experiment configuration removed: the experiment names it.
  const fs::path config = share() / "configs" / "experiments" / "paper-velocity.yaml";
  fs::remove(config);
  const CommandOutcome experiment = Installed("experiment paper-velocity --quiet --out '" +
                                              (prefix_ / "experiment").string() + "'");
  EXPECT_EQ(experiment.exit_code, 1) << experiment.err;
  EXPECT_NE(experiment.err.find(config.string()), std::string::npos) << experiment.err;

  // LIPWALK_DATA_DIR still wins over the installed folder (here: the intact source tree).
  const CommandOutcome overridden =
      RunCommand("cd '" + elsewhere_.string() + "' && LIPWALK_DATA_DIR='" + DataDir().string() +
                 "' '" + (prefix_ / "bin" / "lipwalk").string() +
                 "' walk --quiet --duration 1 --out '" + (prefix_ / "run-data-dir").string() + "'");
  EXPECT_EQ(overridden.exit_code, 0) << overridden.err;
}

}  // namespace
}  // namespace lipwalk::app
