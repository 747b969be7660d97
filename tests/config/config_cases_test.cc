// The cases files of the experiments (config::LoadConfigCases): the shipped robustness cases are
// valid world variations, and a bad file gives one clear message naming the file, case and key.

#include "config/config_cases.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "common/data_dir.h"
#include "common/error.h"

namespace lipwalk::config {
namespace {

namespace fs = std::filesystem;

// sensor-noise also tells the estimator its joint rates' noise, as a robot's would be configured.
TEST(ConfigCases, ShippedRobustnessCasesVaryTheWorldOnly) {
  const std::string path =
      (DataDir() / "configs" / "experiments" / "robustness-cases.yaml").string();
  const std::vector<ConfigCase> cases = LoadConfigCases(path, DataDir().string());
  const WalkConfig base =
      LoadWalkConfig((DataDir() / "configs" / "experiments" / "robustness.yaml").string());
  std::set<std::string> names, groups;
  for (const ConfigCase& c : cases) {
    SCOPED_TRACE(c.name);
    names.insert(c.name);
    groups.insert(c.group);
    WalkConfig varied = base;
    ApplyCase(c, path, varied);
    // Only the simulated world (and the scene that carries the terrain) changes.
    if (c.group == "nominal") EXPECT_EQ(varied, base);
    if (c.group != "nominal") EXPECT_NE(varied.world, base.world);
    if (varied.world.terrain.kind != TerrainKind::kFlat) {
      EXPECT_TRUE(fs::path(varied.sim.model).is_absolute()) << varied.sim.model;
      EXPECT_TRUE(fs::is_regular_file(varied.sim.model)) << varied.sim.model;
    }
    WalkConfig restored = varied;
    restored.world = base.world;
    restored.sim.model = base.sim.model;
    if (c.name == "sensor-noise") {
      EXPECT_GT(varied.estimation.joint_rate_noise_radps, 0.0);
      restored.estimation.joint_rate_noise_radps = base.estimation.joint_rate_noise_radps;
    }
    EXPECT_EQ(restored, base);
  }
  EXPECT_EQ(names.size(), cases.size());
  EXPECT_EQ(groups, (std::set<std::string>{"nominal", "mismatch", "terrain"}));
  for (const char* name : {"nominal", "payload", "friction-0.5", "sensor-noise", "latency-2ms",
                           "latency-3ms", "slope-up-10", "slope-down-10", "rough-2cm"}) {
    EXPECT_EQ(names.count(name), 1u) << name;
  }
}

// The InputError message for a cases file with this text.
std::string CasesError(const std::string& text) {
  const fs::path path =
      fs::temp_directory_path() / ("lipwalk_cases_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream file(path);
    file << text;
  }
  std::string message;
  try {
    LoadConfigCases(path.string(), "/data");
    ADD_FAILURE() << "expected an InputError for: " << text;
  } catch (const InputError& error) {
    message = error.what();
  }
  fs::remove(path);
  EXPECT_EQ(message.rfind(path.string(), 0), 0u) << message;  // starts with the file
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  return message;
}

TEST(ConfigCases, BadFilesGiveOneClearMessage) {
  const std::string ok = "group: g\n    label: l\n    set: {}\n";
  EXPECT_NE(CasesError("cases: []\n").find("cases: expected a non-empty list"), std::string::npos);
  EXPECT_NE(CasesError("case: []\n").find("case: unknown key"), std::string::npos);
  EXPECT_NE(CasesError("cases:\n  - name: a\n    " + ok + "  - name: a\n    " + ok)
                .find("cases[1].name: 'a' is repeated"),
            std::string::npos);
  EXPECT_NE(CasesError("cases:\n  - name: a\n    " + ok + "    colour: red\n")
                .find("cases[0].colour: unknown key"),
            std::string::npos);
  EXPECT_NE(CasesError("cases:\n  - name: a\n    group: g\n    label: l\n")
                .find("cases[0]: missing the key set"),
            std::string::npos);
  const std::string bad_value = CasesError(
      "cases:\n  - name: slip\n    group: g\n    label: l\n"
      "    set: {world: {friction: 9}}\n");
  EXPECT_NE(bad_value.find("case 'slip'"), std::string::npos) << bad_value;
  EXPECT_NE(bad_value.find("world.friction: 9 is out of range [0.05, 3]"), std::string::npos)
      << bad_value;
  const std::string bad_key = CasesError(
      "cases:\n  - name: k\n    group: g\n    label: l\n"
      "    set: {world: {terain: {kind: slope}}}\n");
  EXPECT_NE(bad_key.find("world.terain: unknown key"), std::string::npos) << bad_key;
}

}  // namespace
}  // namespace lipwalk::config
