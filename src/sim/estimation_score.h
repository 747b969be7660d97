#pragma once
// How well the onboard estimator did, against the simulator's truth: a loop part after the step
// that compares the onboard estimate with the true state at the estimate's own time stamp (the
// reading may be latency_ticks old), and the estimated foot contacts with the true ones. Only
// the runner sees the truth; the controller never does (unless `estimator: truth`).
//
// Contact timing: a true touchdown is a foot touching after at least kContactGapS out of
// contact, a true liftoff one leaving for at least kContactGapS (a landing foot bounces for a few
// milliseconds: those re-contacts are one touchdown). Each is matched to the nearest estimated
// event of the same foot and kind within kContactMatchS; the rest are counted as missed.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "sim/walk_loop.h"

namespace lipwalk::sim {

inline constexpr double kContactGapS = 0.02;
inline constexpr double kContactMatchS = 0.1;

struct ContactTiming {
  int events = 0;              // true events
  int matched = 0;             // with an estimated event within kContactMatchS
  double mean_error_ms = 0.0;  // mean of the signed error, estimate - truth
  double mean_abs_error_ms = 0.0;
  double worst_abs_error_ms = 0.0;
};

struct EstimationResult {
  long samples = 0;
  double velocity_rmse_mps = 0.0;             // 3D, onboard estimate
  double horizontal_velocity_rmse_mps = 0.0;  // x, y
  double used_velocity_rmse_mps = 0.0;        // the estimate the controller walked on
  // The stance legs' raw odometry (before the filter), over the ticks it had a foot.
  double odometry_velocity_rmse_mps = 0.0;
  long odometry_measurements = 0;     // feet's odometry offered to the filter (one per foot a tick)
  long odometry_rejections = 0;       // of them, dropped by its gate
  double position_drift_m = 0.0;      // horizontal error at the end
  double max_position_drift_m = 0.0;  // its largest over the run
  double vertical_drift_m = 0.0;      // at the end
  double distance_walked_m = 0.0;     // the true path's horizontal length
  ContactTiming touchdown;
  ContactTiming liftoff;
};

class EstimationScore final : public LoopPart {
 public:
  // Room for kEdgesPerSecond contact edges per foot over `duration_s` is reserved up front, so
  // that a walk's ticks do not allocate.
  static constexpr double kEdgesPerSecond = 50.0;
  EstimationScore(const BaseState& initial, double duration_s);
  void AfterTick(const TickContext& tick) override;
  EstimationResult Result() const;

 private:
  const BaseState* TruthAt(double time_s) const;

  std::array<BaseState, 64> truth_{};  // the true states of the last ticks, by time
  long truth_count_ = 0;
  double velocity_sq_sum_ = 0.0;
  double horizontal_sq_sum_ = 0.0;
  double used_sq_sum_ = 0.0;
  double odometry_sq_sum_ = 0.0;
  long odometry_samples_ = 0;
  long odometry_measurements_ = 0;
  long odometry_rejections_ = 0;
  long samples_ = 0;
  Eigen::Vector3d offset_W_ = Eigen::Vector3d::Zero();  // estimate - truth at the first sample
  Eigen::Vector3d last_error_W_ = Eigen::Vector3d::Zero();
  double max_drift_m_ = 0.0;
  double distance_m_ = 0.0;
  // Contact edges per foot: time and kind (true: touchdown), the truth's and the estimate's.
  struct Edge {
    double t_s;
    bool touchdown;
  };
  std::array<std::vector<Edge>, 2> true_edges_;
  std::array<std::vector<Edge>, 2> estimated_edges_;
  std::array<bool, 2> true_contact_{true, true};
  std::array<bool, 2> estimated_contact_{true, true};
};

}  // namespace lipwalk::sim
