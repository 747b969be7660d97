#include "app/walk_setup.h"

#include <utility>

namespace lipwalk::app {
namespace {

control::JointGains Gains(const config::PdGains& gains) {
  return control::JointGains{gains.kp, gains.kd};
}

}  // namespace

config::WalkConfig ResolveWalkConfig(const std::string& config_path,
                                     const std::vector<std::string>& overrides,
                                     double duration_s) {
  config::WalkConfig walk_config =
      config_path.empty() ? config::DemoConfig() : config::LoadWalkConfig(config_path);
  for (const std::string& assignment : overrides) {
    config::ApplyOverride(walk_config, assignment, "--set " + assignment);
  }
  if (duration_s > 0.0) {
    config::ApplyOverride(walk_config, "sim.duration_s=" + std::to_string(duration_s),
                          "--duration");
  }
  return walk_config;
}

control::WalkingSettings ToWalkingSettings(const config::WalkConfig& config) {
  control::WalkingSettings s;
  const config::GaitConfig& gait = config.gait;
  s.step_time_s = gait.step_time_s;
  s.step_width_m = gait.step_width_m;
  s.com_height_m = gait.com_height_m;
  s.swing_clearance_m = gait.swing_clearance_m;
  s.landing_depth_m = gait.landing_depth_m;
  s.touchdown_min_phase = gait.touchdown_min_phase;
  s.swing_horizontal_finish_phase = gait.swing_horizontal_finish_phase;
  s.late_touchdown_phase = gait.late_touchdown_phase;
  s.stand_s = gait.stand_s;
  s.step_in_place_s = gait.step_in_place_s;
  s.turn_lookahead_steps = gait.turn_lookahead_steps;

  const config::EnvelopeConfig& envelope = config.envelope;
  s.envelope.max_forward_mps = envelope.max_forward_mps;
  s.envelope.max_backward_mps = envelope.max_backward_mps;
  s.envelope.max_lateral_mps = envelope.max_lateral_mps;
  s.envelope.max_yaw_rate_radps = envelope.max_yaw_rate_radps;
  s.envelope.acceleration_limit_mps2 = envelope.acceleration_mps2;
  s.envelope.yaw_acceleration_limit_radps2 = envelope.yaw_acceleration_radps2;

  s.adapt_sagittal = config.footstep.sagittal.adapt;
  s.adapt_frontal = config.footstep.frontal.adapt;
  s.velocity_source = config.footstep.velocity_source == config::VelocitySource::kComVelocity
                          ? control::VelocitySource::kComVelocity
                          : control::VelocitySource::kAngularMomentum;
  for (auto [gain, plane] : {std::pair{config.footstep.sagittal_gain, &s.sagittal_gain},
                             std::pair{config.footstep.frontal_gain, &s.frontal_gain}}) {
    plane->kind = gain == config::FootstepGain::kLqr ? lip::StepGainKind::kLqr
                                                     : lip::StepGainKind::kDeadbeat;
    plane->q_position = config.footstep.lqr_q_position;
    plane->q_velocity = config.footstep.lqr_q_velocity;
    plane->r_placement = config.footstep.lqr_r_placement;
  }
  s.regulator.hidden_units = config.regulator.hidden_units;
  s.regulator.learning_rate = config.regulator.learning_rate;
  s.regulator.phi_max_m = config.regulator.output_limit_m;

  const config::IkConfig& ik = config.ik;
  s.reference_integration =
      ik.reference_integration == config::ReferenceIntegration::kMeasured
          ? control::ReferenceIntegration::kMeasured
          : control::ReferenceIntegration::kPreviousReference;
  s.max_reference_offset_rad = ik.max_reference_offset_rad;
  s.ik.com_height = {ik.com_height_weight, ik.com_height_gain};
  s.ik.com_horizontal = {ik.com_xy_weight, ik.com_xy_gain};
  s.ik.com_horizontal_standing = {ik.com_xy_weight_standing, ik.com_xy_gain_standing};
  s.ik.torso_orientation = {ik.torso_weight, ik.torso_gain};
  s.ik.swing_position = {ik.swing_position_weight, ik.swing_position_gain};
  s.ik.swing_orientation = {ik.swing_orientation_weight, ik.swing_orientation_gain};
  s.ik.posture.weight = ik.posture_weight;
  s.ik.arm_posture.weight = ik.arm_posture_weight;
  s.ik.damping = ik.damping;

  const config::PdConfig& pd = config.pd;
  s.hip_roll = Gains(pd.hip_roll);
  s.hip_yaw = Gains(pd.hip_yaw);
  s.hip_pitch = Gains(pd.hip_pitch);
  s.knee = Gains(pd.knee);
  s.ankle = Gains(pd.ankle);
  s.arm = Gains(pd.arm);
  s.stance_kd_ramp_s = pd.stance_kd_ramp_s;
  return s;
}

sim::WalkScenario ToScenario(const config::WalkConfig& config) {
  sim::WalkScenario scenario;
  scenario.duration_s = config.sim.duration_s;
  scenario.seed = config.sim.seed;
  scenario.regulator_seed = config.regulator.seed;
  scenario.model_path = config.sim.model;
  scenario.log_rate_hz = config.sim.log_rate_hz;
  scenario.friction = config.sim.friction;
  scenario.stop_at_end_s = config.sim.stop_at_end_s;
  scenario.command.clear();
  for (const config::CommandSegment& segment : config.command) {
    scenario.command.push_back(
        {segment.t_s, segment.vx_mps, segment.vy_mps, segment.yaw_rate_radps});
  }
  if (scenario.command.empty()) scenario.command.push_back({});
  for (const config::Disturbance& push : config.disturbances) {
    scenario.disturbances.push_back(
        {push.t_s, Eigen::Vector3d(push.force_N[0], push.force_N[1], push.force_N[2]),
         push.duration_s});
  }
  return scenario;
}

}  // namespace lipwalk::app
