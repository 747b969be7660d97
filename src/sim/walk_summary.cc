#include "sim/walk_summary.h"

#include <nlohmann/json.hpp>

namespace lipwalk::sim {
namespace {

nlohmann::json SegmentJson(const SegmentResult& s) {
  // The measured values only for a segment the run completed; null otherwise.
  auto measured = [&s](double value) {
    return s.complete ? nlohmann::json(value) : nlohmann::json();
  };
  nlohmann::json json = {{"t_start_s", s.t_start_s},
                         {"t_end_s", s.t_end_s},
                         {"cmd_vx_mps", s.cmd_vx_mps},
                         {"cmd_vy_mps", s.cmd_vy_mps},
                         {"cmd_yaw_rate_radps", s.cmd_yaw_rate_radps},
                         {"window_start_s", s.window_start_s},
                         {"complete", s.complete},
                         {"mean_vx_mps", measured(s.mean_vx_mps)},
                         {"mean_vy_mps", measured(s.mean_vy_mps)},
                         {"error_vx_mps", measured(s.error_vx_mps)},
                         {"error_vy_mps", measured(s.error_vy_mps)},
                         {"mean_yaw_rate_radps", measured(s.mean_yaw_rate_radps)},
                         {"error_yaw_rate_radps", measured(s.error_yaw_rate_radps)}};
  return json;
}

nlohmann::json TimingJson(const ContactTiming& t) {
  return {{"events", t.events},
          {"matched", t.matched},
          {"mean_error_ms", t.mean_error_ms},
          {"mean_abs_error_ms", t.mean_abs_error_ms},
          {"worst_abs_error_ms", t.worst_abs_error_ms}};
}

}  // namespace

std::string SummaryJson(const WalkSummary& summary) {
  nlohmann::json json;
  json["fell"] = summary.fell;
  json["fall_time_s"] = summary.fell ? nlohmann::json(summary.fall_time_s) : nlohmann::json();
  json["duration_s"] = summary.duration_s;
  json["steps"] = summary.steps;
  json["stopped"] = summary.stopped;
  json["max_horizontal_drift_m"] = summary.max_horizontal_drift_m;
  json["mean_lateral_error_after_10s"] = summary.mean_lateral_error;
  json["realtime_factor"] = summary.realtime_factor;
  json["controller_share"] = summary.controller_share;
  json["physics_share"] = summary.physics_share;
  json["max_loop_closure_error_m"] = summary.max_loop_closure_error_m;
  json["wall_time_s"] = summary.wall_time_s;
  json["fault_stop"] = summary.fault_stop;
  json["fault_time_s"] =
      summary.fault_stop ? nlohmann::json(summary.fault_time_s) : nlohmann::json();
  nlohmann::json segments = nlohmann::json::array();
  for (const SegmentResult& s : summary.segments) segments.push_back(SegmentJson(s));
  json["segments"] = segments;
  const control::ControllerTelemetry& c = summary.counters;
  json["safety"] = {{"qp_failures", c.qp_failures},
                    {"torque_saturations", c.torque_saturations},
                    {"footstep_clamps", c.footstep_clamps},
                    {"reference_clamps", c.reference_clamps},
                    {"late_touchdowns", c.late_touchdowns},
                    {"early_touchdowns", c.early_touchdowns},
                    {"retimed_steps", c.retimed_steps},
                    {"invalid_measurements", c.invalid_measurements},
                    {"invalid_measurements_limit", control::kMaxConsecutiveInvalidMeasurements},
                    {"invalid_measurement_fault", c.invalid_measurement_fault},
                    {"command_clamps", c.command_clamps},
                    {"velocity_trim_limits", c.velocity_trim_limits},
                    {"tick_overruns", summary.tick_overruns},
                    {"max_tick_ms", 1e3 * summary.max_tick_s}};
  const EstimationResult& e = summary.estimation;
  json["estimation"] = {{"estimator", summary.estimator},
                        {"samples", e.samples},
                        {"velocity_rmse_mps", e.velocity_rmse_mps},
                        {"horizontal_velocity_rmse_mps", e.horizontal_velocity_rmse_mps},
                        {"used_velocity_rmse_mps", e.used_velocity_rmse_mps},
                        {"odometry_velocity_rmse_mps", e.odometry_velocity_rmse_mps},
                        {"odometry_measurements", e.odometry_measurements},
                        {"odometry_rejections", e.odometry_rejections},
                        {"position_drift_m", e.position_drift_m},
                        {"max_position_drift_m", e.max_position_drift_m},
                        {"vertical_drift_m", e.vertical_drift_m},
                        {"distance_walked_m", e.distance_walked_m},
                        {"touchdown", TimingJson(e.touchdown)},
                        {"liftoff", TimingJson(e.liftoff)}};
  return json.dump(2);
}

}  // namespace lipwalk::sim
