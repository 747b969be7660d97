// The exit-code rule of `lipwalk --help` (src/common/error.h), subcommand by subcommand, on the
// real binary: 0 success, 2 bad input (a bad flag or value, a missing input file, an unknown or
// missing subcommand, an output folder that cannot be written), 3 the robot fell. lip, template
// and bench read no file and write none: they have no missing-file or output case. Exit 1 (no
// display, no ffmpeg, a broken installation) is in tests/render and install_test.cc.

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>

#include "../common/run_command.h"
#include "../common/virtual_display.h"

namespace lipwalk::app {
namespace {

namespace fs = std::filesystem;
using lipwalk::testing::CommandOutcome;
using lipwalk::testing::RunCommand;

constexpr int kOk = 0;
constexpr int kBadInput = 2;
constexpr int kFell = 3;

enum class Needs { kNothing, kDisplay, kPlotting };

struct ExitCase {
  const char* name;
  std::string args;  // lipwalk's arguments; {tmp} is a fresh folder holding only bad.yaml
  int exit_code;
  std::string mentions;  // in stderr (errors) or stdout (success); empty: not checked
  Needs needs = Needs::kNothing;
  std::string setup;  // lipwalk's arguments run first (must exit 0); empty: none
};

void PrintTo(const ExitCase& c, std::ostream* os) { *os << "lipwalk " << c.args; }

bool PlottingAvailable() {
  return RunCommand("/usr/bin/python3 -c 'import matplotlib, numpy'").exit_code == 0;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
    text.replace(at, from.size(), to);
    at += to.size();
  }
  return text;
}

class ExitCodeTest : public ::testing::TestWithParam<ExitCase> {
 protected:
  void SetUp() override {
    char path[] = "/tmp/lipwalk_exit_XXXXXX";
    ASSERT_NE(mkdtemp(path), nullptr);
    tmp_ = path;
    std::ofstream(tmp_ / "bad.yaml") << "sim: [duration_s\n";  // malformed YAML
  }
  void TearDown() override { fs::remove_all(tmp_); }

