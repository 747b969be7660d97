// `lipwalk lip` and `lipwalk template` run as the real binary: the JSON fields are there and agree
// with the library, a seed fixes the output, and bad flags give a clear message and a non-zero
// exit.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "../common/run_command.h"
#include "lip/footstep_controller.h"
#include "lip/lip_model.h"

namespace lipwalk::app {
namespace {

using nlohmann::json;

using Outcome = lipwalk::testing::CommandOutcome;
using lipwalk::testing::RunLipwalk;

json ParseOk(const std::string& args) {
  const Outcome run = RunLipwalk(args);
  EXPECT_EQ(run.exit_code, 0) << args << "\n" << run.err;
  return json::parse(run.out);
}

Eigen::Vector2d Vec(const json& value) { return Eigen::Vector2d(value[0], value[1]); }

TEST(LipCommand, PrintsTheTemplateOfTheDefaults) {
  const json out = ParseOk("lip");
  const lip::LipParams params{0.95, 0.3};
  for (const char* key : {"lambda", "sigma1", "sigma2", "d2", "deadbeat_K", "p1", "p2"}) {
    EXPECT_TRUE(out.contains(key)) << key;
  }
  EXPECT_DOUBLE_EQ(out["lambda"].get<double>(), params.Lambda_1ps());
  EXPECT_DOUBLE_EQ(out["sigma1"].get<double>(), lip::Sigma1(params));
  EXPECT_DOUBLE_EQ(out["sigma2"].get<double>(), lip::Sigma2(params));
  EXPECT_EQ(out["d2"].get<double>(), 0.0);                    // no lateral command, no offset
  EXPECT_DOUBLE_EQ(out["p2"]["u_left"].get<double>(), 0.22);  // the robot's nominal width
  EXPECT_DOUBLE_EQ(out["p2"]["u_right"].get<double>(), -0.22);
  EXPECT_EQ(Vec(out["deadbeat_K"]), lip::DeadbeatGain(params).transpose());
}

TEST(LipCommand, FieldsAreConsistentWithEachOtherAndTheLibrary) {
  const json out = ParseOk("lip --z0 0.8 --step-time 0.35 --vx 0.3 --vy 0.1 --width 0.25");
  const lip::LipParams params{0.8, 0.35};
  const lip::StepToStep map = lip::StepToStepMap(params);
  const Eigen::Vector2d x_star = Vec(out["p1"]["x_star"]);
  const double u_star = out["p1"]["u_star"];
  EXPECT_LT((map.A * x_star + map.B * u_star - x_star).norm(), 1e-13);  // P1 closes
  const double sigma2 = out["sigma2"];
  const double d2 = out["d2"];
  const double u_left = out["p2"]["u_left"];
  const double u_right = out["p2"]["u_right"];
  const Eigen::Vector2d y_left = Vec(out["p2"]["y_star_left"]);
  const Eigen::Vector2d y_right = Vec(out["p2"]["y_star_right"]);
  EXPECT_NEAR(u_left + u_right, 2.0 * 0.1 * 0.35, 1e-15);
  EXPECT_NEAR(u_left - u_right, 2.0 * 0.25, 1e-15);
  EXPECT_NEAR(y_left(1), sigma2 * y_left(0) + d2, 1e-14);                // on the orbital line
  EXPECT_LT((map.A * y_left + map.B * u_left - y_right).norm(), 1e-13);  // P2 alternates
  EXPECT_LT((map.A * y_right + map.B * u_right - y_left).norm(), 1e-13);
  const lip::P2Targets p2 = lip::P2TargetsFor(params, 0.1, 0.25);
  EXPECT_EQ(y_left, p2.y_star_left);
  EXPECT_EQ(d2, lip::D2(params, 0.1));
}

TEST(TemplateCommand, WithoutAdaptationTheErrorSitsAtThePrediction) {
  const json out = ParseOk("template --xi-y 0.01 0.03 --xi-x 0.03 0 --steps 20 --adapt off");
  const lip::LipParams params{0.95, 0.3};
  const lip::StepToStep map = lip::StepToStepMap(params);
  const Eigen::RowVector2d K = lip::DeadbeatGain(params);
  const double e_inf_x = lip::PersistentError(map, K, Eigen::Vector2d(0.03, 0.0)).norm();
  const double e_inf_y = lip::PersistentError(map, K, Eigen::Vector2d(0.01, 0.03)).norm();
  EXPECT_NEAR(out["e_inf_predicted"][0].get<double>(), e_inf_x, 1e-14);
  EXPECT_NEAR(out["e_inf_predicted"][1].get<double>(), e_inf_y, 1e-14);
  ASSERT_EQ(out["errors"].size(), 20u);
  for (std::size_t k = 1; k < 20; ++k) {
    EXPECT_NEAR(out["errors"][k][0].get<double>(), e_inf_x, 1e-12);
    EXPECT_NEAR(out["errors"][k][1].get<double>(), e_inf_y, 1e-12);
  }
  EXPECT_TRUE(out["steps_to_converge"][1].is_null());  // never reaches the adapted target
  for (const char* key : {"e_min", "adapted_target", "final_error", "phi_floor", "phi_final"}) {
    EXPECT_TRUE(out.contains(key)) << key;
  }
}

TEST(TemplateCommand, AdaptationBringsTheFrontalErrorToTheFloor) {
  const json out = ParseOk("template --xi-y 0.01 0.03 --steps 200 --adapt on --seed 3");
  const double target = out["adapted_target"][1];
  EXPECT_LE(out["final_error"][1].get<double>(), target);
  EXPECT_LE(out["steps_to_converge"][1].get<int>(), 150);
  EXPECT_LT(out["e_min"][1].get<double>(), out["e_inf_predicted"][1].get<double>());
  EXPECT_TRUE(out["adapt"]["frontal"].get<bool>());
  EXPECT_FALSE(out["adapt"]["sagittal"].get<bool>());  // frontal only by default, as the paper
}

TEST(TemplateCommand, SameSeedSameOutput) {
  const std::string args = "template --xi-y 0.01 0.03 --steps 100 --noise 0.003 --seed ";
  const Outcome a = RunLipwalk(args + "5");
  const Outcome b = RunLipwalk(args + "5");
  const Outcome c = RunLipwalk(args + "6");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
}

TEST(TemplateCommand, APlantWithAnotherHeightIsPredictedAndReported) {
  const json out = ParseOk("template --steps 50 --vx 0.2 --adapt off --true-z0 1.05");
  EXPECT_GT(out["e_inf_predicted"][0].get<double>(), 0.0);
  EXPECT_NEAR(out["final_error"][0].get<double>(), out["e_inf_predicted"][0].get<double>(), 1e-9);
}

struct BadFlags {
  std::string args;
  std::string must_mention;
};

void PrintTo(const BadFlags& flags, std::ostream* os) { *os << "lipwalk " << flags.args; }

class BadFlagsTest : public ::testing::TestWithParam<BadFlags> {};

TEST_P(BadFlagsTest, FailWithAClearMessage) {
  const Outcome run = RunLipwalk(GetParam().args);
  EXPECT_EQ(run.exit_code, 2) << GetParam().args << " stderr: " << run.err;
  EXPECT_NE(run.err.find(GetParam().must_mention), std::string::npos)
      << GetParam().args << " stderr: " << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
}

INSTANTIATE_TEST_SUITE_P(
    LipAndTemplate, BadFlagsTest,
    ::testing::Values(BadFlags{"lip --z0 -1", "--z0 -1 is out of range: must be in [0.1, 3] m"},
                      BadFlags{"lip --z0 abc", "--z0"},
                      BadFlags{"lip --step-time 0", "--step-time"},
                      BadFlags{"lip --width -0.1", "--width"},
                      BadFlags{"template --steps 0", "--steps 0 is out of range"},
                      BadFlags{"template --steps 2.5", "--steps"},
                      BadFlags{"template --adapt maybe", "--adapt maybe is not one of on|off"},
                      BadFlags{"template --gamma 0.9", "--gamma 0.9 is out of range"},
                      BadFlags{"template --xi-x 0.01", "--xi-x"},
                      BadFlags{"template --true-z0 -0.5", "--true-z0"},
                      BadFlags{"template --noise -1", "--noise"},
                      BadFlags{"lip --no-such-flag 1", "no-such-flag"}));

TEST(BadFlags, RangeErrorsExitWithTheInputErrorCode) {
  EXPECT_EQ(RunLipwalk("lip --z0 -1").exit_code, 2);
  EXPECT_EQ(RunLipwalk("template --steps 0").exit_code, 2);
}

}  // namespace
}  // namespace lipwalk::app
