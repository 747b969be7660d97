// `lipwalk lip` and `lipwalk template`: the LIP template's numbers and a closed-loop walk of the
// template plant, as JSON on stdout. Every flag is range-checked here with its own name, so that a
// bad value is reported as the user typed it.

#include <cstdint>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "adaptation/neural_regulator.h"
#include "app/commands.h"
#include "app/lip_numbers.h"
#include "common/error.h"
#include "lip/footstep_controller.h"
#include "lip/lip_model.h"
#include "lip/template_plant.h"

namespace lipwalk::app {
namespace {

using nlohmann::json;

constexpr double kMaxSpeed_mps = 3.0;
constexpr double kMaxWidth_m = 1.0;
constexpr double kMaxXi = 1.0;
constexpr int kMaxSteps = 100000;

void CheckRange(const std::string& flag, double value, double lo, double hi, const char* unit) {
  if (!(value >= lo && value <= hi)) {  // written so that NaN fails too
    std::ostringstream message;
    message << flag << " " << value << " is out of range: must be in [" << lo << ", " << hi << "]"
            << (unit[0] != '\0' ? " " : "") << unit;
    throw InputError(message.str());
  }
}

void CheckPositive(const std::string& flag, double value, double hi, const char* unit) {
  if (!(value > 0.0 && value <= hi)) {
    std::ostringstream message;
    message << flag << " " << value << " is out of range: must be in (0, " << hi << "] " << unit;
    throw InputError(message.str());
  }
}

std::string CheckChoice(const std::string& flag, const std::string& value,
                        const std::vector<std::string>& choices) {
  for (const std::string& choice : choices) {
    if (value == choice) return value;
  }
  std::string allowed;
  for (const std::string& choice : choices) allowed += (allowed.empty() ? "" : "|") + choice;
  throw InputError(flag + " " + value + " is not one of " + allowed);
}

json Vec(const Eigen::Vector2d& v) { return json::array({v.x(), v.y()}); }

// A step count, or null when the walk never stays below the target.
json Steps(int steps) { return steps < 0 ? json(nullptr) : json(steps); }

lip::LipParams ValidatedLip(const LipInputs& in) {
  CheckRange("--z0", in.z0_m, lip::kMinZ0_m, lip::kMaxZ0_m, "m");
  CheckRange("--step-time", in.step_time_s, lip::kMinStepTime_s, lip::kMaxStepTime_s, "s");
  CheckRange("--vx", in.vx_mps, -kMaxSpeed_mps, kMaxSpeed_mps, "m/s");
  CheckRange("--vy", in.vy_mps, -kMaxSpeed_mps, kMaxSpeed_mps, "m/s");
  CheckRange("--width", in.width_m, 0.0, kMaxWidth_m, "m");
  return lip::LipParams{in.z0_m, in.step_time_s};
}

struct LipFlags : LipInputs {
  void Add(CLI::App* command) {
    command->add_option("--z0", z0_m, "CoM height over the stance foot [m]")->capture_default_str();
    command->add_option("--step-time", step_time_s, "step duration T [s]")->capture_default_str();
    command->add_option("--vx", vx_mps, "commanded forward velocity [m/s]")->capture_default_str();
    command->add_option("--vy", vy_mps, "commanded lateral velocity [m/s]")->capture_default_str();
    command->add_option("--width", width_m, "nominal step width [m]")->capture_default_str();
  }

  lip::LipParams Validated() const { return ValidatedLip(*this); }
};

void RunLip(const LipFlags& flags) { std::cout << LipNumbers(flags).dump(2) << "\n"; }

struct TemplateFlags {
  LipFlags lip;
  std::vector<double> xi_x{0.0, 0.0};
  std::vector<double> xi_y{0.0, 0.0};
  int steps = 200;
  std::string adapt = "on";
  std::string adapt_planes = "frontal";
  std::uint64_t seed = 1;
  double gamma = adaptation::RegulatorConfig{}.learning_rate;
  double phi_max_m = adaptation::RegulatorConfig{}.phi_max_m;
  int hidden_units = adaptation::RegulatorConfig{}.hidden_units;
  double noise = 0.0;
  double true_z0_m = 0.0;  // used only when given
  double true_step_time_s = 0.0;
  CLI::Option* true_z0_option = nullptr;
  CLI::Option* true_step_time_option = nullptr;
  std::string gradient = "steady-state";
  int window = 10;

