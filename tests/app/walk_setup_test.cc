// The configuration's defaults are the controller's defaults: `lipwalk walk` with no config
// must run exactly the controller that the closed-loop tests in tests/sim run.

#include "app/walk_setup.h"
#include "common/data_dir.h"

#include <gtest/gtest.h>

namespace lipwalk::app {
namespace {

void ExpectSameGains(const control::JointGains& a, const control::JointGains& b, const char* name) {
  EXPECT_EQ(a.kp_Nm_per_rad, b.kp_Nm_per_rad) << name;
  EXPECT_EQ(a.kd_Nms_per_rad, b.kd_Nms_per_rad) << name;
}

void ExpectSameTask(const ik::TaskWeight& a, const ik::TaskWeight& b, const char* name) {
  EXPECT_EQ(a.weight, b.weight) << name;
  EXPECT_EQ(a.gain_per_s, b.gain_per_s) << name;
}

TEST(WalkSetupTest, ConfigDefaultsAreTheControllerDefaults) {
  const control::WalkingSettings from_config = ToWalkingSettings(config::WalkConfig{});
  const control::WalkingSettings defaults;
  EXPECT_EQ(from_config.envelope.max_forward_mps, defaults.envelope.max_forward_mps);
  EXPECT_EQ(from_config.envelope.max_backward_mps, defaults.envelope.max_backward_mps);
  EXPECT_EQ(from_config.envelope.max_lateral_mps, defaults.envelope.max_lateral_mps);
  EXPECT_EQ(from_config.envelope.max_yaw_rate_radps, defaults.envelope.max_yaw_rate_radps);
  EXPECT_EQ(from_config.envelope.acceleration_limit_mps2,
            defaults.envelope.acceleration_limit_mps2);
  EXPECT_EQ(from_config.envelope.yaw_acceleration_limit_radps2,
            defaults.envelope.yaw_acceleration_limit_radps2);
  EXPECT_EQ(from_config.step_time_s, defaults.step_time_s);
  EXPECT_EQ(from_config.step_width_m, defaults.step_width_m);
  EXPECT_EQ(from_config.com_height_m, defaults.com_height_m);
  EXPECT_EQ(from_config.swing_clearance_m, defaults.swing_clearance_m);
  EXPECT_EQ(from_config.landing_depth_m, defaults.landing_depth_m);
  EXPECT_EQ(from_config.touchdown_min_phase, defaults.touchdown_min_phase);
  EXPECT_EQ(from_config.swing_horizontal_finish_phase, defaults.swing_horizontal_finish_phase);
  EXPECT_EQ(from_config.late_touchdown_phase, defaults.late_touchdown_phase);
  EXPECT_EQ(from_config.stand_s, defaults.stand_s);
  EXPECT_EQ(from_config.step_in_place_s, defaults.step_in_place_s);
  EXPECT_EQ(from_config.turn_lookahead_steps, defaults.turn_lookahead_steps);
  EXPECT_EQ(from_config.adapt_sagittal, defaults.adapt_sagittal);
  EXPECT_EQ(from_config.adapt_frontal, defaults.adapt_frontal);
  EXPECT_EQ(from_config.velocity_source, defaults.velocity_source);
  EXPECT_EQ(from_config.regulator.hidden_units, defaults.regulator.hidden_units);
  EXPECT_EQ(from_config.regulator.learning_rate, defaults.regulator.learning_rate);
  EXPECT_EQ(from_config.regulator.phi_max_m, defaults.regulator.phi_max_m);
  EXPECT_EQ(from_config.reference_integration, defaults.reference_integration);
  EXPECT_EQ(from_config.max_reference_offset_rad, defaults.max_reference_offset_rad);
  ExpectSameTask(from_config.ik.com_height, defaults.ik.com_height, "com_height");
  ExpectSameTask(from_config.ik.com_horizontal, defaults.ik.com_horizontal, "com_xy");
  ExpectSameTask(from_config.ik.com_horizontal_standing, defaults.ik.com_horizontal_standing,
                 "com_xy_standing");
  ExpectSameTask(from_config.ik.torso_orientation, defaults.ik.torso_orientation, "torso");
  ExpectSameTask(from_config.ik.swing_position, defaults.ik.swing_position, "swing_position");
  ExpectSameTask(from_config.ik.swing_orientation, defaults.ik.swing_orientation,
                 "swing_orientation");
  EXPECT_EQ(from_config.ik.posture.weight, defaults.ik.posture.weight);
  EXPECT_EQ(from_config.ik.arm_posture.weight, defaults.ik.arm_posture.weight);
  EXPECT_EQ(from_config.ik.damping, defaults.ik.damping);
  ExpectSameGains(from_config.hip_roll, defaults.hip_roll, "hip_roll");
  ExpectSameGains(from_config.hip_yaw, defaults.hip_yaw, "hip_yaw");
  ExpectSameGains(from_config.hip_pitch, defaults.hip_pitch, "hip_pitch");
  ExpectSameGains(from_config.knee, defaults.knee, "knee");
  ExpectSameGains(from_config.ankle, defaults.ankle, "ankle");
  ExpectSameGains(from_config.arm, defaults.arm, "arm");
  EXPECT_EQ(from_config.stance_kd_ramp_s, defaults.stance_kd_ramp_s);
}

TEST(WalkSetupTest, TheShippedDemoFileIsTheBuiltInDemo) {
  const config::WalkConfig from_file =
      config::LoadWalkConfig((DataDir() / "configs" / "demo.yaml").string());
  EXPECT_TRUE(from_file == config::DemoConfig());
}

}  // namespace
}  // namespace lipwalk::app
