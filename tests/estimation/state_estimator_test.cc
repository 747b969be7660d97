// The onboard estimator by property: standing still reads zero velocity (and finds the
// accelerometer's bias), a pure rotation of the torso over pinned feet reads no translation, a
// known base trajectory is tracked (also on noisy joint rates, weighed by their noise), contact
// follows the leg load with its hysteresis, the truth kind needs an oracle, and an update allocates
// nothing.

#include "estimation/state_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "common/error.h"
#include "estimation_testing.h"

#include "../common/heap_counter.h"
#include "../common/mujoco_heap_hook.h"

namespace lipwalk::estimation {
namespace {

using testing::BasePose;
using testing::FeetPinnedReplay;
using testing::Model;

constexpr double kDt = 0.001;

BasePose AtRest(const FeetPinnedReplay& replay) {
  return BasePose{replay.start_position_W(), replay.start_orientation_W(), Eigen::Vector3d::Zero(),
                  Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
}

TEST(StateEstimatorTest, StandingStillReadsZeroVelocityAndItsStartingHeight) {
  FeetPinnedReplay replay;
  StateEstimator estimator(Model(), EstimatorKind::kOnboard, EstimatorSettings{}, nullptr);
  for (int k = 0; k < 2000; ++k) {
    const StateEstimate& e = estimator.Update(replay.At(k * kDt, AtRest(replay)));
    ASSERT_LT(e.linear_velocity_W.norm(), 1e-9) << k;
    ASSERT_TRUE(e.contact[0] && e.contact[1]) << k;
  }
  // The feet on the ground at z = 0: the base height is the keyframe's above its feet.
  const double feet_z = 0.5 * (replay.Foot(robot::Side::kLeft).position_W.z() +
                               replay.Foot(robot::Side::kRight).position_W.z());
  EXPECT_NEAR(estimator.onboard().position_W.z(), replay.start_position_W().z() - feet_z, 1e-9);
}

TEST(StateEstimatorTest, StandingStillWithANoisyBiasedAccelerometerStaysWithinItsCovariance) {
  FeetPinnedReplay replay;
  StateEstimator estimator(Model(), EstimatorKind::kOnboard, EstimatorSettings{}, nullptr);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Vector3d bias_B(0.15, -0.1, 0.08);
  const double noise = 0.05;
  const control::Measurement clean = replay.At(0.0, AtRest(replay));
  for (int k = 0; k < 8000; ++k) {
    control::Measurement m = clean;
    m.time_s = k * kDt;
    for (int i = 0; i < 3; ++i) m.imu_linear_acceleration_B(i) += bias_B(i) + noise * normal(rng);
    estimator.Update(m);
  }
  // Zero velocity within 4 sigma of the filter's own uncertainty; the bias found likewise.
  const VelocityFilter& filter = estimator.filter();
  for (int i = 0; i < 3; ++i) {
    const double sigma_v = std::sqrt(filter.covariance()(i, i));
    const double sigma_b = std::sqrt(filter.covariance()(3 + i, 3 + i));
    EXPECT_LT(std::abs(filter.velocity_W()(i)), 4.0 * sigma_v) << i;
    EXPECT_NEAR(filter.accelerometer_bias_B()(i), bias_B(i), 4.0 * sigma_b) << i;
    EXPECT_LT(sigma_b, 0.5 * std::abs(bias_B(i))) << "the bias is observable standing";
  }
}

// The torso pitches and rolls about its own origin over feet that stay put: the gyro and the
// leg joints see the rotation, the base does not translate.
TEST(StateEstimatorTest, APureRotationReadsNoTranslation) {
  FeetPinnedReplay replay;
  StateEstimator estimator(Model(), EstimatorKind::kOnboard, EstimatorSettings{}, nullptr);
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, 0.5).normalized();
  const double amplitude = 0.1, omega = 2.0 * M_PI * 1.0;
  double worst_velocity = 0.0, worst_foot_relative_speed = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * kDt;
    BasePose pose = AtRest(replay);
    const double angle = amplitude * std::sin(omega * t);
    pose.orientation_W = Eigen::AngleAxisd(angle, axis) * replay.start_orientation_W();
    pose.angular_velocity_W = amplitude * omega * std::cos(omega * t) * axis;
    const StateEstimate& e = estimator.Update(replay.At(t, pose));
    if (t < 0.5) continue;  // the filter's start
    worst_velocity = std::max(worst_velocity, e.linear_velocity_W.norm());
    const Eigen::Vector3d r = replay.SolePosition(robot::Side::kLeft) - pose.position_W;
    worst_foot_relative_speed =
        std::max(worst_foot_relative_speed, pose.angular_velocity_W.cross(r).norm());
    EXPECT_LT(Eigen::AngleAxisd(e.orientation_W * pose.orientation_W.conjugate()).angle(), 1e-9);
  }
  // The rotation moves the feet relative to the base at up to worst_foot_relative_speed; the
  // estimate must not take that for a translation (the joint rates are one-sided differences,
  // an O(dt) error).
  EXPECT_GT(worst_foot_relative_speed, 0.3);
  EXPECT_LT(worst_velocity, 0.02 * worst_foot_relative_speed);
}

// The base sways sideways and bobs over the pinned feet, starting at rest: x(t) = A (1 - cos(w t))
// per axis.
const Eigen::Vector3d kSwayAmplitude_m(0.02, 0.05, 0.02);
BasePose Sway(const FeetPinnedReplay& replay, double t) {
  const Eigen::Vector3d omega(2.0 * M_PI * 0.7, 2.0 * M_PI * 1.0, 2.0 * M_PI * 1.3);
  BasePose pose = AtRest(replay);
  for (int i = 0; i < 3; ++i) {
    const double a = kSwayAmplitude_m(i), w = omega(i);
    pose.position_W(i) += a * (1.0 - std::cos(w * t));
    pose.velocity_W(i) = a * w * std::sin(w * t);
    pose.acceleration_W(i) = a * w * w * std::cos(w * t);
  }
  return pose;
}

// The estimate tracks the sway's velocity and position.
TEST(StateEstimatorTest, AKnownTrajectoryIsTracked) {
  FeetPinnedReplay replay;
  StateEstimator estimator(Model(), EstimatorKind::kOnboard, EstimatorSettings{}, nullptr);
  double error_sq = 0.0, speed_sq = 0.0;
  Eigen::Vector3d position_offset = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4000; ++k) {
    const double t = k * kDt;
    const BasePose pose = Sway(replay, t);
    const StateEstimate& e = estimator.Update(replay.At(t, pose));
    if (k == 0) position_offset = e.position_W - pose.position_W;
    error_sq += (e.linear_velocity_W - pose.velocity_W).squaredNorm();
    speed_sq += pose.velocity_W.squaredNorm();
    if (k == 3999) {
      EXPECT_LT((e.position_W - position_offset - pose.position_W).norm(),
                0.05 * kSwayAmplitude_m.norm());
    }
  }
  EXPECT_LT(std::sqrt(error_sq / speed_sq), 0.02) << "relative velocity RMSE";
}

