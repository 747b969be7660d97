// The wired controller without a simulator: torques are held on an invalid (non-finite or stale)
// measurement, a burst of them ends in damping, the clock is the measurement's, and a tick
// allocates nothing on the heap.

#include "control/walking_controller.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "control_testing.h"
#include "lip/lip_model.h"

// Operator new, mju_malloc and (outside the sanitizers) malloc are counted, once per executable.
#include "../common/heap_counter.h"
#include "../common/mujoco_heap_hook.h"

namespace lipwalk::control {
namespace {

using test_support::HeapAllocations;
using testing::Model;
using testing::StandingMeasurement;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Without a simulator there is no truth: the controller estimates on board.
WalkingSettings Onboard() {
  WalkingSettings settings;
  settings.estimator = estimation::EstimatorKind::kOnboard;
  return settings;
}

TEST(WalkingControllerTest, AnInvalidMeasurementHoldsTheLastTorquesAndIsCounted) {
  std::mt19937_64 rng(7);
  WalkingController controller(Model(), Onboard(), rng);
  Measurement m = StandingMeasurement();
  TorqueCommand last;
  for (int tick = 0; tick < 50; ++tick) {
    m.time_s = tick * 0.001;
    last = controller.Step(m, WalkCommand{});
  }
  Measurement bad = m;
  bad.time_s += 0.001;
  bad.joint_velocity_radps(4) = kNaN;
  const TorqueCommand held = controller.Step(bad, WalkCommand{});
  EXPECT_EQ(held.torque_Nm, last.torque_Nm);
  EXPECT_EQ(controller.telemetry().invalid_measurements, 1);
  EXPECT_EQ(controller.telemetry().mode, GaitMode::kStanding);
  // A valid one resets the run of invalid ones.
  m.time_s = bad.time_s + 0.001;
  controller.Step(m, WalkCommand{});
  EXPECT_EQ(controller.telemetry().consecutive_invalid_measurements, 0);
}

TEST(WalkingControllerTest, AMeasurementThatIsNotNewerIsInvalid) {
  std::mt19937_64 rng(7);
  WalkingController controller(Model(), Onboard(), rng);
  Measurement m = StandingMeasurement(1.0);
  const TorqueCommand first = controller.Step(m, WalkCommand{});
  // The same time again (a stale sample), then an older one: held, counted.
  EXPECT_EQ(controller.Step(m, WalkCommand{}).torque_Nm, first.torque_Nm);
  m.time_s = 0.999;
  EXPECT_EQ(controller.Step(m, WalkCommand{}).torque_Nm, first.torque_Nm);
  EXPECT_EQ(controller.telemetry().invalid_measurements, 2);
  m.time_s = 1.001;
  controller.Step(m, WalkCommand{});
  EXPECT_EQ(controller.telemetry().consecutive_invalid_measurements, 0);
}

TEST(WalkingControllerTest, ARunOfInvalidMeasurementsEndsInDamping) {
  std::mt19937_64 rng(7);
  const WalkingSettings settings = Onboard();
  WalkingController controller(Model(), settings, rng);
  Measurement m = StandingMeasurement();
  controller.Step(m, WalkCommand{});
  Measurement bad = m;
  bad.imu_orientation_W.coeffs()(0) = kNaN;
  bad.joint_velocity_radps.setConstant(0.5);
  bad.joint_velocity_radps(2) = kNaN;
  for (int i = 0; i < kMaxConsecutiveInvalidMeasurements; ++i) controller.Step(bad, WalkCommand{});
  EXPECT_TRUE(controller.telemetry().invalid_measurement_fault);
  EXPECT_EQ(controller.telemetry().mode, GaitMode::kDamping);
  const TorqueCommand& torque = controller.Step(bad, WalkCommand{});
  EXPECT_EQ(torque.torque_Nm(2), 0.0);  // its rate is not finite
  EXPECT_DOUBLE_EQ(torque.torque_Nm(0), -settings.pd.damping_mode_kd_Nms_per_rad * 0.5);
  // Damping is for good, whatever comes next.
  controller.Step(m, WalkCommand{});
  EXPECT_EQ(controller.telemetry().mode, GaitMode::kDamping);
}

TEST(WalkingControllerTest, StandsThenStepsOnTheMeasurementsClock) {
  std::mt19937_64 rng(7);
  const WalkingSettings settings = Onboard();
  WalkingController controller(Model(), settings, rng);
  Measurement m = StandingMeasurement(5.0);  // the clock need not start at zero
  const int ticks = static_cast<int>(std::lround(settings.gait.stand_s / 0.001));
  for (int tick = 0; tick < ticks; ++tick) {
    m.time_s = 5.0 + tick * 0.001;
    controller.Step(m, WalkCommand{});
    ASSERT_EQ(controller.telemetry().mode, GaitMode::kStanding) << tick;
  }
  m.time_s = 5.0 + settings.gait.stand_s;
  controller.Step(m, WalkCommand{});
  EXPECT_EQ(controller.telemetry().mode, GaitMode::kStepping);
  EXPECT_EQ(controller.telemetry().stance, robot::Side::kLeft);
}

// gait.planned_touchdown_phase: the footstep law's orbit is the one of steps that last that share
// of T (the switch comes early, the foot having met the ground).
TEST(WalkingControllerTest, TheLipPlansTheStepToItsPlannedTouchdown) {
  for (double planned : {1.0, 0.85}) {
    std::mt19937_64 rng(7);
    WalkingSettings settings = Onboard();
    settings.gait.step_in_place_s = 0.0;
    settings.gait.planned_touchdown_phase = planned;
    settings.gait.timing.shortening_s_per_mps = 0.0;  // T stays step_time_s
    WalkingController controller(Model(), settings, rng);
    Measurement m = StandingMeasurement(0.0);
    // 0.05 m/s is reached within 0.1 s at the command's rate limit; the first (half) step ends
    // on the standing measurement's contact, and the second is not frozen yet 0.2 s in.
    const int ticks = static_cast<int>(std::lround((settings.gait.stand_s + 0.2) / 0.001));
    for (int tick = 0; tick <= ticks; ++tick) {
      m.time_s = tick * 0.001;
      controller.Step(m, WalkCommand{0.05, 0.0, 0.0});
    }
    const ControllerTelemetry& t = controller.telemetry();
    ASSERT_EQ(t.mode, GaitMode::kStepping);
    const double vx = t.command_applied.vx_mps;
    ASSERT_DOUBLE_EQ(vx, 0.05);
    ASSERT_EQ(t.steps, 1);
    const lip::LipParams lip{settings.gait.com_height_m, planned * settings.gait.step_time_s};
    const lip::P1Target orbit = lip::P1TargetFor(lip, vx);
    EXPECT_NEAR(t.x_star.x(), orbit.x_star.x(), 1e-12) << planned;
    EXPECT_NEAR(t.x_star.y(), orbit.x_star.y(), 1e-12) << planned;
  }
}

// gait.landing_depth_m_per_mps: the swing target sinks with the applied forward speed only.
TEST(WalkingControllerTest, TheLandingIsDeeperWalkingForward) {
  const auto swing_target_z = [](double depth_per_mps, double vx_mps) {
    std::mt19937_64 rng(7);
    WalkingSettings settings = Onboard();
    settings.gait.step_in_place_s = 0.0;
    settings.gait.landing_depth_m_per_mps = depth_per_mps;
    WalkingController controller(Model(), settings, rng);
    Measurement m = StandingMeasurement(0.0);
    const int ticks = static_cast<int>(std::lround((settings.gait.stand_s + 0.2) / 0.001));
    for (int tick = 0; tick <= ticks; ++tick) {
      m.time_s = tick * 0.001;
      controller.Step(m, WalkCommand{vx_mps, 0.0, 0.0});
    }
    EXPECT_EQ(controller.telemetry().mode, GaitMode::kStepping);
    EXPECT_DOUBLE_EQ(controller.telemetry().command_applied.vx_mps, vx_mps);
    return controller.telemetry().swing_target_W.z();
  };
  EXPECT_NEAR(swing_target_z(0.03, 0.05) - swing_target_z(0.0, 0.05), -0.03 * 0.05, 1e-12);
  EXPECT_EQ(swing_target_z(0.03, -0.05), swing_target_z(0.0, -0.05));
}

TEST(WalkingControllerTest, ATickAllocatesNothingOnTheHeap) {
  // Both gain kinds: with the speed schedule the step time changes while the command ramps, and
  // the gains (an LQR solve for lqr) are remade in the tick at the next step's start.
  for (const lip::StepGainKind kind : {lip::StepGainKind::kDeadbeat, lip::StepGainKind::kLqr}) {
    SCOPED_TRACE(kind == lip::StepGainKind::kLqr ? "lqr" : "deadbeat");
    std::mt19937_64 rng(7);
    WalkingSettings settings = Onboard();
    settings.footstep.sagittal_gain = kind;
    settings.footstep.frontal_gain = kind;
    ASSERT_GT(settings.gait.timing.shortening_s_per_mps, 0.0);
    WalkingController controller(Model(), settings, rng);
    Measurement m = StandingMeasurement();
    // Standing and stepping ticks (the feet report contact: steps end at touchdown_min_phase).
    for (int tick = 0; tick < 20; ++tick) {
      m.time_s = tick * 0.001;
      controller.Step(m, WalkCommand{0.2, 0.0, 0.1});
    }
    const long before = HeapAllocations();
    const int ticks = static_cast<int>(
        std::lround((settings.gait.stand_s + settings.gait.step_in_place_s + 1.0) / 0.001));
    for (int tick = 20; tick < ticks; ++tick) {
      m.time_s = tick * 0.001;
      controller.Step(m, WalkCommand{0.2, 0.0, 0.1});
    }
    EXPECT_EQ(controller.telemetry().mode, GaitMode::kStepping);
    EXPECT_GT(controller.telemetry().steps, 0);
    // The applied command ramped while stepping: the nominal step time (and the gains) changed.
    EXPECT_GT(controller.telemetry().command_applied.vx_mps, 0.1);
    EXPECT_EQ(HeapAllocations() - before, 0);
  }
}

}  // namespace
}  // namespace lipwalk::control
