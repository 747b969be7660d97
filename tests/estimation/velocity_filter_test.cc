// The velocity filter by property: a delayed velocity measurement compared with the velocity of
// its own time leaves no lag error where comparing it with the present one does; a constant
// delayed measurement is converged to without overshoot (a correction is not counted twice); the
// gate drops an outlier and changes nothing, and opens again as the prediction's covariance grows.

#include "estimation/velocity_filter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lipwalk::estimation {
namespace {

constexpr double kDt = 0.001;
const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

// The specific force of a body (R = I) accelerating at a_W.
Eigen::Vector3d SpecificForce(const Eigen::Vector3d& a_W) { return a_W - kGravity; }

EstimatorSettings Settings() {
  EstimatorSettings settings;
  settings.accelerometer_bias_initial_mps2 = 0.0;  // an exact accelerometer, known to be exact
  settings.accelerometer_bias_walk_mps2_per_sqrt_s = 0.0;
  return settings;
}

// RMS error of the filter over the last 3 s of 5 s of v_x = A sin(w t), measured every tick as
// it was delay_s ago, the filter told the measurement is assumed_delay_s old.
double LagRmsError(double delay_s, double assumed_delay_s) {
  const double amplitude = 0.3;
  const double w = 2.0 * M_PI * 2.0;
  VelocityFilter filter(Settings(), kGravity);
  filter.Reset(Eigen::Vector3d::Zero());
  double sum = 0.0;
  int n = 0;
  for (int k = 1; k <= 5000; ++k) {
    const double t = k * kDt;
    // The mean acceleration over the tick: the prediction then lands on v(t) exactly.
    const double a = amplitude * (std::sin(w * t) - std::sin(w * (t - kDt))) / kDt;
    filter.Predict(Eigen::Matrix3d::Identity(), SpecificForce(Eigen::Vector3d(a, 0.0, 0.0)), kDt);
    const Eigen::Vector3d measured(amplitude * std::sin(w * (t - delay_s)), 0.0, 0.0);
    EXPECT_TRUE(filter.Correct(measured, 0.05, assumed_delay_s));
    if (t > 2.0) {
      const double error = filter.velocity_W().x() - amplitude * std::sin(w * t);
      sum += error * error;
      ++n;
    }
  }
  return std::sqrt(sum / n);
}

TEST(VelocityFilterTest, ADelayedMeasurementIsComparedWithThePastVelocity) {
  const double delay_s = 0.0015;  // between two ticks: the history is interpolated
  const double ignored = LagRmsError(delay_s, 0.0);
  const double compensated = LagRmsError(delay_s, delay_s);
  EXPECT_GT(ignored, 1e-3);  // the lag error the compensation exists for
  EXPECT_LT(compensated, 0.05 * ignored) << "ignored " << ignored;
  EXPECT_NEAR(LagRmsError(0.0, 0.0), 0.0, 1e-6);  // no delay, nothing to compensate
}

TEST(VelocityFilterTest, AConstantDelayedMeasurementIsReachedWithoutOvershoot) {
  // Had a correction not been carried into the kept velocities, each of the next delay/dt
  // innovations would see it again and the estimate would overshoot.
  VelocityFilter filter(Settings(), kGravity);
  filter.Reset(Eigen::Vector3d::Zero());
  const Eigen::Vector3d measured(0.2, -0.1, 0.0);
  double largest_x = 0.0;
  for (int k = 0; k < 20000; ++k) {
    filter.Predict(Eigen::Matrix3d::Identity(), SpecificForce(Eigen::Vector3d::Zero()), kDt);
    ASSERT_TRUE(filter.Correct(measured, 0.002, 0.008));  // a precise one: a large gain
    largest_x = std::max(largest_x, filter.velocity_W().x());
  }
  EXPECT_LE(largest_x, measured.x() + 1e-9);
  EXPECT_LT((filter.velocity_W() - measured).norm(), 1e-3);
}

TEST(VelocityFilterTest, TheGateDropsAnOutlierAndOpensAsTheCovarianceGrows) {
  EstimatorSettings settings = Settings();
  VelocityFilter filter(settings, kGravity);
  filter.Reset(Eigen::Vector3d::Zero());
  const double gate = 16.3;
  const double sigma = 0.05;
  filter.Predict(Eigen::Matrix3d::Identity(), SpecificForce(Eigen::Vector3d::Zero()), kDt);
  const VelocityFilter before = filter;
  // 0.3 m/s off against an innovation std of about sigma: far outside the gate.
  EXPECT_FALSE(filter.Correct(Eigen::Vector3d(0.3, 0.0, 0.0), sigma, 0.0, gate));
  EXPECT_EQ(filter.velocity_W(), before.velocity_W());
  EXPECT_EQ(filter.covariance(), before.covariance());
  EXPECT_TRUE(filter.Correct(Eigen::Vector3d(0.02, 0.0, 0.0), sigma, 0.0, gate));
  EXPECT_GT(filter.velocity_W().x(), 0.0);
  // 100 s on the accelerometer alone: the velocity's variance grows (by the white noise density
  // squared per second) until the same offset is plausible again.
  for (int k = 0; k < 100000; ++k) {
    filter.Predict(Eigen::Matrix3d::Identity(), SpecificForce(Eigen::Vector3d::Zero()), kDt);
  }
  const double variance = filter.covariance()(0, 0);
  EXPECT_GT(variance, 0.01);
  EXPECT_LT(0.09 / (variance + sigma * sigma), gate);
  EXPECT_TRUE(filter.Correct(Eigen::Vector3d(0.3, 0.0, 0.0), sigma, 0.0, gate));
}

}  // namespace
}  // namespace lipwalk::estimation
