// The config.yaml written with a run is the whole effective configuration: running `lipwalk walk
// --config` on it walks the same run, log bit for bit. Overrides of keys that only reach the
// controller (not the demo file's schedule) make sure every section is carried.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../common/run_command.h"

namespace lipwalk::app {
namespace {

namespace fs = std::filesystem;
using lipwalk::testing::RunLipwalk;

std::string ReadAll(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(EffectiveConfigTest, WrittenConfigReproducesTheLogBitForBit) {
  const fs::path dir =
      fs::temp_directory_path() / ("lipwalk_effective_config_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  // A non-default value in several stages' sections, and a schedule with a push.
  const std::string overrides =
      " --set gait.swing_target_freeze_phase=0.8 --set footstep.sagittal_error_weights=[1.1,1]"
      " --set 'ik.posture={weight: 0.02, gain_per_s: 4}' --set pd.feedforward_scale=0.9"
      " --set regulator.position_scale_m=0.25 --set sim.seed=3"
      " --set 'command=[{t_s: 0}, {t_s: 3, vx_mps: 0.2}]'"
      " --set 'disturbances=[{t_s: 4.5, force_N: [40, 0, 0]}]'";
  const auto first =
      RunLipwalk("walk --quiet --duration 6 --out " + (dir / "first").string() + overrides);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto second =
      RunLipwalk("walk --quiet --config " + (dir / "first" / "config.yaml").string() + " --out " +
                 (dir / "second").string());
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const std::string log_first = ReadAll(dir / "first" / "log.csv");
  ASSERT_FALSE(log_first.empty());
  EXPECT_TRUE(log_first == ReadAll(dir / "second" / "log.csv"));
  // And the second run's effective configuration is the first's.
  EXPECT_EQ(ReadAll(dir / "first" / "config.yaml"), ReadAll(dir / "second" / "config.yaml"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lipwalk::app