  void Add(CLI::App* command) {
    lip.Add(command);
    command->add_option("--xi-x", xi_x, "sagittal mismatch per step: P [m] V [m/s]")
        ->expected(2)
        ->capture_default_str();
    command->add_option("--xi-y", xi_y, "frontal mismatch per step: P [m] V [m/s]")
        ->expected(2)
        ->capture_default_str();
    command->add_option("--steps", steps, "steps to walk")->capture_default_str();
    command->add_option("--adapt", adapt, "neural regulator on|off")->capture_default_str();
    command
        ->add_option("--adapt-planes", adapt_planes,
                     "planes the regulator corrects when on: frontal|sagittal|both")
        ->capture_default_str();
    command->add_option("--seed", seed, "seed of the regulator weights and the noise")
        ->capture_default_str();
    command->add_option("--gamma", gamma, "regulator learning rate (normalized)")
        ->capture_default_str();
    command->add_option("--phi-max", phi_max_m, "bound on the correction [m]")
        ->capture_default_str();
    command->add_option("--hidden-units", hidden_units, "regulator hidden units")
        ->capture_default_str();
    command->add_option("--noise", noise, "std of per-step Gaussian noise on xi [m, m/s]")
        ->capture_default_str();
    true_z0_option =
        command->add_option("--true-z0", true_z0_m, "the plant's CoM height [m] (default: --z0)");
    true_step_time_option = command->add_option("--true-step-time", true_step_time_s,
                                                "the plant's step time [s] (default: --step-time)");
    command
        ->add_option("--gradient", gradient,
                     "what the regulator learns along: steady-state|one-step")
        ->capture_default_str();
    command->add_option("--window", window, "steps averaged (RMS) for final_error")
        ->capture_default_str();
  }
};

void CheckXi(const std::string& flag, const std::vector<double>& xi) {
  CheckRange(flag + " P", xi.at(0), -kMaxXi, kMaxXi, "m");
  CheckRange(flag + " V", xi.at(1), -kMaxXi, kMaxXi, "m/s");
}

void RunTemplate(const TemplateFlags& flags) {
  const lip::LipParams model = flags.lip.Validated();
  CheckXi("--xi-x", flags.xi_x);
  CheckXi("--xi-y", flags.xi_y);
  CheckRange("--steps", flags.steps, 1, kMaxSteps, "");
  const bool adapt = CheckChoice("--adapt", flags.adapt, {"on", "off"}) == "on";
  const std::string planes =
      CheckChoice("--adapt-planes", flags.adapt_planes, {"frontal", "sagittal", "both"});
  CheckRange("--gamma", flags.gamma, adaptation::kMinLearningRate, adaptation::kMaxLearningRate,
             "");
  CheckPositive("--phi-max", flags.phi_max_m, 0.5, "m");
  CheckRange("--hidden-units", flags.hidden_units, 1, adaptation::kMaxHiddenUnits, "");
  CheckRange("--noise", flags.noise, 0.0, 1.0, "m, m/s");
  lip::LipParams truth = model;
  if (flags.true_z0_option->count() > 0) {
    CheckRange("--true-z0", flags.true_z0_m, lip::kMinZ0_m, lip::kMaxZ0_m, "m");
    truth.z0_m = flags.true_z0_m;
  }
  if (flags.true_step_time_option->count() > 0) {
    CheckRange("--true-step-time", flags.true_step_time_s, lip::kMinStepTime_s, lip::kMaxStepTime_s,
               "s");
    truth.step_time_s = flags.true_step_time_s;
  }
  const std::string gradient =
      CheckChoice("--gradient", flags.gradient, {"steady-state", "one-step"});
  CheckRange("--window", flags.window, 1, kMaxSteps, "");

  lip::ClosedLoopConfig config;
  config.model = model;
  config.truth = truth;
  config.vd_x_mps = flags.lip.vx_mps;
  config.vd_y_mps = flags.lip.vy_mps;
  config.width_m = flags.lip.width_m;
  config.xi_sagittal_m_mps = Eigen::Vector2d(flags.xi_x[0], flags.xi_x[1]);
  config.xi_frontal_m_mps = Eigen::Vector2d(flags.xi_y[0], flags.xi_y[1]);
  config.noise_std = flags.noise;
  config.steps = flags.steps;
  config.gradient = gradient == "one-step" ? lip::Gradient::kOneStep : lip::Gradient::kSteadyState;

  adaptation::RegulatorConfig regulator;
  regulator.learning_rate = flags.gamma;
  regulator.phi_max_m = flags.phi_max_m;
  regulator.hidden_units = flags.hidden_units;
  // One engine per random stream, so that switching a plane's regulator on or off does not
  // change the other plane's weights or the noise.
  std::seed_seq sagittal_seq{flags.seed, std::uint64_t{1}};
  std::seed_seq frontal_seq{flags.seed, std::uint64_t{2}};
  std::seed_seq noise_seq{flags.seed, std::uint64_t{3}};
  std::mt19937_64 sagittal_rng(sagittal_seq);
  std::mt19937_64 frontal_rng(frontal_seq);
  std::mt19937_64 noise_rng(noise_seq);
  std::unique_ptr<adaptation::NeuralStepCorrection> sagittal;
  std::unique_ptr<adaptation::NeuralStepCorrection> frontal;
  if (adapt && planes != "frontal") {
    sagittal = std::make_unique<adaptation::NeuralStepCorrection>(regulator, sagittal_rng);
  }
  if (adapt && planes != "sagittal") {
    frontal = std::make_unique<adaptation::NeuralStepCorrection>(regulator, frontal_rng);
  }

  const lip::ClosedLoopResult result =
      lip::RunClosedLoop(config, sagittal.get(), frontal.get(), &noise_rng);

  json errors = json::array();
  for (std::size_t k = 0; k < result.sagittal_errors.size(); ++k) {
    errors.push_back({result.sagittal_errors[k].norm(), result.frontal_errors[k].norm()});
  }
  const lip::PlanePrediction& px = result.sagittal;
  const lip::PlanePrediction& py = result.frontal;
  const json out = {
      {"e_inf_predicted", {px.e_inf_norm, py.e_inf_norm}},
      {"e_min", {px.e_min_norm, py.e_min_norm}},
      {"adapted_target", {px.AdaptedTarget(), py.AdaptedTarget()}},
      {"final_error",
       {lip::FinalErrorNorm(result.sagittal_errors, flags.window),
        lip::FinalErrorNorm(result.frontal_errors, flags.window)}},
      {"steps_to_converge",
       {Steps(lip::StepsToStayBelow(result.sagittal_errors, px.AdaptedTarget())),
        Steps(lip::StepsToStayBelow(result.frontal_errors, py.AdaptedTarget()))}},
      {"phi_floor", {px.phi_floor_m, py.phi_floor_m}},
      {"phi_final", {result.sagittal_phi_m.back(), result.frontal_phi_m.back()}},
      {"adapt", {{"sagittal", sagittal != nullptr}, {"frontal", frontal != nullptr}}},
      {"gradient", gradient},
      {"errors", errors},
  };
  std::cout << out.dump() << "\n";
}

}  // namespace

json LipNumbers(const LipInputs& inputs) {
  const lip::LipParams params = ValidatedLip(inputs);
  const lip::P1Target p1 = lip::P1TargetFor(params, inputs.vx_mps);
  const lip::P2Targets p2 = lip::P2TargetsFor(params, inputs.vy_mps, inputs.width_m);
  const Eigen::RowVector2d K = lip::DeadbeatGain(params);
  return {
      {"lambda", params.Lambda_1ps()},
      {"sigma1", lip::Sigma1(params)},
      {"sigma2", lip::Sigma2(params)},
      {"d2", lip::D2(params, inputs.vy_mps)},
      {"deadbeat_K", json::array({K(0), K(1)})},
      {"p1", {{"x_star", Vec(p1.x_star)}, {"u_star", p1.u_star_m}}},
      {"p2",
       {{"u_left", p2.u_left_m},
        {"u_right", p2.u_right_m},
        {"y_star_left", Vec(p2.y_star_left)},
        {"y_star_right", Vec(p2.y_star_right)}}},
  };
}

void RegisterLipCommands(CLI::App& app) {
  auto lip_flags = std::make_shared<LipFlags>();
  CLI::App* lip_command = app.add_subcommand(
      "lip", "LIP template numbers: orbital lines, P1/P2 targets and placements, deadbeat gain");
  lip_flags->Add(lip_command);
  lip_command->callback([lip_flags] { RunLip(*lip_flags); });

  auto template_flags = std::make_shared<TemplateFlags>();
  CLI::App* template_command = app.add_subcommand(
      "template",
      "walk the LIP template plant with a model mismatch, the footstep law and the regulator");
  template_flags->Add(template_command);
  template_command->callback([template_flags] { RunTemplate(*template_flags); });
}

}  // namespace lipwalk::app
