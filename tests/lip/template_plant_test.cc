// The template plant in closed loop without adaptation: a constant mismatch leaves exactly the
// predicted persistent error, a plant with another z0 or step time settles where the prediction
// says, a constant correction reaches the predicted floor, and a seed fixes the noise.

#include "lip/template_plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "common/error.h"
#include "lip/lip_model.h"

namespace lipwalk::lip {
namespace {

ClosedLoopConfig RobotConfig() {
  ClosedLoopConfig config;
  config.model = LipParams{0.95, 0.3};
  config.truth = config.model;
  config.vd_x_mps = 0.1;
  config.width_m = 0.22;
  config.steps = 60;
  return config;
}

// A correction that does not learn: the same phi every step.
class ConstantCorrection final : public StepCorrection {
 public:
  explicit ConstantCorrection(double phi_m) : phi_m_(phi_m) {}
  double Correct(const Eigen::Vector2d&, double, double) override { return phi_m_; }
  void Learn(const Eigen::Vector2d&, const Eigen::Vector2d&) override {}

 private:
  double phi_m_;
};

TEST(TemplatePlant, ConstantMismatchSettlesAtThePredictedPersistentError) {
  for (const Eigen::Vector2d& xi : {Eigen::Vector2d(0.01, 0.03), Eigen::Vector2d(0.03, 0.0)}) {
    ClosedLoopConfig config = RobotConfig();
    config.xi_sagittal_m_mps = xi;
    config.xi_frontal_m_mps = -xi;
    const ClosedLoopResult result = RunClosedLoop(config, nullptr, nullptr, nullptr);
    const StepToStep map = StepToStepMap(config.model);
    const Eigen::RowVector2d K = DeadbeatGain(config.model);
    const Eigen::Vector2d e_inf_x = PersistentError(map, K, xi);
    const Eigen::Vector2d e_inf_y = PersistentError(map, K, -xi);
    // Deadbeat: the steady state is reached at the second step and held.
    for (std::size_t k = 1; k < result.sagittal_errors.size(); ++k) {
      EXPECT_LT((result.sagittal_errors[k] - e_inf_x).norm(), 1e-12) << k;
      EXPECT_LT((result.frontal_errors[k] - e_inf_y).norm(), 1e-12) << k;
    }
    EXPECT_NEAR(result.sagittal.e_inf_norm, e_inf_x.norm(), 1e-14);
    EXPECT_NEAR(result.frontal.e_inf_norm, e_inf_y.norm(), 1e-14);
    EXPECT_NEAR(result.sagittal.e_min_norm, BestConstantCorrection(map, K, xi).error_norm, 1e-14);
    EXPECT_LE(result.frontal.e_min_norm, result.frontal.e_inf_norm);
  }
}

TEST(TemplatePlant, WithoutMismatchTheWalkStaysOnTheOrbit) {
  ClosedLoopConfig config = RobotConfig();
  config.vd_y_mps = 0.1;
  config.initial_error_sagittal = Eigen::Vector2d(0.02, -0.1);
  config.initial_error_frontal = Eigen::Vector2d(-0.03, 0.05);
  const ClosedLoopResult result = RunClosedLoop(config, nullptr, nullptr, nullptr);
  for (std::size_t k = 1; k < result.sagittal_errors.size(); ++k) {
    EXPECT_LT(result.sagittal_errors[k].norm(), 1e-12);
    EXPECT_LT(result.frontal_errors[k].norm(), 1e-12);
  }
  EXPECT_LT(result.frontal.e_inf_norm, 1e-15);
}

TEST(TemplatePlant, OtherHeightOrStepTimeSettlesWhereThePredictionSays) {
  for (const LipParams& truth :
       {LipParams{1.05, 0.3}, LipParams{0.95, 0.33}, LipParams{0.88, 0.28}}) {
    for (const Side first : {Side::kLeft, Side::kRight}) {
      ClosedLoopConfig config = RobotConfig();
      config.truth = truth;
      config.vd_x_mps = 0.3;
      config.vd_y_mps = 0.05;
      config.first_stance = first;
      config.xi_frontal_m_mps = Eigen::Vector2d(0.005, -0.01);
      config.steps = 300;
      const ClosedLoopResult result = RunClosedLoop(config, nullptr, nullptr, nullptr);
      ASSERT_TRUE(result.sagittal.stable);
      ASSERT_TRUE(result.frontal.stable);
      // errors[k] ends step k + 1, whose pre-impact state has the phase of step k + 1.
      for (std::size_t k = result.frontal_errors.size() - 4; k < result.frontal_errors.size();
           ++k) {
        const int phase = static_cast<int>((k + 1) % 2);
        EXPECT_LT((result.frontal_errors[k] - result.frontal.e_inf[phase]).norm(), 1e-10);
        EXPECT_LT((result.sagittal_errors[k] - result.sagittal.e_inf[phase]).norm(), 1e-10);
      }
      EXPECT_GT(result.sagittal.e_inf_norm, 1e-4);  // the mismatch does show up
      EXPECT_LE(result.frontal.e_min_norm, result.frontal.e_inf_norm);
    }
  }
}

TEST(TemplatePlant, TheBestConstantCorrectionReachesTheFloor) {
  for (const LipParams& truth : {LipParams{0.95, 0.3}, LipParams{1.05, 0.32}}) {
    ClosedLoopConfig config = RobotConfig();
    config.truth = truth;
    config.xi_sagittal_m_mps = Eigen::Vector2d(0.03, 0.0);
    config.xi_frontal_m_mps = Eigen::Vector2d(0.01, 0.03);
    config.steps = 200;
    const ClosedLoopResult uncorrected = RunClosedLoop(config, nullptr, nullptr, nullptr);
    ConstantCorrection sagittal(uncorrected.sagittal.phi_floor_m);
    ConstantCorrection frontal(uncorrected.frontal.phi_floor_m);
    const ClosedLoopResult corrected = RunClosedLoop(config, &sagittal, &frontal, nullptr);
    EXPECT_NEAR(FinalErrorNorm(corrected.sagittal_errors, 2), uncorrected.sagittal.e_min_norm,
                1e-12);
    EXPECT_NEAR(FinalErrorNorm(corrected.frontal_errors, 2), uncorrected.frontal.e_min_norm, 1e-12);
    EXPECT_NEAR(FinalErrorNorm(uncorrected.frontal_errors, 2), uncorrected.frontal.e_inf_norm,
                1e-12);
  }
}

TEST(TemplatePlant, AnUnstableTruthHasNoPrediction) {
  ClosedLoopConfig config = RobotConfig();
  config.truth = LipParams{0.3, 0.6};  // far from the model: the deadbeat gain no longer holds
  const PlanePrediction prediction = PredictSagittal(config);
  EXPECT_FALSE(prediction.stable);
  EXPECT_TRUE(std::isnan(prediction.e_inf_norm));
}

TEST(TemplatePlant, SameSeedSameNumbersOtherSeedOtherNumbers) {
  ClosedLoopConfig config = RobotConfig();
  config.noise_std = 0.002;
  config.xi_frontal_m_mps = Eigen::Vector2d(0.01, 0.03);
  std::mt19937_64 first(42);
  std::mt19937_64 second(42);
  std::mt19937_64 other(43);
  const ClosedLoopResult a = RunClosedLoop(config, nullptr, nullptr, &first);
  const ClosedLoopResult b = RunClosedLoop(config, nullptr, nullptr, &second);
  const ClosedLoopResult c = RunClosedLoop(config, nullptr, nullptr, &other);
  bool differs = false;
  for (std::size_t k = 0; k < a.frontal_errors.size(); ++k) {
    EXPECT_EQ(a.frontal_errors[k], b.frontal_errors[k]);  // bit for bit
    EXPECT_EQ(a.sagittal_errors[k], b.sagittal_errors[k]);
    differs = differs || a.frontal_errors[k] != c.frontal_errors[k];
  }
  EXPECT_TRUE(differs);
}

TEST(TemplatePlant, NoiseNeedsAnEngine) {
  ClosedLoopConfig config = RobotConfig();
  config.noise_std = 0.001;
  EXPECT_THROW(RunClosedLoop(config, nullptr, nullptr, nullptr), std::invalid_argument);
}

TEST(TemplatePlant, BadConfigurationNamesTheField) {
  const auto message_of = [](const ClosedLoopConfig& config) -> std::string {
    try {
      config.Validate();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  ClosedLoopConfig config = RobotConfig();
  EXPECT_EQ(message_of(config), "");
  config.model.z0_m = -1.0;
  EXPECT_NE(message_of(config).find("model.z0_m"), std::string::npos);
  config = RobotConfig();
  config.truth.step_time_s = 0.0;
  EXPECT_NE(message_of(config).find("truth.step_time_s"), std::string::npos);
  config = RobotConfig();
  config.steps = 0;
  EXPECT_NE(message_of(config).find("steps"), std::string::npos);
  config = RobotConfig();
  config.noise_std = std::nan("");
  EXPECT_NE(message_of(config).find("noise_std"), std::string::npos);
}

TEST(Summaries, FinalErrorAndStepsToStayBelow) {
  const std::vector<Eigen::Vector2d> errors = {
      {3.0, 4.0}, {0.0, 1.0}, {0.0, 3.0}, {0.6, 0.8}, {0.0, 0.5}};
  EXPECT_DOUBLE_EQ(FinalErrorNorm(errors, 2), std::sqrt((1.0 + 0.25) / 2.0));
  EXPECT_DOUBLE_EQ(FinalErrorNorm(errors, 100), std::sqrt((25.0 + 1 + 9 + 1 + 0.25) / 5.0));
  EXPECT_EQ(StepsToStayBelow(errors, 1.0), 4);  // from the 4th step on
  EXPECT_EQ(StepsToStayBelow(errors, 5.0), 1);
  EXPECT_EQ(StepsToStayBelow(errors, 0.1), -1);
}

}  // namespace
}  // namespace lipwalk::lip
