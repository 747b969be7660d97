// The ground plane from footholds: exact on a plane, level along directions the footholds do not
// span, bounded; the CoM height reference does not jump at a touchdown, a step's jump decays, and
// on a plane there is none.

#include "control/ground_estimator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace lipwalk::control {
namespace {

Eigen::Vector3d OnPlane(const Eigen::Vector2d& xy, double z0, const Eigen::Vector2d& slope) {
  return Eigen::Vector3d(xy.x(), xy.y(), z0 + slope.dot(xy));
}

TEST(GroundEstimatorTest, TheSlopeFromFootholdsOnAKnownPlaneIsExact) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> position(-1.0, 1.0);
  std::uniform_real_distribution<double> gradient(-0.5, 0.5);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector2d slope(gradient(rng), gradient(rng));
    const double z0 = position(rng);
    const int count = 3 + trial % 6;
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < count; ++i) {
      points.push_back(OnPlane(Eigen::Vector2d(position(rng), position(rng)), z0, slope));
    }
    const Eigen::Vector2d fitted = GroundEstimator::FitSlope(points.data(), count, 1e-4, 45.0);
    EXPECT_NEAR((fitted - slope).norm(), 0.0, 1e-8) << trial;
  }
}

TEST(GroundEstimatorTest, ADirectionTheFootholdsDoNotSpanIsLevel) {
  // Stepping in place: left and right feet at one x, on a plane sloping both ways.
  const Eigen::Vector2d slope(0.3, 0.1);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 4; ++i) {
    points.push_back(OnPlane(Eigen::Vector2d(0.5, i % 2 == 0 ? 0.11 : -0.11), 0.0, slope));
  }
  const Eigen::Vector2d fitted = GroundEstimator::FitSlope(points.data(), 4, 0.04, 45.0);
  EXPECT_NEAR(fitted.x(), 0.0, 1e-12);
  EXPECT_NEAR(fitted.y(), slope.y(), 1e-12);
}

TEST(GroundEstimatorTest, TheSlopeIsBounded) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 4; ++i) {
    points.push_back(OnPlane(Eigen::Vector2d(0.1 * i, i % 2 == 0 ? 0.11 : -0.11), 0.0,
                             Eigen::Vector2d(2.0, 0.0)));
  }
  for (double bound_deg : {5.0, 20.0, 30.0}) {
    const Eigen::Vector2d fitted = GroundEstimator::FitSlope(points.data(), 4, 0.01, bound_deg);
    EXPECT_NEAR(fitted.norm(), std::tan(bound_deg * M_PI / 180.0), 1e-12);
    EXPECT_GT(fitted.x(), 0.0);
  }
}

// Walks footholds over `height(x, y)`: alternating sides, `step_m` apart along x.
struct Walk {
  GroundEstimator ground;
  Eigen::Vector3d stance_W;
  int step = 0;
};

template <class Height>
void TakeStep(Walk* walk, const Height& height, double step_m, double* jump_m) {
  const double y = walk->step % 2 == 0 ? -0.11 : 0.11;
  const double x = step_m * (walk->step + 1);
  const Eigen::Vector2d com_xy(x - 0.5 * step_m, 0.0);
  const Eigen::Vector3d old_stance_W = walk->stance_W;
  const double before = walk->ground.ReferenceHeightAt(old_stance_W, com_xy);
  walk->stance_W = Eigen::Vector3d(x, y, height(x, y));
  walk->ground.OnTouchdown(walk->stance_W, com_xy);
  const double touched = walk->ground.ReferenceHeightAt(walk->stance_W, com_xy);
  walk->ground.OnSettled(walk->stance_W, com_xy);
  *jump_m = std::max(std::abs(touched - before),
                     std::abs(walk->ground.ReferenceHeightAt(walk->stance_W, com_xy) - before));
  ++walk->step;
}

