#include "trajectory/swing_trajectory.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>

namespace lipwalk::trajectory {
namespace {

// A typical swing: the foot 0.3 m behind and beside the stance foot swings to 0.25 m ahead.
SwingTrajectory TypicalSwing() {
  SwingTrajectory swing;
  swing.liftoff_W = Eigen::Vector3d(-0.30, 0.27, 0.002);
  swing.target_xy_W = Eigen::Vector2d(0.25, 0.25);
  swing.clearance_m = 0.10;
  swing.landing_z_m = -0.003;
  swing.duration_s = 0.40;
  return swing;
}

bool AllFinite(const SwingSample& sample) {
  return sample.position_W.allFinite() && sample.velocity_W.allFinite() &&
         sample.acceleration_W.allFinite();
}

// The reference: de Casteljau's repeated linear interpolation, independent of the Bernstein sum
// in Bezier().
template <typename Point, std::size_t kCount>
Point DeCasteljau(std::array<Point, kCount> points, double s) {
  for (std::size_t level = kCount - 1; level > 0; --level) {
    for (std::size_t i = 0; i < level; ++i) points[i] = (1.0 - s) * points[i] + s * points[i + 1];
  }
  return points[0];
}

template <std::size_t kCount>
void CheckScalarBezierAgainstDeCasteljau(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  std::uniform_real_distribution<double> phase(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::array<double, kCount> control{};
    for (double& c : control) c = value(rng);
    for (double s : {0.0, 1.0, phase(rng), phase(rng), phase(rng)}) {
      EXPECT_NEAR(Bezier(control, s), DeCasteljau(control, s), 1e-12) << "degree " << kCount - 1;
    }
    // Derivatives against central differences of the de Casteljau curve, away from the ends so
    // the stencil stays inside [0, 1].
    const double s = 0.05 + 0.9 * phase(rng);
    const double h = 1e-5;
    const double first_fd = (DeCasteljau(control, s + h) - DeCasteljau(control, s - h)) / (2 * h);
    const double second_fd = (DeCasteljau(control, s + h) - 2.0 * DeCasteljau(control, s) +
                              DeCasteljau(control, s - h)) /
                             (h * h);
    EXPECT_NEAR(Bezier(control, s, 1), first_fd, 1e-7) << "degree " << kCount - 1;
    EXPECT_NEAR(Bezier(control, s, 2), second_fd, 2e-4) << "degree " << kCount - 1;
    // End derivatives of a Bezier curve are fixed by the end control points (a curve of degree
    // 0 has one point and no such pair: UBSan caught the out-of-range read).
    if constexpr (kCount >= 2) {
      constexpr double n = static_cast<double>(kCount - 1);
      EXPECT_NEAR(Bezier(control, 0.0, 1), n * (control[1] - control[0]), 1e-12);
      EXPECT_NEAR(Bezier(control, 1.0, 1), n * (control[kCount - 1] - control[kCount - 2]), 1e-12);
    }
    // A polynomial of degree n has a zero derivative of order n + 1.
    EXPECT_EQ(Bezier(control, s, static_cast<int>(kCount)), 0.0);
  }
}

TEST(BezierTest, MatchesDeCasteljauForScalarsOfEveryDegree) {
  std::mt19937_64 rng(7);
  CheckScalarBezierAgainstDeCasteljau<1>(rng);
  CheckScalarBezierAgainstDeCasteljau<2>(rng);
  CheckScalarBezierAgainstDeCasteljau<3>(rng);
  CheckScalarBezierAgainstDeCasteljau<4>(rng);
  CheckScalarBezierAgainstDeCasteljau<6>(rng);
  CheckScalarBezierAgainstDeCasteljau<8>(rng);
}

TEST(BezierTest, MatchesDeCasteljauForVectors) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> phase(0.0, 1.0);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::array<Eigen::Vector3d, 5> control;
    for (Eigen::Vector3d& c : control) c = Eigen::Vector3d(value(rng), value(rng), value(rng));
    const double s = phase(rng);
    EXPECT_LT((Bezier(control, s) - DeCasteljau(control, s)).norm(), 1e-12);
    // The hodograph: the derivative is the degree-(n-1) curve of n (P_{i+1} - P_i).
    std::array<Eigen::Vector3d, 4> hodograph;
    for (int i = 0; i < 4; ++i) hodograph[i] = 4.0 * (control[i + 1] - control[i]);
    EXPECT_LT((Bezier(control, s, 1) - DeCasteljau(hodograph, s)).norm(), 1e-12);
  }
}

