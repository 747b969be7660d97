#include "sim/estimation_score.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/walking_controller.h"

namespace lipwalk::sim {
namespace {

// The true edges without the bounces: a gap shorter than kContactGapS is no gap.
std::vector<double> TrueEvents(const std::vector<std::pair<double, bool>>& edges, bool touchdown,
                               double end_s) {
  std::vector<double> events;
  // Out-of-contact intervals [liftoff, touchdown) longer than the gap delimit the events.
  double out_since = -std::numeric_limits<double>::infinity();
  bool in_contact = true;
  double pending_liftoff = 0.0;
  for (const auto& [t, down] : edges) {
    if (!down && in_contact) {
      in_contact = false;
      out_since = t;
      pending_liftoff = t;
    } else if (down && !in_contact) {
      in_contact = true;
      if (t - out_since >= kContactGapS) {
        if (touchdown) events.push_back(t);
        if (!touchdown) events.push_back(pending_liftoff);
      }
    }
  }
  if (!in_contact && end_s - out_since >= kContactGapS && !touchdown) {
    events.push_back(pending_liftoff);
  }
  return events;
}

// The errors (estimate - truth, s) of the matched events; the unmatched are counted.
void Match(const std::vector<double>& truth, const std::vector<double>& estimated,
           std::vector<double>* errors, ContactTiming* timing) {
  for (double t : truth) {
    ++timing->events;
    double best = std::numeric_limits<double>::infinity();
    for (double e : estimated) {
      if (std::abs(e - t) < std::abs(best)) best = e - t;
    }
    if (std::abs(best) <= kContactMatchS) errors->push_back(best);
  }
}

void Summarize(const std::vector<double>& errors, ContactTiming* timing) {
  timing->matched = static_cast<int>(errors.size());
  if (errors.empty()) return;
  double sum = 0.0, abs_sum = 0.0;
  for (double e : errors) {
    sum += e;
    abs_sum += std::abs(e);
    timing->worst_abs_error_ms = std::max(timing->worst_abs_error_ms, 1e3 * std::abs(e));
  }
  timing->mean_error_ms = 1e3 * sum / errors.size();
  timing->mean_abs_error_ms = 1e3 * abs_sum / errors.size();
}

}  // namespace

EstimationScore::EstimationScore(const BaseState& initial, double duration_s) {
  truth_[0] = initial;
  truth_count_ = 1;
  const auto capacity = static_cast<std::size_t>(kEdgesPerSecond * std::max(duration_s, 1.0));
  for (int s = 0; s < 2; ++s) {
    true_edges_[s].reserve(capacity);
    estimated_edges_[s].reserve(capacity);
  }
}

const BaseState* EstimationScore::TruthAt(double time_s) const {
  const long n = std::min<long>(truth_count_, static_cast<long>(truth_.size()));
  for (long i = 0; i < n; ++i) {
    const BaseState& state = truth_[(truth_count_ - 1 - i) % truth_.size()];
    if (std::abs(state.time_s - time_s) < 1e-9) return &state;
  }
  return nullptr;
}

void EstimationScore::AfterTick(const TickContext& tick) {
  const estimation::StateEstimator& estimator = tick.controller->estimator();
  const estimation::StateEstimate& estimate = estimator.onboard();
  // Before the first valid measurement, or once damping ends the walk, there is nothing to score.
  const BaseState* truth = TruthAt(estimate.time_s);
  if (truth != nullptr && tick.controller->telemetry().mode != control::GaitMode::kDamping &&
      estimate.time_s > 0.0) {
    const Eigen::Vector3d velocity_error = estimate.linear_velocity_W - truth->linear_velocity_W;
    velocity_sq_sum_ += velocity_error.squaredNorm();
    horizontal_sq_sum_ += velocity_error.head<2>().squaredNorm();
    used_sq_sum_ += (estimator.used().linear_velocity_W - truth->linear_velocity_W).squaredNorm();
    odometry_measurements_ += estimator.odometry_feet();
    odometry_rejections_ = estimator.odometry_rejections();
    if (estimator.odometry_feet() > 0) {
      odometry_sq_sum_ +=
          (estimator.odometry_velocity_W() - truth->linear_velocity_W).squaredNorm();
      ++odometry_samples_;
    }
    const Eigen::Vector3d error_W = estimate.position_W - truth->position_W;
    if (samples_ == 0) offset_W_ = error_W;
    last_error_W_ = error_W - offset_W_;
    max_drift_m_ = std::max(max_drift_m_, last_error_W_.head<2>().norm());
    ++samples_;
    for (int s = 0; s < 2; ++s) {
      if (truth->foot_contact[s] != true_contact_[s]) {
        true_contact_[s] = truth->foot_contact[s];
        true_edges_[s].push_back({truth->time_s, true_contact_[s]});
      }
      if (estimate.contact[s] != estimated_contact_[s]) {
        estimated_contact_[s] = estimate.contact[s];
        estimated_edges_[s].push_back({estimate.time_s, estimated_contact_[s]});
      }
    }
  }
  const BaseState& previous = truth_[(truth_count_ - 1) % truth_.size()];
  distance_m_ += (tick.base.position_W - previous.position_W).head<2>().norm();
  truth_[truth_count_ % truth_.size()] = tick.base;
  ++truth_count_;
}

EstimationResult EstimationScore::Result() const {
  EstimationResult r;
  r.samples = samples_;
  if (samples_ > 0) {
    r.velocity_rmse_mps = std::sqrt(velocity_sq_sum_ / samples_);
    r.horizontal_velocity_rmse_mps = std::sqrt(horizontal_sq_sum_ / samples_);
    r.used_velocity_rmse_mps = std::sqrt(used_sq_sum_ / samples_);
  }
  if (odometry_samples_ > 0) {
    r.odometry_velocity_rmse_mps = std::sqrt(odometry_sq_sum_ / odometry_samples_);
  }
  r.odometry_measurements = odometry_measurements_;
  r.odometry_rejections = odometry_rejections_;
  r.position_drift_m = last_error_W_.head<2>().norm();
  r.max_position_drift_m = max_drift_m_;
  r.vertical_drift_m = last_error_W_.z();
  r.distance_walked_m = distance_m_;
  const double end_s = truth_[(truth_count_ - 1) % truth_.size()].time_s;
  std::vector<double> touchdown_errors, liftoff_errors;
  for (int s = 0; s < 2; ++s) {
    std::vector<std::pair<double, bool>> truth;
    for (const Edge& e : true_edges_[s]) truth.emplace_back(e.t_s, e.touchdown);
    std::vector<double> estimated_down, estimated_up;
    for (const Edge& e : estimated_edges_[s]) {
      (e.touchdown ? estimated_down : estimated_up).push_back(e.t_s);
    }
    Match(TrueEvents(truth, true, end_s), estimated_down, &touchdown_errors, &r.touchdown);
    Match(TrueEvents(truth, false, end_s), estimated_up, &liftoff_errors, &r.liftoff);
  }
  Summarize(touchdown_errors, &r.touchdown);
  Summarize(liftoff_errors, &r.liftoff);
  return r;
}

}  // namespace lipwalk::sim