// Joint rates as noisy as 1e-3 rad encoders differentiated at 1 kHz give (0.6 rad/s): an
// estimator told that noise weighs the legs' odometry by it and tracks the swaying base several
// times better than one that takes the rates as exact.
double SwayVelocityRmse(double assumed_rate_noise_radps, double rate_noise_radps) {
  FeetPinnedReplay replay;
  EstimatorSettings settings;
  settings.joint_rate_noise_radps = assumed_rate_noise_radps;
  // The contact estimate differentiates the rates: at the default 5 ms low pass this noise
  // flickers it over the pinned feet, which is not what is compared here.
  settings.joint_acceleration_filter_s = 0.05;
  StateEstimator estimator(Model(), EstimatorKind::kOnboard, settings, nullptr);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, rate_noise_radps);
  double error_sq = 0.0;
  int samples = 0;
  for (int k = 0; k < 4000; ++k) {
    const double t = k * kDt;
    const BasePose pose = Sway(replay, t);
    control::Measurement m = replay.At(t, pose);
    for (int a = 0; a < control::kActuatorCount; ++a) m.joint_velocity_radps(a) += normal(rng);
    const StateEstimate& e = estimator.Update(m);
    if (t < 0.5) continue;
    error_sq += (e.linear_velocity_W - pose.velocity_W).squaredNorm();
    ++samples;
  }
  return std::sqrt(error_sq / samples);
}

TEST(StateEstimatorTest, NoisyJointRatesAreWeighedByTheirNoise) {
  const double rate_noise_radps = 0.6;
  const double told = SwayVelocityRmse(rate_noise_radps, rate_noise_radps);
  const double untold = SwayVelocityRmse(0.0, rate_noise_radps);
  EXPECT_LT(told, 0.5 * untold) << "told " << told << " m/s, untold " << untold << " m/s";
  // The sway's speed is up to 0.31 m/s: the told estimate stays within a tenth of it.
  EXPECT_LT(told, 0.03);
}

