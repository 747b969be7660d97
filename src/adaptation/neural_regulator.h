#pragma once
// The neural adaptive regulator: a feed-forward correction phi added to the footstep law
// u = u* + K (x - x*) + phi, learned online from the error the LIP template leaves.
//
//   phi = clamp(W^T h, -phi_max, phi_max),   h = tanh(V^T z),   z = [x_k; vd_x; vd_y; 1] scaled
//
// V (input weights) is drawn ONCE from a seeded normal distribution and stays fixed; W (output
// weights) starts at zero (no correction until something is learned) and is learned online.
// Departures from the paper, and why:
// - The output is linear and clamped, not a sigmoid: a sigmoid output forbids negative
//   corrections. The clamp bounds what a bad estimate can do to a footstep.
// - The update is a normalized gradient step on |e_{k+1}|^2 (NLMS):
//     W <- W - gamma * h_k * 2 s^T e_{k+1} / (|s|^2 (|h_k|^2 + eps)),   s = d e / d phi,
//   with s the one-step sensitivity B (the notes' rule) or the steady-state one
//   (I - A - B K)^{-1} B, whose fixed point is the floor e_min (see lip::Gradient).
//   Without normalization the stable gamma depends on B and on |h| (the notes saw the plain rule
//   diverge at gamma = 1e-2 on the template); normalized, gamma is the fraction of the one-step
//   least-squares correction taken per step, independent of the LIP's z0 and T and of the number
//   of hidden units.
// - W is kept inside |W| <= output_weight_norm_max, and a step that would push an already
//   saturated output further out is skipped (anti-windup), so W stays bounded under noise.
//
// Real-time use: Evaluate is const and allocation-free (fixed max-size Eigen types), cheap enough
// for every 1 ms tick; Learn is called once per step and does not allocate either.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <random>

#include "common/settings.h"
#include "lip/template_plant.h"

namespace lipwalk::adaptation {

inline constexpr int kMaxHiddenUnits = 64;
inline constexpr int kInputSize = 5;  // p, v, vd_x, vd_y, bias

// The learning-rate range that is documented, validated and tested never to diverge (the tests
// sweep it end to end, with and without noise). With the normalized step, gamma = 0.5 takes the
// whole one-step least-squares correction at once. The margin: on the template plant with the
// deadbeat gain, the same rule on a single constant phi still converges at gamma = 0.75 and
// oscillates without bound at gamma = 1 (the clamp would then hold phi at +-phi_max).
inline constexpr double kMinLearningRate = 0.0;
inline constexpr double kMaxLearningRate = 0.5;

struct RegulatorConfig {
  // Hidden tanh units, [1, kMaxHiddenUnits].
  int hidden_units = 24;
  // gamma, dimensionless, [kMinLearningRate, kMaxLearningRate]; 0 freezes W (no learning).
  double learning_rate = 0.2;
  // Bound on |phi| [m], (0, 0.5]: a correction larger than a few centimetres is a model failure,
  // not a residual.
  double phi_max_m = 0.05;
  // Typical magnitudes that bring each input to order one before V, each in (0, 10].
  double position_scale_m = 0.2;    // pre-impact CoM position relative to the stance foot
  double velocity_scale_mps = 0.5;  // pre-impact CoM velocity
  double command_scale_mps = 0.5;   // commanded vd_x, vd_y
  // Standard deviation of the entries of V, (0, 10]. About 1/sqrt(kInputSize) keeps the hidden
  // units out of saturation for order-one inputs, so that h still depends on the state.
  double input_weight_std = 0.5;
  // Bound on |W| [m], (0, 100].
  double output_weight_norm_max = 1.0;

  // Seed of the engine the runner hands the controller to draw V (the regulator never draws).
  std::uint64_t seed = 7;

  // Throws lipwalk::InputError naming the field, its value and the allowed range.
  void Validate() const;

