#include "lip/template_plant.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/error.h"
#include "lip/range_check.h"

namespace lipwalk::lip {
namespace {

void ValidateLip(const std::string& prefix, const LipParams& params) {
  RequireInRange(prefix + ".z0_m", params.z0_m, kMinZ0_m, kMaxZ0_m, "m");
  RequireInRange(prefix + ".step_time_s", params.step_time_s, kMinStepTime_s, kMaxStepTime_s, "s");
  RequireInRange(prefix + ".gravity_mps2", params.gravity_mps2, 1.0, 30.0, "m/s^2");
}

void ValidateXi(const std::string& field, const Eigen::Vector2d& xi) {
  RequireInRange(field + "[0]", xi.x(), -1.0, 1.0, "m");
  RequireInRange(field + "[1]", xi.y(), -1.0, 1.0, "m/s");
}

// One plane's targets and nominal placements by phase: phase 0 is the first step, phase 1 the
// second; the P1 orbit is the same for both.
struct PhaseTargets {
  Eigen::Vector2d x_star[2];
  double u_star_m[2];
};

PhaseTargets SagittalTargets(const SagittalFootstepLaw& law) {
  return PhaseTargets{{law.x_star, law.x_star}, {law.u_star_m, law.u_star_m}};
}

PhaseTargets FrontalTargets(const FrontalFootstepLaw& law, Side first_stance) {
  const Side second_stance = Other(first_stance);
  return PhaseTargets{
      {law.Target(first_stance), law.Target(second_stance)},
      {law.targets.WidthForStance(first_stance), law.targets.WidthForStance(second_stance)}};
}

// The two-periodic steady state of e_{k+1} = Ac e_k + c_{phase(k)}, with
// c_j = A_t x*_j + B_t u*_j + xi - x*_{j+1}: the part of the true step that the model's targets
// and nominal placements do not account for.
PlanePrediction Predict(const ClosedLoopConfig& config, const PhaseTargets& targets,
                        const Eigen::RowVector2d& K, const Eigen::Vector2d& xi) {
  const StepToStep truth = StepToStepMap(config.truth);
  const Eigen::Matrix2d closed_loop = ClosedLoop(truth, K);
  PlanePrediction prediction;
  prediction.stable = IsSchurStable(closed_loop);
  if (!prediction.stable) {
    const double nan = std::nan("");
    prediction.e_inf[0] = prediction.e_inf[1] = Eigen::Vector2d::Constant(nan);
    prediction.e_inf_norm = prediction.phi_floor_m = prediction.e_min_norm = nan;
    return prediction;
  }
  Eigen::Vector2d forcing[2];
  for (int j = 0; j < 2; ++j) {
    forcing[j] =
        truth.A * targets.x_star[j] + truth.B * targets.u_star_m[j] + xi - targets.x_star[1 - j];
  }
  const Eigen::Matrix2d identity = Eigen::Matrix2d::Identity();
  prediction.e_inf[0] =
      (identity - closed_loop * closed_loop).inverse() * (closed_loop * forcing[0] + forcing[1]);
  prediction.e_inf[1] = closed_loop * prediction.e_inf[0] + forcing[0];
  const auto rms = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::sqrt((a.squaredNorm() + b.squaredNorm()) / 2.0);
  };
  prediction.e_inf_norm = rms(prediction.e_inf[0], prediction.e_inf[1]);
  // A constant phi shifts both phases by the same g phi, g = (I - Ac)^{-1} B_t.
  const Eigen::Vector2d g = (identity - closed_loop).inverse() * truth.B;
  prediction.phi_floor_m =
      -g.dot(prediction.e_inf[0] + prediction.e_inf[1]) / (2.0 * g.squaredNorm());
  prediction.e_min_norm = rms(prediction.e_inf[0] + g * prediction.phi_floor_m,
                              prediction.e_inf[1] + g * prediction.phi_floor_m);
  return prediction;
}

}  // namespace

void TemplatePlantConfig::Validate() const {
  ValidateLip("truth", truth);
  ValidateXi("xi_sagittal_m_mps", xi_sagittal_m_mps);
  ValidateXi("xi_frontal_m_mps", xi_frontal_m_mps);
  RequireInRange("noise_std", noise_std, 0.0, 1.0, "m and m/s");
}

TemplatePlant::TemplatePlant(const TemplatePlantConfig& config)
    : config_(config), map_(StepToStepMap(config.truth)), normal_(0.0, 1.0) {
  config_.Validate();
}

Eigen::Vector2d TemplatePlant::Step(Plane plane, const Eigen::Vector2d& x_pre, double u_m,
                                    std::mt19937_64* noise) {
  const Eigen::Vector2d& xi =
      plane == Plane::kSagittal ? config_.xi_sagittal_m_mps : config_.xi_frontal_m_mps;
  Eigen::Vector2d next = map_.A * x_pre + map_.B * u_m + xi;
  if (config_.noise_std > 0.0) {
    if (noise == nullptr) {
      throw std::invalid_argument("TemplatePlant::Step: noise is configured but no engine given");
    }
    // Drawn in a fixed order (position, then velocity) so that a seed fixes the run.
    const double noise_p = normal_(*noise);
    const double noise_v = normal_(*noise);
    next += config_.noise_std * Eigen::Vector2d(noise_p, noise_v);
  }
  return next;
}