TEST(BezierTest, SmoothstepIsTheQuinticPolynomial) {
  for (double s = 0.0; s <= 1.0; s += 0.0625) {
    const double polynomial = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    EXPECT_NEAR(Bezier(kSmoothstepControl, s), polynomial, 1e-14);
    EXPECT_NEAR(Bezier(kSmoothstepControl, s, 1), 30.0 * s * s * (1.0 - s) * (1.0 - s), 1e-13);
  }
  for (double end : {0.0, 1.0}) {
    EXPECT_EQ(Bezier(kSmoothstepControl, end, 1), 0.0);
    EXPECT_EQ(Bezier(kSmoothstepControl, end, 2), 0.0);
  }
}

TEST(SwingTrajectoryTest, StartsAtLiftoffAndLandsOnTargetAtRest) {
  const SwingTrajectory swing = TypicalSwing();
  const SwingSample start = swing.Evaluate(0.0);
  EXPECT_LT((start.position_W - swing.liftoff_W).norm(), 1e-15);
  EXPECT_LT(start.velocity_W.norm(), 1e-15);
  EXPECT_LT(start.acceleration_W.norm(), 1e-15);

  const SwingSample end = swing.Evaluate(swing.duration_s);
  EXPECT_LT((end.position_W.head<2>() - swing.target_xy_W).norm(), 1e-15);
  EXPECT_NEAR(end.position_W.z(), swing.landing_z_m, 1e-15);
  EXPECT_LT(end.velocity_W.norm(), 1e-15);
  EXPECT_LT(end.acceleration_W.norm(), 1e-15);

  // Approaching the ends from inside, the velocity goes to zero too (not just at the clamp), and
  // quadratically in the time to the end: touchdown is soft vertically and horizontally.
  const double dt = 1e-3;
  const double near_start = swing.Evaluate(dt).velocity_W.norm();
  const double near_end = swing.Evaluate(swing.duration_s - dt).velocity_W.norm();
  EXPECT_LT(near_start, 1e-3);
  EXPECT_LT(near_end, 1e-3);
  EXPECT_LT(swing.Evaluate(0.1 * dt).velocity_W.norm(), 0.02 * near_start);
  EXPECT_LT(swing.Evaluate(swing.duration_s - 0.1 * dt).velocity_W.norm(), 0.02 * near_end);
}

// The clearance is relative: the same swing raised by h (a step, or an estimated frame whose
// height has drifted) is the same curve raised by h; onto a higher landing, the apex is above it.
TEST(SwingTrajectoryTest, IsTheSameCurveInAFrameRaisedByAnyHeight) {
  const SwingTrajectory swing = TypicalSwing();
  for (double h : {-0.2, 0.05, 0.3}) {
    SwingTrajectory raised = swing;
    raised.liftoff_W.z() += h;
    raised.landing_z_m += h;
    for (int i = 0; i <= 40; ++i) {
      const double t = swing.duration_s * i / 40.0;
      const SwingSample a = swing.Evaluate(t);
      const SwingSample b = raised.Evaluate(t);
      EXPECT_NEAR(b.position_W.z() - a.position_W.z(), h, 1e-12) << "t = " << t;
      EXPECT_LT((b.position_W.head<2>() - a.position_W.head<2>()).norm(), 1e-15);
      EXPECT_LT((b.velocity_W - a.velocity_W).norm(), 1e-9);
    }
  }
  SwingTrajectory step_up = swing;
  step_up.landing_z_m = 0.05;
  EXPECT_NEAR(step_up.Evaluate(0.5 * swing.duration_s).position_W.z(), 0.05 + swing.clearance_m,
              1e-15);
}

