#pragma once
// The LIP step-to-step plant with an injected model mismatch, and a closed-loop runner that walks
// it with the footstep laws for N steps in both planes. This is where the template's claims are
// checked: deadbeat convergence, the persistent error e_inf a mismatch leaves, and how far a
// learned correction brings it down.
//
// The plant: x_{k+1} = A_true x_k + B_true u_k + xi + noise_k, per plane, where A_true, B_true
// come from the plant's own (possibly different) z0 and step time, xi is a constant mismatch and
// noise_k is seeded Gaussian noise.

#include <Eigen/Core>
#include <algorithm>
#include <random>
#include <vector>

#include "lip/footstep_controller.h"
#include "lip/lip_model.h"

namespace lipwalk::lip {

enum class Plane { kSagittal, kFrontal };

// A per-step correction phi added to the footstep law, learned from the error that follows.
// The neural regulator (adaptation stage, downstream of this one) implements it; this stage only
// sees the interface, so the runner can close the loop without depending on it.
class StepCorrection {
 public:
  virtual ~StepCorrection() = default;
  // The correction [m] for the step whose predicted pre-impact state is x_pre.
  virtual double Correct(const Eigen::Vector2d& x_pre, double vd_x_mps, double vd_y_mps) = 0;
  // After that step: the next pre-impact error and its sensitivity to the correction.
  virtual void Learn(const Eigen::Vector2d& e_next, const Eigen::Vector2d& de_dphi) = 0;
};

struct TemplatePlantConfig {
  LipParams truth;  // the plant's real z0, T, g
  Eigen::Vector2d xi_sagittal_m_mps = Eigen::Vector2d::Zero();
  Eigen::Vector2d xi_frontal_m_mps = Eigen::Vector2d::Zero();
  double noise_std = 0.0;  // per-step Gaussian noise std on each component of xi [m and m/s]

  // Throws lipwalk::InputError naming the field and its allowed range.
  void Validate() const;
};

class TemplatePlant {
 public:
  explicit TemplatePlant(const TemplatePlantConfig& config);

  // The next pre-impact state of `plane` after the foot is placed at u_m. `noise` may be null
  // only when the configured noise is zero.
  Eigen::Vector2d Step(Plane plane, const Eigen::Vector2d& x_pre, double u_m,
                       std::mt19937_64* noise);

  const StepToStep& TrueMap() const { return map_; }

 private:
  TemplatePlantConfig config_;
  StepToStep map_;
  std::normal_distribution<double> normal_;
};

// Which gradient the correction learns along: the one-step sensitivity d e_{k+1} / d phi_k = B
// (the rule as written in the notes), or the steady-state one (I - A - B K)^{-1} B. The one-step
// rule's fixed point is B^T e = 0, which is not the smallest error when the closed loop carries
// phi into later steps (with the sagittal-type mismatch xi = (0.03, 0) it ends above e_inf); the
// steady-state rule's fixed point is the least-squares floor e_min itself.
enum class Gradient { kOneStep, kSteadyState };

struct ClosedLoopConfig {
  LipParams model{0.95, 0.3};  // what the controller believes
  LipParams truth{0.95, 0.3};  // what the plant does
  double vd_x_mps = 0.0;
  double vd_y_mps = 0.0;
  double width_m = 0.22;
  Eigen::Vector2d xi_sagittal_m_mps = Eigen::Vector2d::Zero();
  Eigen::Vector2d xi_frontal_m_mps = Eigen::Vector2d::Zero();
  double noise_std = 0.0;
  int steps = 200;
  Side first_stance = Side::kLeft;
  // Error of the state the walk starts from, relative to the first step's target.
  Eigen::Vector2d initial_error_sagittal = Eigen::Vector2d::Zero();
  Eigen::Vector2d initial_error_frontal = Eigen::Vector2d::Zero();
  Gradient gradient = Gradient::kSteadyState;

  void Validate() const;  // throws lipwalk::InputError
};

// What the LIP predicts for one plane without correction, and the best a constant correction
// can do. Steady states are two-step periodic in general (the frontal targets alternate and a
// plant with a different z0 or T treats the two sides differently); norms are RMS over the two
// phases, which for a constant xi on the exact model is simply |(I + A + B K) xi|.
struct PlanePrediction {
  bool stable = false;       // A_true + B_true K Schur stable; otherwise no steady state
  Eigen::Vector2d e_inf[2];  // steady-state error at phase 0 (first step) and phase 1
  double e_inf_norm = 0.0;
  double phi_floor_m = 0.0;  // the best constant correction
  double e_min_norm = 0.0;   // the error it leaves
  // The adaptation target: e_min + 10 % of (|e_inf| - e_min), and never below 1e-12 so that a
  // plane without mismatch is not judged on rounding.
  double AdaptedTarget() const {
    return std::max(e_min_norm + 0.1 * (e_inf_norm - e_min_norm), 1e-12);
  }
};

PlanePrediction PredictSagittal(const ClosedLoopConfig& config);
PlanePrediction PredictFrontal(const ClosedLoopConfig& config);

struct ClosedLoopResult {
  // errors[k] = e_{k+1}, the pre-impact error at the end of step k + 1, k = 0 .. steps - 1.
  std::vector<Eigen::Vector2d> sagittal_errors;
  std::vector<Eigen::Vector2d> frontal_errors;
  std::vector<double> sagittal_phi_m;  // correction used on each step
  std::vector<double> frontal_phi_m;
  PlanePrediction sagittal;
  PlanePrediction frontal;
};

// Walks `config.steps` steps of both planes. A null correction means none on that plane; `noise`
// may be null only when config.noise_std is zero.
ClosedLoopResult RunClosedLoop(const ClosedLoopConfig& config, StepCorrection* sagittal,
                               StepCorrection* frontal, std::mt19937_64* noise);

// RMS of the error norms over the last `window` steps (all of them if fewer).
double FinalErrorNorm(const std::vector<Eigen::Vector2d>& errors, int window);

// The number of steps after which every error norm stays <= threshold, or -1 if the last one
// does not.
int StepsToStayBelow(const std::vector<Eigen::Vector2d>& errors, double threshold);

}  // namespace lipwalk::lip
