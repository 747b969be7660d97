// The experiments' plans: each robot walks the terrain cases on its own terrain scene; a case
// whose scene holds another robot is left out, with its reason, before any walk runs; the others
// are planned with the frontal regulator on and off.

#include "app/experiment_plans.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/data_dir.h"

namespace lipwalk::app {
namespace {

namespace fs = std::filesystem;

TEST(ExperimentPlansTest, EachRobotWalksTheTerrainCasesOnItsOwnScene) {
  for (const char* robot : {"digit_like", "digit_v3"}) {
    SCOPED_TRACE(robot);
    const RobustnessPlan plan = PlanRobustness({std::string("robot=") + robot}, true);
    EXPECT_TRUE(plan.skipped_cases.empty());
    EXPECT_EQ(plan.case_runs.size(), 2 * plan.cases.size());
    int terrain_runs = 0;
    for (std::size_t k = 0; k < plan.case_runs.size(); ++k) {
      const config::WalkConfig& walk = plan.jobs[plan.trials.size() + k].scenario;
      if (plan.cases[plan.case_runs[k].case_index].group != "terrain") continue;
      ++terrain_runs;
      const std::string scene = fs::path(walk.sim.model).filename().string();
      EXPECT_EQ(scene, std::string(robot) == "digit_v3" ? "scene_terrain_digit_v3.xml"
                                                        : "scene_terrain.xml");
    }
    EXPECT_GT(terrain_runs, 0);
  }
}

TEST(ExperimentPlansTest, ACaseOnASceneOfAnotherRobotIsFound) {
  const config::WalkConfig v3 = LoadExperimentConfig(
      (DataDir() / "configs" / "experiments" / "robustness.yaml").string(), {"robot=digit_v3"});
  config::ConfigCase spec;
  spec.name = "other-robot";
  spec.group = "terrain";
  spec.assignments = {"sim={model: " + (DataDir() / "models" / "scene.xml").string() + "}"};
  const std::string reason = CaseSceneRobotMismatch(v3, spec, "test cases");
  EXPECT_NE(reason.find("holds the robot digit_like, not digit_v3"), std::string::npos) << reason;
  spec.assignments = {"world={friction: 0.5}"};
  EXPECT_EQ(CaseSceneRobotMismatch(v3, spec, "test cases"), "");
}

TEST(ExperimentPlansTest, AUsersSceneIsNotReplaced) {
  // The same file as the shipped one, named otherwise: the user's choice, kept (then refused
  // for holding another robot).
  const std::string user_scene = (DataDir() / "models" / "." / "scene_terrain.xml").string();
  const config::WalkConfig walk =
      LoadExperimentConfig((DataDir() / "configs" / "experiments" / "terrain.yaml").string(),
                           {"robot=digit_v3", "sim.model=" + user_scene});
  EXPECT_EQ(walk.sim.model, user_scene);
  const config::WalkConfig shipped = LoadExperimentConfig(
      (DataDir() / "configs" / "experiments" / "terrain.yaml").string(), {"robot=digit_v3"});
  EXPECT_EQ(fs::path(shipped.sim.model).filename(), "scene_terrain_digit_v3.xml");
}

}  // namespace
}  // namespace lipwalk::app