TEST(GroundEstimatorTest, OnAPlaneTheEstimateIsThePlaneAndTheReferenceDoesNotLag) {
  const Eigen::Vector2d slope(std::tan(15.0 * M_PI / 180.0), 0.05);
  auto height = [&slope](double x, double y) { return slope.dot(Eigen::Vector2d(x, y)); };
  GroundSettings settings;
  settings.adapt = true;
  const Eigen::Vector3d left(0.0, 0.11, height(0.0, 0.11));
  const Eigen::Vector3d right(0.0, -0.11, height(0.0, -0.11));
  Walk walk{GroundEstimator(settings), left};
  walk.ground.Reset(left, right, left);
  for (int i = 0; i < settings.footholds + 2; ++i) {
    double jump_m = 1.0;
    TakeStep(&walk, height, 0.1, &jump_m);
    EXPECT_NEAR(jump_m, 0.0, 1e-12);  // never a jump at a touchdown
    walk.ground.Update(0.3);
  }
  EXPECT_NEAR((walk.ground.slope() - slope).norm(), 0.0, 1e-9);
  // Once the fit is the plane, a touchdown adds no offset (what is left of the first steps'
  // decays), and the plane is the ground.
  for (int i = 0; i < 3; ++i) {
    const double before_m = walk.ground.height_offset_m();
    double jump_m = 1.0;
    TakeStep(&walk, height, 0.1, &jump_m);
    EXPECT_NEAR(walk.ground.height_offset_m(), before_m, 1e-12);
  }
  const Eigen::Vector2d xy(walk.stance_W.x() + 0.05, 0.02);
  EXPECT_NEAR(walk.ground.PlaneHeightAt(walk.stance_W, xy), height(xy.x(), xy.y()), 1e-12);
}

TEST(GroundEstimatorTest, AStepUpIsTakenInOverTheFilterTime) {
  GroundSettings settings;
  settings.adapt = true;
  settings.height_filter_s = 0.1;
  const double step_up_m = 0.05;
  auto height = [step_up_m](double x, double) { return x > 0.25 ? step_up_m : 0.0; };
  const Eigen::Vector3d left(0.0, 0.11, 0.0);
  Walk walk{GroundEstimator(settings), left};
  walk.ground.Reset(left, Eigen::Vector3d(0.0, -0.11, 0.0), left);
  double jump_m = 1.0;
  for (int i = 0; i < 3; ++i) TakeStep(&walk, height, 0.1, &jump_m);  // x = 0.3: up
  EXPECT_NEAR(jump_m, 0.0, 1e-12);
  const double offset0 = walk.ground.height_offset_m();
  EXPECT_LT(offset0, 0.0);  // the reference is still below the new stance
  walk.ground.Update(settings.height_filter_s);
  EXPECT_NEAR(walk.ground.height_offset_m(), offset0 * std::exp(-1.0), 1e-12);
}

TEST(GroundEstimatorTest, WithoutAdaptTheGroundIsLevelAtTheStanceFoot) {
  GroundSettings settings;
  settings.adapt = false;
  auto height = [](double x, double) { return 0.3 * x; };
  const Eigen::Vector3d left(0.0, 0.11, 0.0);
  Walk walk{GroundEstimator(settings), left};
  walk.ground.Reset(left, Eigen::Vector3d(0.0, -0.11, 0.0), left);
  for (int i = 0; i < 5; ++i) {
    double jump_m = 0.0;
    TakeStep(&walk, height, 0.1, &jump_m);
    EXPECT_EQ(walk.ground.slope(), Eigen::Vector2d::Zero());
    EXPECT_EQ(walk.ground.height_offset_m(), 0.0);
    EXPECT_DOUBLE_EQ(walk.ground.ReferenceHeightAt(walk.stance_W, Eigen::Vector2d(9.0, 9.0)),
                     walk.stance_W.z());
  }
}

}  // namespace
}  // namespace lipwalk::control
