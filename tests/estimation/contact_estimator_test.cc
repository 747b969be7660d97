// The leg-load estimate on closed chains (Digit v3), against the simulator's own contact forces:
// the robot stands under a PD hold in MuJoCo, and the estimate from the drives' torques, the
// springs' deflections and the accelerations must match what MuJoCo's contacts push on each foot;
// lifted off the floor, the same estimate must read no load. (digit_like's open-chain estimate
// is checked on synthetic torques in state_estimator_test.cc.)

#include "estimation/contact_estimator.h"

#include <gtest/gtest.h>

#include "estimation_testing.h"

namespace lipwalk::estimation {
namespace {

using robot::Side;
using testing::DigitV3;
using testing::SimulatedFootForceZ_N;
using testing::StandingDigit;

TEST(ContactEstimatorTest, OnClosedChainsTheLegLoadsAreTheSimulatorsContactForces) {
  StandingDigit standing;
  const mjModel& m = DigitV3().mj();
  const double weight_N = DigitV3().total_mass_kg() * -m.opt.gravity[2];
  const std::array<Eigen::Vector3d, 2> force_W = standing.Estimate();
  double total_z = 0.0;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const double simulated = SimulatedFootForceZ_N(m, *standing.data, DigitV3().foot_geom(side));
    ASSERT_GT(simulated, 0.3 * weight_N) << robot::SideName(side) << " foot carries its share";
    // Unmodelled: the joints' dry friction (0.5-1 N m each) and the passive joints' accelerations.
    EXPECT_NEAR(force_W[static_cast<int>(side)].z(), simulated, 0.05 * weight_N)
        << robot::SideName(side);
    total_z += force_W[static_cast<int>(side)].z();
  }
  EXPECT_NEAR(total_z, weight_N, 0.1 * weight_N);
}

TEST(ContactEstimatorTest, OnClosedChainsALiftedRobotReadsNoLoad) {
  StandingDigit standing;
  const mjModel& m = DigitV3().mj();
  const double weight_N = DigitV3().total_mass_kg() * -m.opt.gravity[2];
  // The same pose and torques 0.2 m up: nothing touches, the robot falls freely.
  standing.data->qpos[2] += 0.2;
  mj_forward(&m, standing.data.get());
  ASSERT_EQ(standing.data->ncon, 0);
  const std::array<Eigen::Vector3d, 2> force_W = standing.Estimate();
  for (Side side : {Side::kLeft, Side::kRight}) {
    EXPECT_LT(force_W[static_cast<int>(side)].norm(), 0.05 * weight_N) << robot::SideName(side);
  }
}

}  // namespace
}  // namespace lipwalk::estimation