// The load estimate is the ground force the torques carry; contact switches at the thresholds.
TEST(StateEstimatorTest, ContactFollowsTheLegLoadWithHysteresis) {
  FeetPinnedReplay replay;
  const EstimatorSettings settings;
  StateEstimator estimator(Model(), EstimatorKind::kOnboard, settings, nullptr);
  // Down from a full load to none and back up, slowly.
  bool was_in_contact = true;
  int switches = 0;
  for (int k = 0; k < 2000; ++k) {
    const double load = 0.5 + 0.5 * std::cos(2.0 * M_PI * k / 2000.0);
    estimator.Update(replay.At(k * kDt, AtRest(replay), load));
    const ContactEstimator& contact = estimator.contact();
    ASSERT_NEAR(contact.load_fraction(robot::Side::kLeft), load, 1e-3) << k;
    const bool in_contact = contact.contact(robot::Side::kLeft);
    if (in_contact != was_in_contact) {
      ++switches;
      // Off only below the off threshold, on only above the on threshold.
      if (!in_contact) EXPECT_LT(load, settings.contact_off_load_fraction) << k;
      if (in_contact) EXPECT_GT(load, settings.contact_on_load_fraction) << k;
    } else if (in_contact) {
      EXPECT_GT(load, settings.contact_off_load_fraction - 1e-3) << k;
    } else {
      EXPECT_LT(load, settings.contact_on_load_fraction + 1e-3) << k;
    }
    was_in_contact = in_contact;
  }
  EXPECT_EQ(switches, 2);
}

TEST(StateEstimatorTest, TruthNeedsAnOracleAndRobotNeedsItsEstimate) {
  EXPECT_THROW(StateEstimator(Model(), EstimatorKind::kTruth, EstimatorSettings{}, nullptr),
               InputError);
  StateEstimator robot_kind(Model(), EstimatorKind::kRobot, EstimatorSettings{}, nullptr);
  FeetPinnedReplay replay;
  control::Measurement m = replay.At(0.0, AtRest(replay));
  EXPECT_FALSE(robot_kind.Accepts(m));
  m.base_estimate_valid = true;
  m.base_linear_velocity_W = Eigen::Vector3d(0.3, 0.0, 0.0);
  ASSERT_TRUE(robot_kind.Accepts(m));
  EXPECT_EQ(robot_kind.Update(m).linear_velocity_W, m.base_linear_velocity_W);
  EXPECT_EQ(robot_kind.onboard().linear_velocity_W, Eigen::Vector3d::Zero());
}

TEST(StateEstimatorTest, AnUpdateAllocatesNothing) {
  FeetPinnedReplay replay;
  EstimatorSettings settings;
  settings.joint_rate_noise_radps = 0.6;  // its Jacobian term included
  StateEstimator estimator(Model(), EstimatorKind::kOnboard, settings, nullptr);
  // The load falls to none: contact switches off on the way.
  std::vector<control::Measurement> measurements;
  for (int k = 0; k < 100; ++k) {
    measurements.push_back(replay.At(k * kDt, AtRest(replay), 0.5 * (1.0 - k / 99.0)));
  }
  estimator.Update(measurements[0]);
  const long before = test_support::HeapAllocations();
  for (int k = 1; k < 100; ++k) estimator.Update(measurements[k]);
  EXPECT_EQ(test_support::HeapAllocations() - before, 0);
  EXPECT_FALSE(estimator.onboard().contact[0]);
}

// Digit v3: the passive encoders, the rods placed and the closed-chain load, still no heap.
TEST(StateEstimatorTest, AnUpdateOnClosedChainsAllocatesNothing) {
  testing::StandingDigit standing;
  StateEstimator estimator(testing::DigitV3(), EstimatorKind::kOnboard, EstimatorSettings{},
                           nullptr);
  control::Measurement m = standing.Read();
  estimator.Update(m);
  const long before = test_support::HeapAllocations();
  for (int k = 1; k < 50; ++k) {
    m.time_s += kDt;
    estimator.Update(m);
  }
  EXPECT_EQ(test_support::HeapAllocations() - before, 0);
  // Standing on both feet: both in contact, the weight between them.
  EXPECT_TRUE(estimator.onboard().contact[0]);
  EXPECT_TRUE(estimator.onboard().contact[1]);
  EXPECT_NEAR(estimator.contact().load_fraction(robot::Side::kLeft) +
                  estimator.contact().load_fraction(robot::Side::kRight),
              1.0, 0.1);
}

}  // namespace
}  // namespace lipwalk::estimation
