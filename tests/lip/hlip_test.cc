// The H-LIP (LIP with a constant-velocity double support Td) checked by its properties, as the LIP
// core is: the map is DSP, switch, SSP; the orbits close and carry the commanded mean velocity over
// steps of T + Td; the deadbeat gain is nilpotent; Td = 0 is the LIP exactly; the LQR stabilizes
// it.

#include "lip/hlip.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/error.h"
#include "lip/lip_model.h"
#include "lip/step_gains.h"

namespace lipwalk::lip {
namespace {

std::vector<LipParams> Templates() {
  return {{0.95, 0.3}, {0.95, 0.4}, {0.5, 0.25}, {1.2, 0.6}, {0.8, 0.35, 9.81}};
}

std::vector<HlipParams> HlipTemplates() {
  std::vector<HlipParams> all;
  for (const LipParams& lip : Templates()) {
    for (const double td : {0.0, 0.05, 0.1, 0.3}) all.push_back(HlipParams{lip, td});
  }
  return all;
}

Eigen::Vector2d Step(const StepToStep& map, const Eigen::Vector2d& x, double u) {
  return map.A * x + map.B * u;
}

// One step of the H-LIP integrated in time from the pre-impact state x: the DSP at constant
// velocity, the switch, then the SSP sampled through M(t) with the CoM travel integral of v(t) by
// composite Simpson. Returns the next pre-impact state; adds the CoM travel to *travel_m.
Eigen::Vector2d IntegrateStep(const HlipParams& params, const Eigen::Vector2d& x, double u_m,
                              double* travel_m) {
  const double td = params.dsp_time_s;
  *travel_m += x(1) * td;  // DSP: constant velocity
  const Eigen::Vector2d start(x(0) + x(1) * td - u_m, x(1));
  const int intervals = 400;  // even
  const double h = params.lip.step_time_s / intervals;
  double integral = 0.0;
  for (int i = 0; i <= intervals; ++i) {
    const double weight = (i == 0 || i == intervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    integral += weight * (Propagator(params.lip, i * h) * start)(1);
  }
  *travel_m += integral * h / 3.0;
  return Propagator(params.lip, params.lip.step_time_s) * start;
}

TEST(HlipMap, IsDoubleSupportThenSwitchThenSingleSupport) {
  for (const HlipParams& params : HlipTemplates()) {
    const StepToStep map = HlipStepToStepMap(params);
    const Eigen::Vector2d x(0.07, 0.31);
    const double u = 0.12;
    const double td = params.dsp_time_s;
    const Eigen::Vector2d after_switch(x(0) + x(1) * td - u, x(1));
    EXPECT_TRUE(Step(map, x, u).isApprox(
        Propagator(params.lip, params.lip.step_time_s) * after_switch, 1e-14));
    EXPECT_NEAR(map.A.determinant(), 1.0,
                1e-12);  // area preserving, like the LIP
    EXPECT_GT(SpectralRadius(map.A), 1.0);
  }
}

TEST(HlipMap, ReducesExactlyToTheLipWithoutDoubleSupport) {
  for (const LipParams& lip : Templates()) {
    const HlipParams params{lip, 0.0};
    EXPECT_EQ(params.StepPeriod_s(), lip.step_time_s);
    const StepToStep hlip_map = HlipStepToStepMap(params);
    const StepToStep lip_map = StepToStepMap(lip);
    EXPECT_EQ(hlip_map.A, lip_map.A);
    EXPECT_EQ(hlip_map.B, lip_map.B);
    EXPECT_EQ(HlipDeadbeatGain(params), DeadbeatGain(lip));
    for (const double vd : {-0.3, 0.0, 0.1, 0.25, 0.6}) {
      const P1Target h1 = HlipP1TargetFor(params, vd);
      const P1Target l1 = P1TargetFor(lip, vd);
      EXPECT_EQ(h1.x_star, l1.x_star);
      EXPECT_EQ(h1.u_star_m, l1.u_star_m);
      EXPECT_EQ(HlipD2(params, vd), D2(lip, vd));
      for (const double width : {0.1, 0.22}) {
        const P2Targets h2 = HlipP2TargetsFor(params, vd, width);
        const P2Targets l2 = P2TargetsFor(lip, vd, width);
        EXPECT_EQ(h2.u_left_m, l2.u_left_m);
        EXPECT_EQ(h2.u_right_m, l2.u_right_m);
        EXPECT_EQ(h2.y_star_left, l2.y_star_left);
        EXPECT_EQ(h2.y_star_right, l2.y_star_right);
      }
    }
  }
}

TEST(HlipP1Orbit, TargetReturnsToItselfAfterOneNominalStep) {
  for (const HlipParams& params : HlipTemplates()) {
    const StepToStep map = HlipStepToStepMap(params);
    for (const double vd_x : {-0.3, 0.0, 0.1, 0.25, 0.6}) {
      const P1Target target = HlipP1TargetFor(params, vd_x);
      EXPECT_LT((Step(map, target.x_star, target.u_star_m) - target.x_star).norm(), 1e-13)
          << "Td " << params.dsp_time_s << " vd_x " << vd_x;
    }
  }
}

TEST(HlipP1Orbit, MeanVelocityOverTheStepIsTheCommand) {
  for (const HlipParams& params : HlipTemplates()) {
    for (const double vd_x : {-0.3, 0.1, 0.25, 0.6}) {
      const P1Target target = HlipP1TargetFor(params, vd_x);
      double travel_m = 0.0;
      const Eigen::Vector2d next = IntegrateStep(params, target.x_star, target.u_star_m, &travel_m);
      EXPECT_NEAR(travel_m / params.StepPeriod_s(), vd_x, 1e-10);
      EXPECT_LT((next - target.x_star).norm(), 1e-13);
      // Over a periodic step the CoM travels as far as the foot.
      EXPECT_NEAR(travel_m, target.u_star_m, 1e-10);
    }
  }
}

TEST(HlipP1Orbit, SingleSupportIsSymmetric) {
  for (const HlipParams& params : HlipTemplates()) {
    const double sigma1 = Sigma1(params.lip);
    for (const double vd_x : {-0.3, 0.1, 0.6}) {
      const P1Target target = HlipP1TargetFor(params, vd_x);
      EXPECT_NEAR(target.x_star(1), sigma1 * target.x_star(0),
                  1e-14);  // pre-impact line
      const double p_start =
          target.x_star(0) + target.x_star(1) * params.dsp_time_s - target.u_star_m;
      EXPECT_NEAR(p_start, -target.x_star(0),
                  1e-14);  // the SSP starts where it ends, mirrored
    }
  }
}

TEST(HlipP2Orbit, TargetsReturnToThemselvesAfterTwoSteps) {
  for (const HlipParams& params : HlipTemplates()) {
    const StepToStep map = HlipStepToStepMap(params);
    for (const double vd_y : {-0.2, 0.0, 0.1, 0.3}) {
      for (const double width : {0.1, 0.22, 0.3}) {
        const P2Targets p2 = HlipP2TargetsFor(params, vd_y, width);
        const Eigen::Vector2d after_left = Step(map, p2.y_star_left, p2.u_left_m);
        EXPECT_LT((after_left - p2.y_star_right).norm(), 1e-13)
            << "Td " << params.dsp_time_s << " vd_y " << vd_y;
        const Eigen::Vector2d after_right = Step(map, after_left, p2.u_right_m);
        EXPECT_LT((after_right - p2.y_star_left).norm(), 1e-13);
        // Not a P1 orbit in disguise: each target alone does not close in one step.
        EXPECT_GT((after_left - p2.y_star_left).norm(), 1e-3);
      }
    }
  }
}

TEST(HlipP2Orbit, MeanVelocityOverTwoStepsIsTheCommand) {
  for (const HlipParams& params : HlipTemplates()) {
    for (const double vd_y : {-0.2, 0.1, 0.3}) {
      const P2Targets p2 = HlipP2TargetsFor(params, vd_y, 0.22);
      double travel_m = 0.0;
      const Eigen::Vector2d mid = IntegrateStep(params, p2.y_star_left, p2.u_left_m, &travel_m);
      const Eigen::Vector2d end = IntegrateStep(params, mid, p2.u_right_m, &travel_m);
      EXPECT_NEAR(travel_m / (2.0 * params.StepPeriod_s()), vd_y, 1e-10);
      EXPECT_LT((end - p2.y_star_left).norm(), 1e-13);
      EXPECT_NEAR(p2.u_left_m + p2.u_right_m, 2.0 * vd_y * params.StepPeriod_s(), 1e-15);
    }
  }
}

TEST(HlipP2Orbit, TargetsLieOnTheOrbitalLines) {
  for (const HlipParams& params : HlipTemplates()) {
    const double sigma2 = Sigma2(params.lip);
    for (const double vd_y : {-0.2, 0.1, 0.3}) {
      const double d2 = HlipD2(params, vd_y);
      const P2Targets p2 = HlipP2TargetsFor(params, vd_y, 0.22);
      for (const auto& [target, u] :
           {std::pair{p2.y_star_left, p2.u_left_m}, std::pair{p2.y_star_right, p2.u_right_m}}) {
        EXPECT_NEAR(target(1), sigma2 * target(0) + d2,
                    1e-14);                                                    // pre-impact line
        const double p_start = target(0) + target(1) * params.dsp_time_s - u;  // SSP start
        EXPECT_NEAR(target(1), -sigma2 * p_start + d2,
                    1e-14);  // post-switch line
        EXPECT_TRUE(HlipP2PreImpactTarget(params, vd_y, u).isApprox(target, 1e-15));
      }
    }
  }
}

TEST(HlipDeadbeat, ClosedLoopIsNilpotent) {
  for (const HlipParams& params : HlipTemplates()) {
    const StepToStep map = HlipStepToStepMap(params);
    const Eigen::Matrix2d closed_loop = ClosedLoop(map, HlipDeadbeatGain(params));
    EXPECT_LT((closed_loop * closed_loop).norm(), 1e-13 * map.A.squaredNorm());
    EXPECT_GT(closed_loop.norm(),
              1e-3);  // nilpotent, not zero: it takes two steps
    EXPECT_TRUE(GainForPoles(map, 0.0, 0.0).isApprox(HlipDeadbeatGain(params), 1e-12));
  }
}

TEST(HlipDeadbeat, AbsorbsTheDoubleSupportInThePlacement) {
  // Any LIP gain shifted by [0, Td] gives the H-LIP the LIP's closed loop.
  for (const HlipParams& params : HlipTemplates()) {
    const StepToStep hlip_map = HlipStepToStepMap(params);
    const StepToStep lip_map = StepToStepMap(params.lip);
    const Eigen::RowVector2d shift(0.0, params.dsp_time_s);
    for (const Eigen::RowVector2d& K :
         {DeadbeatGain(params.lip), GainForPoles(lip_map, 0.5, -0.2)}) {
      EXPECT_TRUE(ClosedLoop(hlip_map, K + shift).isApprox(ClosedLoop(lip_map, K), 1e-13));
    }
  }
}

TEST(HlipLqr, StabilizesTheDoubleSupportModel) {
  for (const HlipParams& params : HlipTemplates()) {
    const StepToStep map = HlipStepToStepMap(params);
    for (const double R : {0.01, 1.0, 100.0}) {
      const LqrSolution lqr = SolveStepLqr(map, Eigen::Matrix2d::Identity(), R);
      EXPECT_TRUE(IsSchurStable(map, lqr.K)) << "Td " << params.dsp_time_s << " R " << R;
      // The deadbeat law is stable too but not optimal for this cost.
      const Eigen::Vector2d e0(0.03, -0.1);
      const Eigen::RowVector2d K = HlipDeadbeatGain(params);
      const Eigen::Matrix2d closed_loop = ClosedLoop(map, K);
      double deadbeat_cost = 0.0;  // the error is gone after two steps; a few more are rounding
      Eigen::Vector2d e = e0;
      for (int k = 0; k < 4; ++k, e = closed_loop * e) {
        deadbeat_cost += e.squaredNorm() + R * K.dot(e) * K.dot(e);
      }
      EXPECT_GT(deadbeat_cost, e0.dot(lqr.P * e0));
    }
  }
}

TEST(HlipParams, ValidateNamesTheFieldAndItsRange) {
  EXPECT_NO_THROW((HlipParams{{0.95, 0.3}, 0.1}.Validate()));
  EXPECT_NO_THROW((HlipParams{{0.95, 0.3}, 0.0}.Validate()));
  for (const double bad : {-0.01, kMaxDspTime_s + 0.1, std::numeric_limits<double>::quiet_NaN()}) {
    try {
      HlipParams{{0.95, 0.3}, bad}.Validate();
      ADD_FAILURE() << "no throw for " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("dsp_time_s"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("[0, 1]"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((HlipParams{{0.0, 0.3}, 0.1}.Validate()), InputError);
  EXPECT_THROW((HlipParams{{0.95, 5.0}, 0.1}.Validate()), InputError);
}

}  // namespace
}  // namespace lipwalk::lip
