// The experiments' plans: a robustness case whose scene holds another robot (the terrain scene is
// digit_like's) is left out, with its reason, before any walk runs; the others are planned with
// the frontal regulator on and off.

#include "app/experiment_plans.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace lipwalk::app {
namespace {

std::set<std::string> PlannedCases(const RobustnessPlan& plan) {
  std::set<std::string> names;
  for (const RobustnessPlan::CaseRun& run : plan.case_runs) {
    names.insert(plan.cases[run.case_index].name);
  }
  return names;
}

TEST(ExperimentPlansTest, RobustnessLeavesOutTheCasesWhoseSceneHoldsAnotherRobot) {
  const RobustnessPlan like = PlanRobustness({}, true);
  EXPECT_TRUE(like.skipped_cases.empty());
  EXPECT_EQ(like.case_runs.size(), 2 * like.cases.size());

  const RobustnessPlan v3 = PlanRobustness({"robot=digit_v3"}, true);
  ASSERT_FALSE(v3.skipped_cases.empty());
  const std::set<std::string> planned = PlannedCases(v3);
  for (const auto& [index, reason] : v3.skipped_cases) {
    const config::ConfigCase& skipped = v3.cases[index];
    EXPECT_EQ(skipped.group, "terrain") << skipped.name;
    EXPECT_EQ(planned.count(skipped.name), 0u) << skipped.name;
    EXPECT_NE(reason.find("holds the robot digit_like, not digit_v3"), std::string::npos) << reason;
  }
  EXPECT_EQ(v3.case_runs.size(), 2 * (v3.cases.size() - v3.skipped_cases.size()));
  EXPECT_EQ(planned.count("nominal"), 1u);
  EXPECT_EQ(planned.count("payload"), 1u);
}

}  // namespace
}  // namespace lipwalk::app
