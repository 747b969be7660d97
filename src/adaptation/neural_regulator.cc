#include "adaptation/neural_regulator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/error.h"

namespace lipwalk::adaptation {
namespace {

// Keeps the normalized step finite when every hidden unit is near zero; small against |h|^2,
// which is of order hidden_units / 3 for unsaturated tanh units.
constexpr double kHiddenNormFloor = 1e-6;

void RequireInRange(const char* field, double value, double lo, double hi, const char* unit) {
  if (!(value >= lo && value <= hi)) {  // written so that NaN fails too
    std::ostringstream message;
    message << "regulator." << field << " = " << value << " is out of range: must be in [" << lo
            << ", " << hi << "]" << (unit[0] != '\0' ? " " : "") << unit;
    throw InputError(message.str());
  }
}

void RequirePositive(const char* field, double value, double hi, const char* unit) {
  if (!(value > 0.0 && value <= hi)) {
    std::ostringstream message;
    message << "regulator." << field << " = " << value << " is out of range: must be in (0, " << hi
            << "] " << unit;
    throw InputError(message.str());
  }
}

}  // namespace

void RegulatorConfig::Validate() const {
  RequireInRange("hidden_units", hidden_units, 1, kMaxHiddenUnits, "");
  RequireInRange("learning_rate", learning_rate, kMinLearningRate, kMaxLearningRate, "");
  RequirePositive("phi_max_m", phi_max_m, 0.5, "m");
  RequirePositive("position_scale_m", position_scale_m, 10.0, "m");
  RequirePositive("velocity_scale_mps", velocity_scale_mps, 10.0, "m/s");
  RequirePositive("command_scale_mps", command_scale_mps, 10.0, "m/s");
  RequirePositive("input_weight_std", input_weight_std, 10.0, "");
  RequirePositive("output_weight_norm_max", output_weight_norm_max, 100.0, "m");
}

NeuralRegulator::NeuralRegulator(const RegulatorConfig& config, std::mt19937_64& rng)
    : config_(config) {
  config_.Validate();
  input_scale_ << 1.0 / config_.position_scale_m, 1.0 / config_.velocity_scale_mps,
      1.0 / config_.command_scale_mps, 1.0 / config_.command_scale_mps, 1.0;
  input_weights_.resize(config_.hidden_units, kInputSize);
  std::normal_distribution<double> normal(0.0, config_.input_weight_std);
  for (int unit = 0; unit < config_.hidden_units; ++unit) {
    for (int input = 0; input < kInputSize; ++input) input_weights_(unit, input) = normal(rng);
  }
  output_weights_.setZero(config_.hidden_units);
}

Output NeuralRegulator::Evaluate(const Input& input) const {
  Eigen::Matrix<double, kInputSize, 1> z;
  z << input.x_pre, input.vd_x_mps, input.vd_y_mps, 1.0;
  Output output;
  if (!z.allFinite()) {
    output.hidden.setZero(config_.hidden_units);
    output.phi_m = output.phi_unclamped_m = 0.0;
    return output;
  }
  output.hidden = (input_weights_ * z.cwiseProduct(input_scale_)).array().tanh().matrix();
  output.phi_unclamped_m = output_weights_.dot(output.hidden);
  output.phi_m = std::clamp(output.phi_unclamped_m, -config_.phi_max_m, config_.phi_max_m);
  return output;
}

void NeuralRegulator::Learn(const Hidden& h_used, const Eigen::Vector2d& e_next,
                            const Eigen::Vector2d& de_dphi) {
  if (h_used.size() != config_.hidden_units) {
    throw std::invalid_argument("NeuralRegulator::Learn: hidden activations of the wrong size");
  }
  const double sensitivity_sq = de_dphi.squaredNorm();
  if (!(h_used.allFinite() && e_next.allFinite() && std::isfinite(sensitivity_sq)) ||
      sensitivity_sq == 0.0) {
    return;
  }
  // d|e|^2 / d phi = 2 s^T e; normalized so that gamma is the fraction of the one-step
  // least-squares correction -s^T e / |s|^2 taken on the input h_used.
  const double gradient = 2.0 * de_dphi.dot(e_next);
  const double step = -config_.learning_rate * gradient /
                      (sensitivity_sq * (h_used.squaredNorm() + kHiddenNormFloor));
  const double phi_used = output_weights_.dot(h_used);
  const double phi_change = step * h_used.squaredNorm();
  const bool pushes_saturated_output_out =
      std::abs(phi_used) >= config_.phi_max_m && phi_change * phi_used > 0.0;
  if (pushes_saturated_output_out) return;
  output_weights_ += step * h_used;
  const double norm = output_weights_.norm();
  if (norm > config_.output_weight_norm_max) {
    output_weights_ *= config_.output_weight_norm_max / norm;
  }
}

void NeuralRegulator::Reset() { output_weights_.setZero(config_.hidden_units); }

NeuralStepCorrection::NeuralStepCorrection(const RegulatorConfig& config, std::mt19937_64& rng)
    : regulator_(config, rng) {}

double NeuralStepCorrection::Correct(const Eigen::Vector2d& x_pre, double vd_x_mps,
                                     double vd_y_mps) {
  last_ = regulator_.Evaluate(Input{x_pre, vd_x_mps, vd_y_mps});
  return last_.phi_m;
}

void NeuralStepCorrection::Learn(const Eigen::Vector2d& e_next, const Eigen::Vector2d& de_dphi) {
  if (last_.hidden.size() == 0) return;  // nothing placed yet, nothing to learn from
  regulator_.Learn(last_.hidden, e_next, de_dphi);
}

}  // namespace lipwalk::adaptation
