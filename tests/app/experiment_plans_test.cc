// The experiments' plans: each robot walks the terrain cases on its own terrain scene; a case
// whose scene holds another robot is left out, with its reason, before any walk runs; the others
// are planned with the frontal regulator on and off.

#include "app/experiment_plans.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/data_dir.h"
#include "common/error.h"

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

// Trial k of an envelope level starts its command k / trials of a step later on sim.seed + k and
// holds it as long; --quick is one trial.
TEST(ExperimentPlansTest, EnvelopeTrialsStartTheCommandAcrossAStep) {
  const EnvelopePlan plan = PlanEnvelope({}, false, 3);
  ASSERT_EQ(plan.trials, 3);
  ASSERT_EQ(plan.runs.size() % 3, 0u);
  const double start_s = plan.base.gait.stand_s + plan.base.gait.step_in_place_s;
  for (std::size_t k = 0; k < plan.runs.size(); ++k) {
    const EnvelopePlan::Run& run = plan.runs[k];
    const config::WalkConfig& walk = plan.jobs[k].scenario;
    EXPECT_EQ(run.trial, static_cast<int>(k % 3));
    EXPECT_EQ(run.level, plan.runs[k - k % 3].level);  // the trials of a level are together
    EXPECT_NEAR(run.command.t_s, start_s + plan.base.gait.step_time_s * run.trial / 3.0, 1e-12);
    EXPECT_EQ(walk.command.back().t_s, run.command.t_s);
    EXPECT_EQ(walk.sim.seed, plan.base.sim.seed + static_cast<std::uint64_t>(run.trial));
    // The same hold after the ramp, whatever the start.
    const config::WalkConfig& first = plan.jobs[k - k % 3].scenario;
    EXPECT_NEAR(walk.sim.duration_s - run.command.t_s,
                first.sim.duration_s - first.command.back().t_s, 1e-12);
  }
  const EnvelopePlan quick = PlanEnvelope({}, true, 3);
  EXPECT_EQ(quick.trials, 1);
  EXPECT_EQ(quick.runs.size(), quick.directions.size());
  EXPECT_THROW(PlanEnvelope({}, false, 0), InputError);
}

}  // namespace
}  // namespace lipwalk::app