void ClosedLoopConfig::Validate() const {
  ValidateLip("model", model);
  ValidateLip("truth", truth);
  RequireInRange("vd_x_mps", vd_x_mps, -3.0, 3.0, "m/s");
  RequireInRange("vd_y_mps", vd_y_mps, -3.0, 3.0, "m/s");
  RequireInRange("width_m", width_m, 0.0, 1.0, "m");
  ValidateXi("xi_sagittal_m_mps", xi_sagittal_m_mps);
  ValidateXi("xi_frontal_m_mps", xi_frontal_m_mps);
  RequireInRange("noise_std", noise_std, 0.0, 1.0, "m and m/s");
  RequireInRange("steps", steps, 1, 1000000, "steps");
  ValidateXi("initial_error_sagittal", initial_error_sagittal);
  ValidateXi("initial_error_frontal", initial_error_frontal);
}

PlanePrediction PredictSagittal(const ClosedLoopConfig& config) {
  const SagittalFootstepLaw law = SagittalFootstepLaw::Make(config.model, config.vd_x_mps);
  return Predict(config, SagittalTargets(law), law.K, config.xi_sagittal_m_mps);
}

PlanePrediction PredictFrontal(const ClosedLoopConfig& config) {
  const FrontalFootstepLaw law =
      FrontalFootstepLaw::Make(config.model, config.vd_y_mps, config.width_m);
  return Predict(config, FrontalTargets(law, config.first_stance), law.K, config.xi_frontal_m_mps);
}

ClosedLoopResult RunClosedLoop(const ClosedLoopConfig& config, StepCorrection* sagittal,
                               StepCorrection* frontal, std::mt19937_64* noise) {
  config.Validate();
  if (config.noise_std > 0.0 && noise == nullptr) {
    throw std::invalid_argument("RunClosedLoop: noise_std > 0 needs a noise engine");
  }
  TemplatePlant plant(TemplatePlantConfig{config.truth, config.xi_sagittal_m_mps,
                                          config.xi_frontal_m_mps, config.noise_std});
  const SagittalFootstepLaw sagittal_law = SagittalFootstepLaw::Make(config.model, config.vd_x_mps);
  const FrontalFootstepLaw frontal_law =
      FrontalFootstepLaw::Make(config.model, config.vd_y_mps, config.width_m);
  // The controller only knows its model, so it learns along the model's sensitivity.
  const StepToStep model_map = StepToStepMap(config.model);
  const auto sensitivity = [&](const Eigen::RowVector2d& K) -> Eigen::Vector2d {
    return config.gradient == Gradient::kOneStep ? model_map.B
                                                 : SteadyStateSensitivity(model_map, K);
  };
  const Eigen::Vector2d sagittal_sensitivity = sensitivity(sagittal_law.K);
  const Eigen::Vector2d frontal_sensitivity = sensitivity(frontal_law.K);

  ClosedLoopResult result;
  result.sagittal = PredictSagittal(config);
  result.frontal = PredictFrontal(config);
  const auto steps = static_cast<std::size_t>(config.steps);
  result.sagittal_errors.reserve(steps);
  result.frontal_errors.reserve(steps);
  result.sagittal_phi_m.reserve(steps);
  result.frontal_phi_m.reserve(steps);

  Side stance = config.first_stance;
  Eigen::Vector2d x = sagittal_law.x_star + config.initial_error_sagittal;
  Eigen::Vector2d y = frontal_law.Target(stance) + config.initial_error_frontal;
  for (std::size_t k = 0; k < steps; ++k) {
    const double phi_x =
        sagittal != nullptr ? sagittal->Correct(x, config.vd_x_mps, config.vd_y_mps) : 0.0;
    const double phi_y =
        frontal != nullptr ? frontal->Correct(y, config.vd_x_mps, config.vd_y_mps) : 0.0;
    const double u_x = sagittal_law.Placement(x, phi_x);
    const double u_y = frontal_law.Placement(y, stance, phi_y);
    // Sagittal noise is drawn before frontal noise, every step: a fixed order for a seed.
    x = plant.Step(Plane::kSagittal, x, u_x, noise);
    y = plant.Step(Plane::kFrontal, y, u_y, noise);
    stance = Other(stance);
    const Eigen::Vector2d e_x = sagittal_law.Error(x);
    const Eigen::Vector2d e_y = frontal_law.Error(y, stance);
    if (sagittal != nullptr) sagittal->Learn(e_x, sagittal_sensitivity);
    if (frontal != nullptr) frontal->Learn(e_y, frontal_sensitivity);
    result.sagittal_errors.push_back(e_x);
    result.frontal_errors.push_back(e_y);
    result.sagittal_phi_m.push_back(phi_x);
    result.frontal_phi_m.push_back(phi_y);
  }
  return result;
}

double FinalErrorNorm(const std::vector<Eigen::Vector2d>& errors, int window) {
  if (errors.empty()) return std::nan("");
  const std::size_t count = std::min(errors.size(), static_cast<std::size_t>(std::max(window, 1)));
  double sum_squares = 0.0;
  for (std::size_t i = errors.size() - count; i < errors.size(); ++i) {
    sum_squares += errors[i].squaredNorm();
  }
  return std::sqrt(sum_squares / static_cast<double>(count));
}

int StepsToStayBelow(const std::vector<Eigen::Vector2d>& errors, double threshold) {
  std::size_t steps = errors.size();
  while (steps > 0 && errors[steps - 1].norm() <= threshold) --steps;
  if (steps == errors.size()) return -1;
  return static_cast<int>(steps) + 1;
}

}  // namespace lipwalk::lip