  template <class Fields>
  static void Describe(Fields& f) {
    using S = RegulatorConfig;
    using settings::Closed;
    using settings::OpenClosed;
    f.Int("hidden_units", &S::hidden_units, 1, kMaxHiddenUnits, "neurons in the hidden layer");
    f.Number("learning_rate", &S::learning_rate, Closed(kMinLearningRate, kMaxLearningRate),
             "normalized learning rate: fraction of the one-step least-squares correction");
    f.Number("output_limit_m", &S::phi_max_m, OpenClosed(0.0, 0.5),
             "bound on the footstep correction |phi|");
    f.Number("position_scale_m", &S::position_scale_m, OpenClosed(0.0, 10.0),
             "input scale of the pre-impact position");
    f.Number("velocity_scale_mps", &S::velocity_scale_mps, OpenClosed(0.0, 10.0),
             "input scale of the pre-impact velocity");
    f.Number("command_scale_mps", &S::command_scale_mps, OpenClosed(0.0, 10.0),
             "input scale of the commanded velocity");
    f.Number("input_weight_std", &S::input_weight_std, OpenClosed(0.0, 10.0),
             "standard deviation of the fixed input weights V");
    f.Number("output_weight_norm_max", &S::output_weight_norm_max, OpenClosed(0.0, 100.0),
             "bound on |W|");
    f.Int("seed", &S::seed, 0, std::numeric_limits<std::uint64_t>::max(),
          "draws the fixed input weights V");
  }
};

struct Input {
  Eigen::Vector2d x_pre;  // predicted pre-impact LIP state (p_m, v_mps) of the current step
  double vd_x_mps;
  double vd_y_mps;
};

using Hidden = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxHiddenUnits, 1>;
using InputWeights =
    Eigen::Matrix<double, Eigen::Dynamic, kInputSize, 0, kMaxHiddenUnits, kInputSize>;

struct Output {
  double phi_m = 0.0;            // the clamped correction to add to u
  double phi_unclamped_m = 0.0;  // W^T h before the clamp
  Hidden hidden;                 // h: keep the one used for the step's placement to Learn from it
};

class NeuralRegulator {
 public:
  // Validates the config and draws V from `rng` (hidden unit by hidden unit, inputs in the order
  // of Input). The engine is only used here.
  NeuralRegulator(const RegulatorConfig& config, std::mt19937_64& rng);

  // phi for the current predicted pre-impact state. A non-finite input gives phi = 0: no
  // correction is better than a NaN footstep.
  Output Evaluate(const Input& input) const;

  // One normalized gradient step, once the pre-impact error e_{k+1} that followed placement u_k
  // is known (at the end of the step after the foot placed with u_k landed). h_used is
  // Output::hidden of the evaluation whose phi went into u_k: in the walking controller, the
  // last tick before that touchdown, kept for one step.
  // de_dphi is the sensitivity of e to phi: the LIP's B (one-step, as in the notes) or
  // lip::SteadyStateSensitivity (what the template runner uses by default, see lip::Gradient).
  // Non-finite arguments or a zero sensitivity leave W unchanged.
  void Learn(const Hidden& h_used, const Eigen::Vector2d& e_next, const Eigen::Vector2d& de_dphi);

  // Forgets what was learned (W = 0); V stays as drawn.
  void Reset();

  const RegulatorConfig& config() const { return config_; }
  const InputWeights& input_weights() const { return input_weights_; }  // V^T, one row a unit
  const Hidden& output_weights() const { return output_weights_; }      // W

 private:
  RegulatorConfig config_;
  Eigen::Matrix<double, kInputSize, 1> input_scale_;
  InputWeights input_weights_;
  Hidden output_weights_;
};

// The regulator as a lip::StepCorrection for the template runner: it keeps the hidden
// activations of the last placement until the error of that step arrives.
class NeuralStepCorrection final : public lip::StepCorrection {
 public:
  NeuralStepCorrection(const RegulatorConfig& config, std::mt19937_64& rng);

  double Correct(const Eigen::Vector2d& x_pre, double vd_x_mps, double vd_y_mps) override;
  void Learn(const Eigen::Vector2d& e_next, const Eigen::Vector2d& de_dphi) override;

  const NeuralRegulator& regulator() const { return regulator_; }

 private:
  NeuralRegulator regulator_;
  Output last_;
};

}  // namespace lipwalk::adaptation