  fs::path tmp_;
};

TEST_P(ExitCodeTest, FollowsTheRule) {
  const ExitCase& c = GetParam();
  lipwalk::testing::VirtualDisplay display;  // stopped when the test ends
  if (c.needs == Needs::kDisplay) {
    const std::string problem = display.Start();
    if (!problem.empty()) GTEST_SKIP() << problem;
  }
  if (c.needs == Needs::kPlotting && !PlottingAvailable()) {
    GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib/numpy";
  }
  const std::string binary = std::string(LIPWALK_BINARY) + " ";
  if (!c.setup.empty()) {
    const CommandOutcome setup = RunCommand(binary + Replace(c.setup, "{tmp}", tmp_.string()));
    ASSERT_EQ(setup.exit_code, kOk) << setup.err;
  }
  const std::string args = Replace(c.args, "{tmp}", tmp_.string());
  const CommandOutcome run = RunCommand(binary + args);
  EXPECT_EQ(run.exit_code, c.exit_code) << "lipwalk " << args << "\nstderr: " << run.err;
  if (c.exit_code == kBadInput) {
    // One message naming the problem (and a --help hint for usage errors), nothing on stdout.
    EXPECT_EQ(run.err.rfind("lipwalk: error: ", 0), 0u) << run.err;
    EXPECT_LE(std::count(run.err.begin(), run.err.end(), '\n'), 2) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
  }
  if (!c.mentions.empty()) {
    const std::string& text = c.exit_code == kBadInput ? run.err : run.out;
    EXPECT_NE(text.find(Replace(c.mentions, "{tmp}", tmp_.string())), std::string::npos)
        << "lipwalk " << args << "\nlooked for: " << c.mentions << "\nin: " << text;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Top, ExitCodeTest,
    ::testing::Values(
        ExitCase{"Help", "--help", kOk, "Exit codes"},
        ExitCase{"SubcommandHelp", "walk --help", kOk, "--duration"},
        ExitCase{"Version", "--version", kOk, "lipwalk 0.1.0"},
        ExitCase{"NoSubcommand", "", kBadInput,
                 "missing subcommand; one of: lip, template, walk, bench, video, view, report, "
                 "experiment"},
        ExitCase{"UnknownSubcommand", "wlak --duration 1", kBadInput,
                 "unknown subcommand 'wlak'; one of: lip, template, walk,"},
        ExitCase{"UnknownTopFlag", "--bogus", kBadInput, "--bogus"}),
    [](const auto& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    Walk, ExitCodeTest,
    ::testing::Values(
        ExitCase{"Success", "walk --quiet --duration 1 --out {tmp}/out", kOk, "\"fell\": false"},
        ExitCase{"Fell", "walk --quiet --duration 3 --set world.friction=0.05 --out {tmp}/out",
                 kFell, "\"fell\": true"},
        ExitCase{"BadFlag", "walk --bogus", kBadInput,
                 "walk: The following argument was not "
                 "expected: --bogus"},
        ExitCase{"BadValue", "walk --duration abc", kBadInput, "--duration: 'abc' is not a number"},
        ExitCase{"BadOverride", "walk --set gait.step_time_s=9", kBadInput, "gait.step_time_s"},
        ExitCase{"MissingConfig", "walk --config {tmp}/missing.yaml", kBadInput,
                 "{tmp}/missing.yaml"},
        ExitCase{"MalformedConfig", "walk --config {tmp}/bad.yaml", kBadInput, "{tmp}/bad.yaml"},
        ExitCase{"ConfigIsAFolder", "walk --config {tmp}", kBadInput, "{tmp}"},
        ExitCase{"UnwritableOut", "walk --quiet --duration 1 --out /proc/self", kBadInput,
                 "--out '/proc/self': cannot write in the folder"},
        ExitCase{"UncreatableOut", "walk --quiet --duration 1 --out /proc/self/run", kBadInput,
                 "--out '/proc/self/run': cannot create the folder"}),
    [](const auto& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    Video, ExitCodeTest,
    ::testing::Values(
        ExitCase{"Success", "video --quiet --duration 0.5 --width 320 --height 180 --out {tmp}/v",
                 kOk, "walk.mp4", Needs::kDisplay},
        ExitCase{"Fell",
                 "video --quiet --duration 2 --set world.friction=0.05 --width 320 --height 180 "
                 "--out {tmp}/v",
                 kFell, "\"fell\": true", Needs::kDisplay},
        ExitCase{"BadFlag", "video --fps 0", kBadInput, "--fps"},
        ExitCase{"MissingConfig", "video --config {tmp}/missing.yaml", kBadInput,
                 "{tmp}/missing.yaml"},
        ExitCase{"MalformedConfig", "video --config {tmp}/bad.yaml", kBadInput, "{tmp}/bad.yaml"},
        // Before any window opens: no display needed to be told.
        ExitCase{"UnwritableOut", "video --quiet --duration 1 --out /proc/self", kBadInput,
                 "--out '/proc/self': cannot write in the folder"}),
    [](const auto& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    View, ExitCodeTest,
    ::testing::Values(
        ExitCase{"Success", "view --exit-after 0.5 --width 320 --height 240", kOk, "\"frames\"",
                 Needs::kDisplay},
        ExitCase{"BadFlag", "view --width 10", kBadInput, "--width"},
        ExitCase{"BadValue", "view --exit-after 0", kBadInput, "--exit-after: 0 is out of range"},
        ExitCase{"MissingConfig", "view --config {tmp}/missing.yaml", kBadInput,
                 "{tmp}/missing.yaml"},
        ExitCase{"MalformedConfig", "view --config {tmp}/bad.yaml", kBadInput, "{tmp}/bad.yaml"},
        ExitCase{"UnwritableScreenshot", "view --exit-after 1 --screenshot /proc/self/shot.png",
                 kBadInput, "--screenshot '/proc/self': cannot write in the folder"}),
    [](const auto& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    LipTemplateBench, ExitCodeTest,
    ::testing::Values(
        ExitCase{"LipSuccess", "lip", kOk, "deadbeat_K"},
        ExitCase{"LipBadFlag", "lip --z0 abc", kBadInput, "lip: Could not convert: --z0 = abc"},
        ExitCase{"LipBadValue", "lip --z0 -1", kBadInput, "--z0 -1 is out of range"},
        ExitCase{"TemplateSuccess", "template --steps 20", kOk, "final_error"},
        ExitCase{"TemplateBadValue", "template --adapt maybe", kBadInput, "--adapt maybe"},
        ExitCase{"BenchIkSuccess", "bench ik --repetitions 100", kOk, "ik_tick_median_us"},
        ExitCase{"BenchLoopSuccess", "bench loop --duration 1", kOk, "realtime_factor"},
        ExitCase{"BenchLoopDigitV3", "bench loop --duration 1 --robot digit_v3", kOk,
                 "\"robot\": \"digit_v3\""},
        ExitCase{"BenchLoopBadRobot", "bench loop --robot cassie", kBadInput, "--robot"},
        ExitCase{"BenchBadValue", "bench ik --repetitions 5", kBadInput, "--repetitions"},
        ExitCase{"BenchMissingSubcommand", "bench", kBadInput,
                 "bench: missing subcommand; one of: ik, loop"},
        ExitCase{"BenchUnknownSubcommand", "bench lop", kBadInput,
                 "bench: unknown subcommand 'lop'; one of: ik, loop"}),
    [](const auto& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    Report, ExitCodeTest,
    ::testing::Values(ExitCase{"Success", "report {tmp}/run", kOk, "", Needs::kPlotting,
                               "walk --quiet --duration 2 --out {tmp}/run"},
                      ExitCase{"BadFlag", "report {tmp} --portrait-last -1", kBadInput,
                               "--portrait-last: -1 is out of range: must be >= 0"},
                      ExitCase{"MissingDirArgument", "report", kBadInput,
                               "report: DIR is required"},
                      ExitCase{"MissingFolder", "report {tmp}/missing", kBadInput, "{tmp}/missing"},
                      ExitCase{"MissingLog", "report {tmp}", kBadInput, "has no log.csv"}),
    [](const auto& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    Experiment, ExitCodeTest,
    ::testing::Values(
        ExitCase{"Success",
                 "experiment paper-velocity --quiet --set sim.duration_s=3 --out {tmp}/e", kOk, "",
                 Needs::kPlotting},
        ExitCase{"Fell",
                 "experiment paper-velocity --quiet --set sim.duration_s=3 "
                 "--set world.friction=0.05 --out {tmp}/e",
                 kFell, "", Needs::kPlotting},
        ExitCase{"BadFlag", "experiment paper-velocity --threads 3", kBadInput, "--threads"},
        ExitCase{"BadOverride", "experiment paper-velocity --quiet --set nope=1 --out {tmp}/e",
                 kBadInput, "nope"},
        ExitCase{"MissingName", "experiment", kBadInput, "experiment: NAME is required"},
        ExitCase{"UnknownName", "experiment nope", kBadInput, "'nope'"},
        ExitCase{"UnwritableOut", "experiment paper-velocity --quiet --out /proc/self", kBadInput,
                 "--out '/proc/self': cannot write in the folder"},
        ExitCase{"TrialsForAnotherExperiment",
                 "experiment paper-velocity --trials 2 --quiet --out {tmp}/e", kBadInput,
                 "--trials is only for 'envelope' and 'terrain'"},
        ExitCase{"SweepUnwritableOut", "experiment envelope --quick --quiet --out /proc/self",
                 kBadInput, "--out '/proc/self': cannot write in the folder"}),
    [](const auto& info) { return std::string(info.param.name); });

// `report` writes into its DIR: a DIR holding a log.csv but closed to writing is bad input too.
// As root, permission bits do not close a folder; an immutable one (chattr +i) does.
TEST(ReportExitCode, UnwritableFolderIsBadInput) {
  char path[] = "/tmp/lipwalk_exit_report_XXXXXX";
  ASSERT_NE(mkdtemp(path), nullptr);
  const fs::path dir = path;
  std::ofstream(dir / "log.csv") << "t\n0\n";
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  const bool closed = ::access(dir.c_str(), W_OK) != 0 ||
                      RunCommand("chattr +i " + dir.string() + " 2>/dev/null").exit_code == 0;
  if (!closed) {
    fs::permissions(dir, fs::perms::owner_all);
    fs::remove_all(dir);
    GTEST_SKIP() << "cannot make a folder unwritable here (root without chattr)";
  }
  const CommandOutcome run = RunCommand(std::string(LIPWALK_BINARY) + " report " + dir.string());
  RunCommand("chattr -i " + dir.string() + " 2>/dev/null");
  fs::permissions(dir, fs::perms::owner_all);
  EXPECT_EQ(run.exit_code, kBadInput) << run.err;
  EXPECT_NE(run.err.find("report: DIR '" + dir.string() + "': cannot write in the folder"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(dir / "report.md"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lipwalk::app