TEST(SwingTrajectoryTest, ReachesTheApexAtMidSwingAndNeverAboveIt) {
  const SwingTrajectory swing = TypicalSwing();
  const SwingSample apex = swing.Evaluate(0.5 * swing.duration_s);
  EXPECT_NEAR(apex.position_W.z(), swing.liftoff_W.z() + swing.clearance_m, 1e-15);
  EXPECT_NEAR(apex.velocity_W.z(), 0.0, 1e-12);
  // Horizontally the foot is half way at mid-swing (the smoothstep is symmetric).
  const Eigen::Vector2d half_way = 0.5 * (swing.liftoff_W.head<2>() + swing.target_xy_W);
  EXPECT_LT((apex.position_W.head<2>() - half_way).norm(), 1e-14);

  double previous_z = swing.liftoff_W.z();
  for (int i = 1; i <= 400; ++i) {
    const double t = swing.duration_s * i / 400.0;
    const double z = swing.Evaluate(t).position_W.z();
    EXPECT_LE(z, swing.ApexZ() + 1e-15);
    // Monotone up to the apex, then down: no dip that could scuff the floor.
    if (t <= 0.5 * swing.duration_s) {
      EXPECT_GE(z, previous_z - 1e-15) << "t = " << t;
    } else {
      EXPECT_LE(z, previous_z + 1e-15) << "t = " << t;
    }
    previous_z = z;
  }
}

TEST(SwingTrajectoryTest, VelocityAndAccelerationAreDerivativesOfPositionAndVelocity) {
  const SwingTrajectory swing = TypicalSwing();
  const double h = 1e-6;
  // Samples straddle the apex (s = 1/2), where the two vertical segments meet; the stencil never
  // spans it, because the jerk jumps there (the profile is C2, not C3).
  for (int i = 0; i < 100; ++i) {
    const double t = swing.duration_s * (i + 0.5) / 100.0;
    const SwingSample now = swing.Evaluate(t);
    const SwingSample after = swing.Evaluate(t + h);
    const SwingSample before = swing.Evaluate(t - h);
    const Eigen::Vector3d velocity_fd = (after.position_W - before.position_W) / (2 * h);
    const Eigen::Vector3d acceleration_fd = (after.velocity_W - before.velocity_W) / (2 * h);
    EXPECT_LT((now.velocity_W - velocity_fd).norm(), 1e-6) << "t = " << t;
    EXPECT_LT((now.acceleration_W - acceleration_fd).norm(), 1e-4) << "t = " << t;
  }
  // Across the apex itself, velocity and acceleration are continuous.
  const double apex_s = 0.5 * swing.duration_s;
  const SwingSample left = swing.Evaluate(apex_s - 1e-9);
  const SwingSample right = swing.Evaluate(apex_s + 1e-9);
  EXPECT_LT((left.velocity_W - right.velocity_W).norm(), 1e-6);
  EXPECT_LT((left.acceleration_W - right.acceleration_W).norm(), 1e-5);
}

TEST(SwingTrajectoryTest, RetargetingMovesTheFootByAtMostTheTargetChange) {
  const SwingTrajectory swing = TypicalSwing();
  const Eigen::Vector2d change(0.04, -0.03);
  SwingTrajectory moved = swing;
  moved.target_xy_W += change;
  for (int i = 0; i <= 100; ++i) {
    const double t = swing.duration_s * i / 100.0;
    const SwingSample before = swing.Evaluate(t);
    const SwingSample after = moved.Evaluate(t);
    const double b = Bezier(kSmoothstepControl, swing.Phase(t));
    // The jump in position is exactly the target change scaled by b(s) in [0, 1]; the vertical
    // profile does not depend on the horizontal target at all.
    EXPECT_LT((after.position_W.head<2>() - before.position_W.head<2>() - b * change).norm(),
              1e-15);
    EXPECT_EQ(after.position_W.z(), before.position_W.z());
  }
  // At lift-off a new target changes nothing.
  EXPECT_EQ(moved.Evaluate(0.0).position_W, swing.Evaluate(0.0).position_W);
}

