// `lipwalk hardware` on the real binary. In a stand-in build (no -DLIPWALK_LLAPI_DIR) it talks
// to the simulated Digit v3; a build against Agility's library would need a robot, so these skip.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "../common/run_command.h"
#include "common/data_dir.h"

namespace lipwalk::app {
namespace {

using lipwalk::testing::RunLipwalk;

std::string ShippedConfig() { return (DataDir() / "configs" / "hardware-digit-v3.yaml").string(); }

int CountLinesStartingWith(const std::string& text, const std::string& prefix) {
  int count = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (text.compare(start, prefix.size(), prefix) == 0) ++count;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return count;
}

TEST(CliHardwareTest, DryRunPrintsObservationsAtTenHertzAndCommandsNothing) {
#ifndef LIPWALK_LLAPI_STANDIN
  GTEST_SKIP() << "built against Agility's library: needs a robot";
#endif
  const auto outcome =
      RunLipwalk("hardware --config " + ShippedConfig() + " --dry-run --duration 0.5");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_EQ(CountLinesStartingWith(outcome.out, "t "), 5) << outcome.out;  // 0.5 s at 10 Hz
  EXPECT_NE(outcome.out.find("\"dry_run\": true"), std::string::npos);
  EXPECT_NE(outcome.out.find("\"damping_ticks\": 0"), std::string::npos) << outcome.out;
  EXPECT_NE(outcome.err.find("stand-in"), std::string::npos);  // says it is not a robot
}

TEST(CliHardwareTest, HelpSaysWhatThisBuildTalksTo) {
  const auto outcome = RunLipwalk("hardware --help");
  ASSERT_EQ(outcome.exit_code, 0);
#ifdef LIPWALK_LLAPI_STANDIN
  EXPECT_NE(outcome.out.find("simulated Digit v3, not a robot"), std::string::npos);
#endif
  EXPECT_NE(outcome.out.find("--dry-run"), std::string::npos);
}

TEST(CliHardwareTest, AConfigurationOnTheSimulatorsTruthIsBadInputNamingTheFile) {
  const std::string path = ::testing::TempDir() + "/lipwalk_hardware_truth.yaml";
  std::ofstream(path) << "# truth\nrobot: digit_v3\nestimator: truth\n";
  const auto outcome = RunLipwalk("hardware --config " + path + " --duration 0.1");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_NE(outcome.err.find(path), std::string::npos) << outcome.err;
  EXPECT_NE(outcome.err.find("estimator: truth"), std::string::npos) << outcome.err;
}

}  // namespace
}  // namespace lipwalk::app
