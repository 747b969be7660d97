// The neural regulator by itself (validation, determinism, clamp, normalized step, no
// allocation) and in closed loop on the template plant: down to the constant-correction floor
// within 150 steps, and bounded over the whole documented learning-rate range and under noise.

#include "adaptation/neural_regulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "../common/heap_counter.h"
#include "common/error.h"
#include "lip/lip_model.h"
#include "lip/template_plant.h"

namespace lipwalk::adaptation {
namespace {

using lipwalk::test_support::HeapCounter;

const lip::LipParams kRobot{0.95, 0.3};

Input SomeInput() { return Input{Eigen::Vector2d(0.1, 0.35), 0.1, 0.0}; }

std::string ValidationMessage(const RegulatorConfig& config) {
  try {
    config.Validate();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RegulatorConfig, DefaultsAreValid) { EXPECT_EQ(ValidationMessage(RegulatorConfig{}), ""); }

TEST(RegulatorConfig, EachFieldOutOfRangeIsNamed) {
  const std::vector<std::tuple<std::string, std::function<void(RegulatorConfig&)>>> cases = {
      {"hidden_units", [](RegulatorConfig& c) { c.hidden_units = 0; }},
      {"hidden_units", [](RegulatorConfig& c) { c.hidden_units = kMaxHiddenUnits + 1; }},
      {"learning_rate", [](RegulatorConfig& c) { c.learning_rate = -1e-3; }},
      {"learning_rate", [](RegulatorConfig& c) { c.learning_rate = kMaxLearningRate + 1e-3; }},
      {"learning_rate", [](RegulatorConfig& c) { c.learning_rate = std::nan(""); }},
      {"phi_max_m", [](RegulatorConfig& c) { c.phi_max_m = 0.0; }},
      {"phi_max_m", [](RegulatorConfig& c) { c.phi_max_m = 0.6; }},
      {"position_scale_m", [](RegulatorConfig& c) { c.position_scale_m = -0.1; }},
      {"velocity_scale_mps", [](RegulatorConfig& c) { c.velocity_scale_mps = 0.0; }},
      {"command_scale_mps", [](RegulatorConfig& c) { c.command_scale_mps = 11.0; }},
      {"input_weight_std", [](RegulatorConfig& c) { c.input_weight_std = 0.0; }},
      {"output_weight_norm_max", [](RegulatorConfig& c) { c.output_weight_norm_max = 0.0; }},
  };
  for (const auto& [field, mutate] : cases) {
    RegulatorConfig config;
    mutate(config);
    const std::string message = ValidationMessage(config);
    EXPECT_NE(message.find("regulator." + field), std::string::npos) << message;
    EXPECT_NE(message.find("must be in"), std::string::npos) << message;
    std::mt19937_64 rng(1);
    EXPECT_THROW(NeuralRegulator(config, rng), InputError);
  }
}

TEST(NeuralRegulator, SameSeedSameWeightsOtherSeedOtherWeights) {
  std::mt19937_64 a(9);
  std::mt19937_64 b(9);
  std::mt19937_64 c(10);
  const NeuralRegulator first(RegulatorConfig{}, a);
  const NeuralRegulator second(RegulatorConfig{}, b);
  const NeuralRegulator third(RegulatorConfig{}, c);
  EXPECT_EQ(first.input_weights(), second.input_weights());
  EXPECT_NE(first.input_weights(), third.input_weights());
  EXPECT_EQ(first.input_weights().rows(), RegulatorConfig{}.hidden_units);
}

TEST(NeuralRegulator, StartsWithoutCorrection) {
  std::mt19937_64 rng(1);
  const NeuralRegulator regulator(RegulatorConfig{}, rng);
  const Output output = regulator.Evaluate(SomeInput());
  EXPECT_EQ(output.phi_m, 0.0);
  EXPECT_EQ(output.hidden.size(), RegulatorConfig{}.hidden_units);
  EXPECT_LE(output.hidden.cwiseAbs().maxCoeff(), 1.0);
}

// On a static linear error e = e0 + s phi, gamma = 0.5 takes the whole least-squares step: the
// component of e along s is gone after one update (up to the tiny normalization floor).
TEST(NeuralRegulator, HalfLearningRateTakesTheWholeLeastSquaresStep) {
  std::mt19937_64 rng(2);
  RegulatorConfig config;
  config.learning_rate = 0.5;
  NeuralRegulator regulator(config, rng);
  const Eigen::Vector2d s = lip::StepToStepMap(kRobot).B;
  const Eigen::Vector2d e0(0.004, 0.01);
  const Output before = regulator.Evaluate(SomeInput());
  regulator.Learn(before.hidden, e0 + s * before.phi_m, s);
  const Output after = regulator.Evaluate(SomeInput());
  EXPECT_LT(std::abs(s.dot(e0 + s * after.phi_m)), 1e-5 * std::abs(s.dot(e0)));
}

TEST(NeuralRegulator, SmallerRatesMoveTheRightWayByTheirFraction) {
  for (const double gamma : {1e-4, 0.01, 0.2}) {
    std::mt19937_64 rng(2);
    RegulatorConfig config;
    config.learning_rate = gamma;
    NeuralRegulator regulator(config, rng);
    const Eigen::Vector2d s = lip::StepToStepMap(kRobot).B;
    const Eigen::Vector2d e(0.004, 0.01);
    regulator.Learn(regulator.Evaluate(SomeInput()).hidden, e, s);
    const double least_squares_phi = -s.dot(e) / s.squaredNorm();
    EXPECT_NEAR(regulator.Evaluate(SomeInput()).phi_m / least_squares_phi, 2.0 * gamma,
                1e-4 * gamma);
  }
}

TEST(NeuralRegulator, OutputAndWeightsStayBounded) {
  std::mt19937_64 rng(3);
  RegulatorConfig config;
  config.learning_rate = kMaxLearningRate;
  config.phi_max_m = 0.02;
  config.output_weight_norm_max = 0.5;
  NeuralRegulator regulator(config, rng);
  const Eigen::Vector2d s = lip::StepToStepMap(kRobot).B;
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    const Input input{Eigen::Vector2d(0.2 * normal(rng), normal(rng)), 0.1, 0.0};
    const Output output = regulator.Evaluate(input);
    ASSERT_LE(std::abs(output.phi_m), config.phi_max_m);
    // A persistent error the correction can never remove pushes it to the bound, not past it.
    regulator.Learn(output.hidden, Eigen::Vector2d(1.0, 1.0), s);
    ASSERT_LE(regulator.output_weights().norm(), config.output_weight_norm_max + 1e-12);
  }
  EXPECT_NEAR(std::abs(regulator.Evaluate(SomeInput()).phi_m), config.phi_max_m, 1e-12);
}

TEST(NeuralRegulator, BadNumbersDoNotReachTheFootstep) {
  std::mt19937_64 rng(4);
  NeuralRegulator regulator(RegulatorConfig{}, rng);
  const Eigen::Vector2d s = lip::StepToStepMap(kRobot).B;
  const Output output = regulator.Evaluate(SomeInput());
  regulator.Learn(output.hidden, Eigen::Vector2d(0.01, 0.02), s);
  const Hidden learned = regulator.output_weights();
  regulator.Learn(output.hidden, Eigen::Vector2d(std::nan(""), 0.0), s);
  regulator.Learn(output.hidden, Eigen::Vector2d(0.01, 0.0), Eigen::Vector2d::Zero());
  EXPECT_EQ(regulator.output_weights(), learned);
  Input bad = SomeInput();
  bad.x_pre(1) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(regulator.Evaluate(bad).phi_m, 0.0);
}

TEST(NeuralRegulator, ResetForgetsTheLearningButKeepsTheInputWeights) {
  std::mt19937_64 rng(5);
  NeuralRegulator regulator(RegulatorConfig{}, rng);
  const InputWeights drawn = regulator.input_weights();
  const Eigen::Vector2d s = lip::StepToStepMap(kRobot).B;
  regulator.Learn(regulator.Evaluate(SomeInput()).hidden, Eigen::Vector2d(0.01, 0.02), s);
  ASSERT_NE(regulator.Evaluate(SomeInput()).phi_m, 0.0);
  regulator.Reset();
  EXPECT_EQ(regulator.Evaluate(SomeInput()).phi_m, 0.0);
  EXPECT_EQ(regulator.input_weights(), drawn);
}

TEST(NeuralRegulator, EvaluateAndLearnDoNotAllocate) {
  if (!HeapCounter::Available()) GTEST_SKIP() << "allocation counting off under sanitizers";
  std::mt19937_64 rng(6);
  RegulatorConfig config;
  config.hidden_units = kMaxHiddenUnits;
  NeuralRegulator regulator(config, rng);
  const Eigen::Vector2d s = lip::StepToStepMap(kRobot).B;
  double sink = 0.0;
  HeapCounter::Start();
  for (int tick = 0; tick < 1000; ++tick) {
    const Output output =
        regulator.Evaluate(Input{Eigen::Vector2d(0.1, 0.3 + 1e-4 * tick), 0.1, 0.0});
    sink += output.phi_m;
    if (tick % 300 == 299) regulator.Learn(output.hidden, Eigen::Vector2d(0.01, 0.02), s);
  }
  EXPECT_EQ(HeapCounter::Stop(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

// ---- Closed loop on the template plant --------------------------------------------------------

lip::ClosedLoopConfig RobotWalk(lip::Plane plane, const Eigen::Vector2d& xi, int steps) {
  lip::ClosedLoopConfig config;
  config.model = kRobot;
  config.truth = kRobot;
  config.vd_x_mps = 0.1;  // the paper's lateral-error experiment
  config.width_m = 0.22;
  config.steps = steps;
  (plane == lip::Plane::kFrontal ? config.xi_frontal_m_mps : config.xi_sagittal_m_mps) = xi;
  return config;
}

struct AdaptedWalk {
  lip::ClosedLoopResult result;
  const std::vector<Eigen::Vector2d>& Errors(lip::Plane plane) const {
    return plane == lip::Plane::kFrontal ? result.frontal_errors : result.sagittal_errors;
  }
  const lip::PlanePrediction& Prediction(lip::Plane plane) const {
    return plane == lip::Plane::kFrontal ? result.frontal : result.sagittal;
  }
};

// Regulators on both planes, each from its own seeded engine; noise from a third.
AdaptedWalk Walk(const lip::ClosedLoopConfig& config, const RegulatorConfig& regulator,
                 std::uint64_t seed) {
  std::mt19937_64 sagittal_rng(seed);
  std::mt19937_64 frontal_rng(seed + 1);
  std::mt19937_64 noise_rng(seed + 2);
  NeuralStepCorrection sagittal(regulator, sagittal_rng);
  NeuralStepCorrection frontal(regulator, frontal_rng);
  return AdaptedWalk{lip::RunClosedLoop(config, &sagittal, &frontal, &noise_rng)};
}

class AdaptationReachesTheFloor
    : public ::testing::TestWithParam<std::tuple<lip::Plane, Eigen::Vector2d, std::uint64_t>> {};

TEST_P(AdaptationReachesTheFloor, Within150Steps) {
  const auto& [plane, xi, seed] = GetParam();
  const AdaptedWalk walk = Walk(RobotWalk(plane, xi, 200), RegulatorConfig{}, seed);
  const lip::PlanePrediction& prediction = walk.Prediction(plane);
  const std::vector<Eigen::Vector2d>& errors = walk.Errors(plane);
  ASSERT_GT(prediction.e_inf_norm, 0.0);
  ASSERT_LE(prediction.e_min_norm, prediction.e_inf_norm);
  // Nothing is learned before the first step lands: it carries the whole mismatch ...
  EXPECT_LT((errors[0] - xi).norm(), 1e-15);
  // ... and from step 150 on the error stays within 10 % of the way from the floor to e_inf.
  for (std::size_t k = 149; k < errors.size(); ++k) {
    EXPECT_LE(errors[k].norm(), prediction.AdaptedTarget())
        << "step " << k + 1 << " e_inf " << prediction.e_inf_norm << " e_min "
        << prediction.e_min_norm;
  }
}

INSTANTIATE_TEST_SUITE_P(
    FrontalAndSagittal, AdaptationReachesTheFloor,
    ::testing::Combine(::testing::Values(lip::Plane::kFrontal, lip::Plane::kSagittal),
                       ::testing::Values(Eigen::Vector2d(0.01, 0.03), Eigen::Vector2d(0.03, 0.0)),
                       ::testing::Values(std::uint64_t{1}, std::uint64_t{2}, std::uint64_t{77})));

TEST(Adaptation, AlsoReachesTheFloorForALongerStep) {
  lip::ClosedLoopConfig config = RobotWalk(lip::Plane::kFrontal, Eigen::Vector2d(0.01, 0.03), 200);
  config.model = config.truth = lip::LipParams{0.95, 0.4};
  const AdaptedWalk walk = Walk(config, RegulatorConfig{}, 1);
  EXPECT_LE(lip::StepsToStayBelow(walk.result.frontal_errors, walk.result.frontal.AdaptedTarget()),
            150);
}

// Why the runner learns along the steady-state sensitivity: the one-step gradient B^T e settles
// where B^T e = 0, which for a sagittal-type mismatch is worse than not adapting at all.
TEST(Adaptation, OneStepGradientMissesTheFloorWhereSteadyStateGradientReachesIt) {
  lip::ClosedLoopConfig config = RobotWalk(lip::Plane::kFrontal, Eigen::Vector2d(0.03, 0.0), 300);
  const AdaptedWalk steady = Walk(config, RegulatorConfig{}, 1);
  config.gradient = lip::Gradient::kOneStep;
  const AdaptedWalk one_step = Walk(config, RegulatorConfig{}, 1);
  const lip::PlanePrediction& prediction = steady.result.frontal;
  EXPECT_LE(lip::FinalErrorNorm(steady.result.frontal_errors, 10), prediction.AdaptedTarget());
  EXPECT_GT(lip::FinalErrorNorm(one_step.result.frontal_errors, 10), prediction.e_inf_norm);
}

TEST(Adaptation, ReducesTheErrorOfAPlantWithAnotherHeightAndStepTime) {
  lip::ClosedLoopConfig config = RobotWalk(lip::Plane::kFrontal, Eigen::Vector2d(0.01, 0.03), 300);
  config.truth = lip::LipParams{1.02, 0.32};
  const AdaptedWalk walk = Walk(config, RegulatorConfig{}, 1);
  EXPECT_LE(lip::FinalErrorNorm(walk.result.frontal_errors, 10),
            walk.result.frontal.AdaptedTarget());
  EXPECT_LE(lip::FinalErrorNorm(walk.result.sagittal_errors, 10),
            walk.result.sagittal.AdaptedTarget());
}

// A bound that holds whatever the regulator learns: |phi| <= phi_max and (A + B K)^2 = 0 give
// e_{k+2} = (A + B K) w_k + w_{k+1} with |w| <= |B| phi_max + |xi| + |noise|.
double ClampedBound(const lip::LipParams& params, const RegulatorConfig& regulator,
                    const Eigen::Vector2d& xi, double noise_bound) {
  const lip::StepToStep map = lip::StepToStepMap(params);
  const Eigen::Matrix2d closed_loop = lip::ClosedLoop(map, lip::DeadbeatGain(params));
  const double w = map.B.norm() * regulator.phi_max_m + xi.norm() + noise_bound;
  return (closed_loop.norm() + 1.0) * w;
}

class BoundedOverTheLearningRateRange : public ::testing::TestWithParam<double> {};

TEST_P(BoundedOverTheLearningRateRange, WithNoiseAndWithout) {
  const double gamma = GetParam();
  for (const double noise_std : {0.0, 0.002, 0.01}) {
    lip::ClosedLoopConfig config =
        RobotWalk(lip::Plane::kFrontal, Eigen::Vector2d(0.01, 0.03), 3000);
    config.xi_sagittal_m_mps = Eigen::Vector2d(0.03, 0.0);
    config.noise_std = noise_std;
    RegulatorConfig regulator;
    regulator.learning_rate = gamma;
    const AdaptedWalk adapted = Walk(config, regulator, 5);
    std::mt19937_64 noise_rng(5 + 2);  // the same noise without the regulators
    const lip::ClosedLoopResult plain = lip::RunClosedLoop(config, nullptr, nullptr, &noise_rng);
    // sqrt(2) * 6 sigma: no draw out of 12000 gets near it.
    const double bound =
        ClampedBound(kRobot, regulator, Eigen::Vector2d(0.03, 0.03), 8.5 * noise_std);
    for (const lip::Plane plane : {lip::Plane::kFrontal, lip::Plane::kSagittal}) {
      const std::vector<Eigen::Vector2d>& errors = adapted.Errors(plane);
      for (std::size_t k = 1; k < errors.size(); ++k) {
        ASSERT_TRUE(errors[k].allFinite()) << "gamma " << gamma << " step " << k;
        ASSERT_LE(errors[k].norm(), bound) << "gamma " << gamma << " noise " << noise_std;
      }
      // With noise small against the mismatch, learning leaves the walk better than the
      // template alone. (With noise of the mismatch's size on the sagittal plane, where a
      // constant correction can only gain 1 %, a fast rate chases the noise: up to 3 % worse at
      // gamma = 0.5, noise 0.01. Bounded, which is what is asserted there.)
      const std::vector<Eigen::Vector2d>& plain_errors =
          plane == lip::Plane::kFrontal ? plain.frontal_errors : plain.sagittal_errors;
      if (noise_std <= 0.002) {
        EXPECT_LE(lip::FinalErrorNorm(errors, 1000),
                  lip::FinalErrorNorm(plain_errors, 1000) + 1e-12)
            << "gamma " << gamma << " noise " << noise_std;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(DocumentedRange, BoundedOverTheLearningRateRange,
                         ::testing::Values(kMinLearningRate, 1e-4, 1e-3, 1e-2, 0.05, 0.1, 0.2, 0.3,
                                           0.4, 0.45, kMaxLearningRate));

TEST(Adaptation, SameSeedSameNumbers) {
  lip::ClosedLoopConfig config = RobotWalk(lip::Plane::kFrontal, Eigen::Vector2d(0.01, 0.03), 300);
  config.noise_std = 0.003;
  const AdaptedWalk a = Walk(config, RegulatorConfig{}, 21);
  const AdaptedWalk b = Walk(config, RegulatorConfig{}, 21);
  const AdaptedWalk c = Walk(config, RegulatorConfig{}, 22);
  EXPECT_EQ(a.result.frontal_phi_m, b.result.frontal_phi_m);  // bit for bit
  EXPECT_EQ(a.result.sagittal_phi_m, b.result.sagittal_phi_m);
  for (std::size_t k = 0; k < a.result.frontal_errors.size(); ++k) {
    ASSERT_EQ(a.result.frontal_errors[k], b.result.frontal_errors[k]);
  }
  EXPECT_NE(a.result.frontal_phi_m, c.result.frontal_phi_m);
}

}  // namespace
}  // namespace lipwalk::adaptation