TEST(SwingTrajectoryTest, ATargetMovingEveryTickGivesAContinuousPathThatLandsOnIt) {
  // The controller's use: evaluate at 1 kHz with a target that drifts as the footstep law
  // re-plans (here at up to 0.5 m/s, more than the LIP predictions move).
  SwingTrajectory swing = TypicalSwing();
  const double dt_s = 0.001;
  const int ticks = static_cast<int>(std::round(swing.duration_s / dt_s));
  const Eigen::Vector2d initial_target = swing.target_xy_W;
  Eigen::Vector3d previous = swing.Evaluate(0.0).position_W;
  Eigen::Vector2d previous_target = swing.target_xy_W;
  // max |b'(s)| of the quintic smoothstep, at s = 1/2.
  const double peak_rate = 1.875;
  for (int k = 1; k <= ticks; ++k) {
    const double t = k * dt_s;
    swing.target_xy_W = initial_target + Eigen::Vector2d(0.5 * t, -0.3 * std::sin(10.0 * t) * t);
    const Eigen::Vector3d now = swing.Evaluate(t).position_W;
    // p_k - p_{k-1} = travel_k (b_k - b_{k-1}) + (target_k - target_{k-1}) b_{k-1}, so a tick
    // moves the foot by no more than the nominal motion plus the target's own motion: no jump.
    const double travel_m = (swing.target_xy_W - swing.liftoff_W.head<2>()).norm();
    const double bound_m = travel_m * peak_rate * dt_s / swing.duration_s +
                           (swing.target_xy_W - previous_target).norm() + 1e-12;
    EXPECT_LE((now - previous).head<2>().norm(), bound_m) << "tick " << k;
    previous = now;
    previous_target = swing.target_xy_W;
  }
  const SwingSample landed = swing.Evaluate(swing.duration_s);
  EXPECT_LT((landed.position_W.head<2>() - swing.target_xy_W).norm(), 1e-15);
  EXPECT_LT(landed.velocity_W.norm(), 1e-15);
}

TEST(SwingTrajectoryTest, ClampsOutsideTheSwingAndNeverReturnsNaN) {
  const SwingTrajectory swing = TypicalSwing();
  const double infinity = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double t : {-1.0, -1e-12, -infinity, nan}) {
    const SwingSample sample = swing.Evaluate(t);
    EXPECT_TRUE(AllFinite(sample)) << "t = " << t;
    EXPECT_EQ(sample.position_W, swing.liftoff_W) << "t = " << t;
    EXPECT_EQ(sample.velocity_W, Eigen::Vector3d::Zero()) << "t = " << t;
  }
  for (double t : {swing.duration_s + 1e-12, 1.0, 1e9, infinity}) {
    const SwingSample sample = swing.Evaluate(t);
    EXPECT_TRUE(AllFinite(sample)) << "t = " << t;
    EXPECT_EQ(sample.position_W.head<2>(), swing.target_xy_W) << "t = " << t;
    EXPECT_EQ(sample.position_W.z(), swing.landing_z_m) << "t = " << t;
    EXPECT_EQ(sample.velocity_W, Eigen::Vector3d::Zero()) << "t = " << t;
    EXPECT_EQ(sample.acceleration_W, Eigen::Vector3d::Zero()) << "t = " << t;
  }
}

TEST(SwingTrajectoryTest, TinyZeroOrInvalidDurationsGiveFiniteSamples) {
  for (double duration : {1e-3, 1e-6, 1e-9, 1e-300, 0.0, -0.4, std::nan("")}) {
    SwingTrajectory swing = TypicalSwing();
    swing.duration_s = duration;
    for (double t : {-1.0, 0.0, 5e-10, 1e-7, 5e-4, 1.0}) {
      EXPECT_TRUE(AllFinite(swing.Evaluate(t))) << "T = " << duration << ", t = " << t;
    }
    if (!(duration >= kMinSwingDuration_s)) {
      // Too short to track: the swing counts as landed, at rest on the target.
      const SwingSample sample = swing.Evaluate(0.0);
      EXPECT_EQ(sample.position_W.head<2>(), swing.target_xy_W) << "T = " << duration;
      EXPECT_EQ(sample.velocity_W, Eigen::Vector3d::Zero()) << "T = " << duration;
    }
  }
}

}  // namespace
}  // namespace lipwalk::trajectory
