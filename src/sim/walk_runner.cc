#include "sim/walk_runner.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <mutex>
#include <random>

#include "common/error.h"
#include "sim/mujoco_robot.h"

namespace lipwalk::sim {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kFallTorsoHeight_m = 0.55;
constexpr double kFallTiltCos = 0.6427876;  // torso z axis more than 50 deg from vertical
constexpr double kDampingAfterFall_s = 0.5;

const CommandSegment& ActiveSegment(const std::vector<CommandSegment>& schedule, double t_s) {
  std::size_t active = 0;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    if (schedule[i].t_s <= t_s) active = i;
  }
  return schedule[active];
}

Eigen::Vector3d DisturbanceForce(const std::vector<Disturbance>& pushes, double t_s) {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  for (const Disturbance& push : pushes) {
    if (t_s >= push.t_s && t_s < push.t_s + push.duration_s) force += push.force_N;
  }
  return force;
}

const char* kLegJointColumns[] = {"hip_roll", "hip_yaw", "hip_pitch", "knee", "ankle_pitch",
                                  "ankle_roll"};

// MuJoCo's XML parser is not documented as thread-safe: models are loaded one at a time, so that
// walks may run on several threads (each with its own models and data).
std::mutex& ModelLoadMutex() {
  static std::mutex mutex;
  return mutex;
}

// The fault injection: one field per tick is made NaN or +-Inf, cycling through the fields.
void CorruptMeasurement(long fault_tick, control::Measurement* m) {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  const double value = bad[fault_tick % 3];
  const int joint = static_cast<int>(fault_tick % control::kActuatorCount);
  switch (fault_tick % 5) {
    case 0: m->joint_position_rad(joint) = value; break;
    case 1: m->joint_velocity_radps(joint) = value; break;
    case 2: m->imu_orientation_W.coeffs()(static_cast<int>(fault_tick % 4)) = value; break;
    case 3: m->imu_angular_velocity_B(static_cast<int>(fault_tick % 3)) = value; break;
    default: m->base_position_W(static_cast<int>(fault_tick % 3)) = value; break;
  }
}

struct Sample {
  double t_s;
  Eigen::Vector2d base_xy;
  double heading_rad;   // the controller's commanded heading
  double base_yaw_rad;  // unwrapped
};

}  // namespace

void ApplyWorld(const WalkScenario& scenario, robot::RobotModel* world) {
  mjModel& m = world->mutable_mj();
  const int terrain_geom = mj_name2id(&m, mjOBJ_GEOM, "terrain");
  std::vector<int> ground{world->floor_geom(), world->foot_geom(robot::Side::kLeft),
                          world->foot_geom(robot::Side::kRight)};
  if (terrain_geom >= 0) ground.push_back(terrain_geom);
  for (int geom : ground) m.geom_friction[3 * geom] = scenario.friction;

  const WorldMismatch& mismatch = scenario.mismatch;
  if (mismatch.torso_payload_kg != 0.0 || !mismatch.torso_com_offset_m.isZero()) {
    const int torso = world->torso_body();
    const double mass = m.body_mass[torso];
    const double new_mass = mass + mismatch.torso_payload_kg;
    if (!(new_mass > 0.0)) {
      throw InputError("payload " + std::to_string(mismatch.torso_payload_kg) +
                       " kg leaves the torso without mass");
    }
    m.body_mass[torso] = new_mass;
    for (int i = 0; i < 3; ++i) {
      m.body_inertia[3 * torso + i] *= new_mass / mass;
      m.body_ipos[3 * torso + i] += mismatch.torso_com_offset_m(i);
    }
    // Subtree masses and the other constants derived from the masses.
    robot::RobotData scratch(*world);
    mj_setConst(&m, &scratch.mj());
  }

  const Terrain& terrain = scenario.terrain;
  if (terrain.kind == TerrainKind::kFlat && terrain_geom < 0) return;  // the scene's floor
  if (terrain_geom < 0 || m.geom_type[terrain_geom] != mjGEOM_HFIELD) {
    throw InputError("model file '" + world->path() +
                     "': sloped or rough terrain needs a height field geom named 'terrain' "
                     "(use models/scene_terrain.xml)");
  }
  const int field = m.geom_dataid[terrain_geom];
  const int rows = m.hfield_nrow[field];
  const int cols = m.hfield_ncol[field];
  const double rx = m.hfield_size[4 * field + 0];
  const double ry = m.hfield_size[4 * field + 1];
  const double elevation = m.hfield_size[4 * field + 2];
  const double x0 = m.geom_pos[3 * terrain_geom + 0];
  const double y0 = m.geom_pos[3 * terrain_geom + 1];
  const double z0 = m.geom_pos[3 * terrain_geom + 2];
  std::mt19937_64 rng(scenario.seed);
  std::uniform_real_distribution<double> bump(0.0, terrain.bump_height_m);
  // Rough: one height per square cell, drawn row by row in a fixed order (seeded).
  const double cell = std::max(terrain.bump_cell_m, 1e-3);
  const int cells_x = static_cast<int>(std::ceil(2.0 * rx / cell)) + 1;
  const int cells_y = static_cast<int>(std::ceil(2.0 * ry / cell)) + 1;
  std::vector<double> cell_height;
  if (terrain.kind == TerrainKind::kRough) {
    cell_height.resize(static_cast<std::size_t>(cells_x) * cells_y);
    for (double& h : cell_height) h = bump(rng);
  }
  const double slope = std::tan(terrain.slope_deg * M_PI / 180.0);
  float* data = m.hfield_data + m.hfield_adr[field];
  for (int r = 0; r < rows; ++r) {
    const double y = y0 + ry * (2.0 * r / (rows - 1) - 1.0);
    for (int c = 0; c < cols; ++c) {
      const double x = x0 + rx * (2.0 * c / (cols - 1) - 1.0);
      double height = 0.0;
      if (x >= terrain.start_x_m) {
        if (terrain.kind == TerrainKind::kSlope) {
          height = (x - terrain.start_x_m) * slope;
        } else {
          const int cx = std::clamp(static_cast<int>((x - (x0 - rx)) / cell), 0, cells_x - 1);
          const int cy = std::clamp(static_cast<int>((y - (y0 - ry)) / cell), 0, cells_y - 1);
          height = cell_height[static_cast<std::size_t>(cy) * cells_x + cx];
        }
      }
      // World height z0 + data * elevation; beyond the field's range the ground stays level.
      const double normalized = std::clamp((height - z0) / elevation, 0.0, 1.0);
      data[r * cols + c] = static_cast<float>(normalized);
    }
  }
}

bool TorsoFallen(const mjData& d) {
  const Eigen::Quaterniond orientation(d.qpos[3], d.qpos[4], d.qpos[5], d.qpos[6]);
  const double tilt_cos = orientation.toRotationMatrix()(2, 2);
  return d.qpos[2] < kFallTorsoHeight_m || tilt_cos < kFallTiltCos;
}

WalkSummary RunWalk(const WalkScenario& scenario, const control::WalkingSettings& settings,
                    const RunOptions& options) {
  const std::string model_path =
      scenario.model_path.empty() ? robot::RobotModel::DefaultScenePath() : scenario.model_path;
  // The simulated world and the controller's model are separate: experiments may change one
  // (friction, payload) without the controller knowing.
  std::unique_lock<std::mutex> load_lock(ModelLoadMutex());
  robot::RobotModel world = robot::RobotModel::Load(model_path);
  const robot::RobotModel controller_model = robot::RobotModel::Load(model_path);
  load_lock.unlock();
  ApplyWorld(scenario, &world);
  MujocoRobot robot(world);
  robot.SetNoise(MujocoRobot::Noise{scenario.noise.encoder_rad,
                                    scenario.noise.encoder_velocity_radps,
                                    scenario.noise.imu_tilt_rad, scenario.noise.gyro_radps},
                 scenario.seed);
  robot.SetActuationDelay(scenario.actuation_delay_ticks);
  std::mt19937_64 rng(scenario.regulator_seed);
  control::WalkingController controller(controller_model, settings, rng);

  std::ofstream log;
  std::filesystem::path out_dir(options.out_dir);
  if (!options.out_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(out_dir, error);
    if (error) throw RunError("cannot create output folder '" + options.out_dir + "': " +
                              error.message());
    for (const char* name : {"log.csv", "summary.json"}) {
      std::filesystem::remove(out_dir / name, error);  // never leave an old result beside a new run
    }
    log.open(out_dir / "log.csv.partial");
    if (!log) throw RunError("cannot write '" + (out_dir / "log.csv.partial").string() + "'");
    log << "t,base_x,base_y,base_z,base_yaw,base_vx,base_vy,com_x,com_y,com_z,cmd_vx,cmd_vy,"
           "cmd_applied_vx,cmd_applied_vy,stance,mode,steps,lateral_error,sagittal_error,"
           "lip_x_p,lip_x_v,lip_y_p,lip_y_v,x_star_p,x_star_v,y_star_p,y_star_v,u_x,u_y,"
           "phi_x,phi_y,stance_foot_x,stance_foot_y,push_fx,push_fy,push_fz,qp_status,"
           "swing_x,swing_y,swing_z,swing_ref_x,swing_ref_y,swing_ref_z,base_roll,base_pitch,"
           "heading,cmd_yaw_rate,cmd_applied_yaw_rate,stance_foot_yaw";
    for (const char* side : {"left", "right"}) {
      for (const char* joint : kLegJointColumns) {
        log << ",q_" << side << "_" << joint << ",qd_" << side << "_" << joint << ",tau_" << side
            << "_" << joint;
      }
    }
    log << "\n" << std::setprecision(6);
  }

  WalkSummary summary;
  const int log_every = std::max(1, static_cast<int>(std::lround(1000.0 / scenario.log_rate_hz)));
  const long total_ticks = std::lround(scenario.duration_s / robot.control_dt_s());
  std::vector<Sample> samples;
  samples.reserve(static_cast<std::size_t>(total_ticks / 10 + 2));
  double controller_seconds = 0.0;
  double lateral_error_sum = 0.0;
  int lateral_error_count = 0;
  int last_steps = 0;
  const Clock::time_point wall_start = Clock::now();
  double next_progress_s = 10.0;
  double damping_until_s = -1.0;
  bool warned_command = false;
  int fault_ticks_done = 0;
  control::Measurement corrupted;
  summary.start_xy_m = Eigen::Map<const Eigen::Vector2d>(robot.data().mj().qpos);

  for (long tick = 0; tick < total_ticks; ++tick) {
    robot.BeginTick();
    const control::Measurement* read = &robot.Read();
    if (scenario.fault.ticks > 0 && read->time_s >= scenario.fault.t_s - 1e-9 &&
        fault_ticks_done < scenario.fault.ticks) {
      corrupted = *read;
      CorruptMeasurement(fault_ticks_done++, &corrupted);
      read = &corrupted;
    }
    const control::Measurement& measurement = *read;
    const double t_s = robot.time_s();
    const CommandSegment& segment = ActiveSegment(scenario.command, t_s);
    const Eigen::Vector3d push = DisturbanceForce(scenario.disturbances, t_s);
    if (scenario.stop_at_end_s > 0.0 && t_s >= scenario.duration_s - scenario.stop_at_end_s) {
      controller.RequestStop();
    }
    robot.SetTorsoForce(push);

    const Clock::time_point control_start = Clock::now();
    const control::TorqueCommand& torque =
        controller.Step(measurement, control::WalkCommand{segment.vx_mps, segment.vy_mps,
                                                           segment.yaw_rate_radps});
    const double tick_s = std::chrono::duration<double>(Clock::now() - control_start).count();
    controller_seconds += tick_s;
    summary.max_tick_s = std::max(summary.max_tick_s, tick_s);
    if (tick_s > robot.control_dt_s()) ++summary.tick_overruns;
    robot.Write(torque);
    robot.FinishTick();

    const control::ControllerTelemetry& telemetry = controller.telemetry();
    if (telemetry.command_clamps > 0 && !warned_command) {
      warned_command = true;
      std::cerr << "lipwalk: warning: t = " << t_s << " s: command vx "
                << telemetry.command_requested.vx_mps << " m/s, vy "
                << telemetry.command_requested.vy_mps << " m/s, yaw rate "
                << telemetry.command_requested.yaw_rate_radps
                << " rad/s is outside the controller's envelope vx in ["
                << -settings.envelope.max_backward_mps << ", " << settings.envelope.max_forward_mps
                << "], |vy| <= " << settings.envelope.max_lateral_mps
                << " m/s, |yaw rate| <= " << settings.envelope.max_yaw_rate_radps
                << " rad/s: clamped to it (every such tick is counted in summary.json "
                   "safety.command_clamps)\n";
    }
    if (telemetry.steps != last_steps) {
      last_steps = telemetry.steps;
      if (t_s >= 10.0) {
        lateral_error_sum += telemetry.last_error_y.norm();
        ++lateral_error_count;
      }
    }
    const mjData& d = robot.data().mj();
    const Eigen::Vector2d base_xy(d.qpos[0], d.qpos[1]);
    summary.max_horizontal_drift_m =
        std::max(summary.max_horizontal_drift_m, (base_xy - summary.start_xy_m).norm());
    const Eigen::Matrix3d base_rotation_W =
        Eigen::Quaterniond(d.qpos[3], d.qpos[4], d.qpos[5], d.qpos[6]).toRotationMatrix();
    const double base_yaw_rad = robot::YawOf(base_rotation_W);
    if (tick % 10 == 0) {
      double unwrapped = base_yaw_rad;
      if (!samples.empty()) {
        const double previous = samples.back().base_yaw_rad;
        unwrapped = previous + std::remainder(base_yaw_rad - previous, 2.0 * EIGEN_PI);
      }
      samples.push_back(Sample{d.time, base_xy, telemetry.heading_rad, unwrapped});
    }

    // Fall detection, then the fail-safe: damping only, for a moment, then stop.
    if (!summary.fell && TorsoFallen(d)) {
      summary.fell = true;
      summary.fall_time_s = d.time;
      controller.EnterDampingMode();
      damping_until_s = d.time + kDampingAfterFall_s;
      if (options.progress) std::cerr << "lipwalk: fell at t = " << d.time << " s\n";
    }
    if (!summary.fell && !summary.fault_stop && telemetry.invalid_measurement_fault) {
      summary.fault_stop = true;
      summary.fault_time_s = d.time;
      damping_until_s = d.time + kDampingAfterFall_s;
      if (options.progress) {
        std::cerr << "lipwalk: " << control::kMaxConsecutiveInvalidMeasurements
                  << " invalid measurements in a row at t = " << d.time
                  << " s: damping mode, stopping\n";
      }
    }

    if (log.is_open() && tick % log_every == 0) {
      const robot::Kinematics& kin = controller.kinematics();
      const Eigen::Vector3d com = kin.com_position_W();
      log << d.time << ',' << d.qpos[0] << ',' << d.qpos[1] << ',' << d.qpos[2] << ','
          << base_yaw_rad << ',' << d.qvel[0] << ',' << d.qvel[1] << ',' << com.x() << ','
          << com.y() << ',' << com.z() << ',' << segment.vx_mps << ',' << segment.vy_mps << ','
          << telemetry.command_applied.vx_mps << ',' << telemetry.command_applied.vy_mps << ','
          << (telemetry.stance == robot::Side::kLeft ? 'L' : 'R') << ','
          << static_cast<int>(telemetry.mode) << ',' << telemetry.steps << ','
          << telemetry.last_error_y.norm() << ',' << telemetry.last_error_x.norm() << ','
          << telemetry.lip_x.x() << ',' << telemetry.lip_x.y() << ',' << telemetry.lip_y.x()
          << ',' << telemetry.lip_y.y() << ',' << telemetry.x_star.x() << ','
          << telemetry.x_star.y() << ',' << telemetry.y_star.x() << ',' << telemetry.y_star.y()
          << ',' << telemetry.u_x_m << ',' << telemetry.u_y_m << ',' << telemetry.phi_x_m << ','
          << telemetry.phi_y_m << ',' << telemetry.stance_foot_W.x() << ','
          << telemetry.stance_foot_W.y() << ',' << push.x() << ',' << push.y() << ','
          << push.z() << ',' << static_cast<int>(controller.last_ik().status);
      for (const Eigen::Vector3d* v : {&telemetry.swing_foot_W, &telemetry.swing_reference_W}) {
        log << ',' << v->x() << ',' << v->y() << ',' << v->z();
      }
      log << ',' << std::atan2(base_rotation_W(2, 1), base_rotation_W(2, 2)) << ','
          << std::asin(std::clamp(-base_rotation_W(2, 0), -1.0, 1.0)) << ','
          << telemetry.heading_rad
          << ',' << segment.yaw_rate_radps << ',' << telemetry.command_applied.yaw_rate_radps
          << ','
          << robot::YawOf(kin.site_pose(controller_model.sole_site(telemetry.stance)).rotation_W);
      for (robot::Side side : {robot::Side::kLeft, robot::Side::kRight}) {
        for (int j = 0; j < robot::kLegJointCount; ++j) {
          const int a = controller_model.leg(side, static_cast<robot::LegJoint>(j)).actuator_id;
          log << ',' << measurement.joint_position_rad(a) << ','
              << measurement.joint_velocity_radps(a) << ',' << torque.torque_Nm(a);
        }
      }
      log << '\n';
    }
    if (options.on_tick) options.on_tick(d, telemetry);
    if (options.progress && d.time >= next_progress_s) {
      next_progress_s += 10.0;
      const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
      std::cerr << "lipwalk: t = " << std::fixed << std::setprecision(0) << d.time << " / "
                << scenario.duration_s << " s, " << telemetry.steps << " steps, x = "
                << std::setprecision(2) << d.qpos[0] << " m, " << std::setprecision(1)
                << d.time / std::max(wall, 1e-9) << "x real time\n"
                << std::defaultfloat;
    }
    if ((summary.fell || summary.fault_stop) && d.time >= damping_until_s) break;
  }

  const mjData& d = robot.data().mj();
  summary.duration_s = d.time;
  summary.steps = controller.telemetry().steps;
  summary.stopped = controller.stopped();
  summary.counters = controller.telemetry();
  summary.end_xy_m = Eigen::Map<const Eigen::Vector2d>(d.qpos);
  summary.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  summary.realtime_factor = summary.duration_s / std::max(summary.wall_time_s, 1e-9);
  summary.controller_share = controller_seconds / std::max(summary.wall_time_s, 1e-9);
  summary.mean_lateral_error =
      lateral_error_count > 0 ? lateral_error_sum / lateral_error_count : 0.0;

  // Per command segment: mean velocity over its last 10 s (or second half), from displacement.
  const double end_s = summary.fell ? summary.fall_time_s : summary.duration_s;
  auto index_at = [&samples](double t_s) {
    std::size_t i = 0;
    while (i + 1 < samples.size() && samples[i].t_s < t_s) ++i;
    return i;
  };
  for (std::size_t i = 0; i < scenario.command.size(); ++i) {
    SegmentResult result;
    result.t_start_s = scenario.command[i].t_s;
    // The commanded part of the run ends where the clean stop begins.
    const double walk_end_s = scenario.duration_s - scenario.stop_at_end_s;
    result.t_end_s = std::min(
        walk_end_s, i + 1 < scenario.command.size() ? scenario.command[i + 1].t_s : walk_end_s);
    if (result.t_start_s >= walk_end_s) break;
    result.cmd_vx_mps = scenario.command[i].vx_mps;
    result.cmd_vy_mps = scenario.command[i].vy_mps;
    result.cmd_yaw_rate_radps = scenario.command[i].yaw_rate_radps;
    const double length = result.t_end_s - result.t_start_s;
    result.window_start_s = result.t_end_s - std::min(10.0, 0.5 * length);
    result.complete = !samples.empty() && end_s >= result.t_end_s - 1e-6;
    if (result.complete) {
      const std::size_t first = index_at(result.window_start_s);
      const std::size_t last = index_at(result.t_end_s - 1e-3);
      Eigen::Vector2d displacement_H = Eigen::Vector2d::Zero();
      for (std::size_t k = first; k < last; ++k) {
        const Eigen::Matrix2d R_HW =
            Eigen::Rotation2Dd(-samples[k].heading_rad).toRotationMatrix();
        displacement_H += R_HW * (samples[k + 1].base_xy - samples[k].base_xy);
      }
      const double window = samples[last].t_s - samples[first].t_s;
      if (window > 0.0) {
        result.mean_vx_mps = displacement_H.x() / window;
        result.mean_vy_mps = displacement_H.y() / window;
        result.mean_yaw_rate_radps =
            (samples[last].base_yaw_rad - samples[first].base_yaw_rad) / window;
      }
      result.error_vx_mps = result.mean_vx_mps - result.cmd_vx_mps;
      result.error_vy_mps = result.mean_vy_mps - result.cmd_vy_mps;
      result.error_yaw_rate_radps = result.mean_yaw_rate_radps - result.cmd_yaw_rate_radps;
    }
    summary.segments.push_back(result);
  }

  if (log.is_open()) {
    log.close();
    std::filesystem::rename(out_dir / "log.csv.partial", out_dir / "log.csv");
    std::ofstream json(out_dir / "summary.json.partial");
    json << SummaryJson(summary) << "\n";
    json.close();
    std::filesystem::rename(out_dir / "summary.json.partial", out_dir / "summary.json");
  }
  return summary;
}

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
  json["wall_time_s"] = summary.wall_time_s;
  json["fault_stop"] = summary.fault_stop;
  json["fault_time_s"] =
      summary.fault_stop ? nlohmann::json(summary.fault_time_s) : nlohmann::json();
  nlohmann::json segments = nlohmann::json::array();
  for (const SegmentResult& s : summary.segments) {
    segments.push_back({{"t_start_s", s.t_start_s},
                        {"t_end_s", s.t_end_s},
                        {"cmd_vx_mps", s.cmd_vx_mps},
                        {"cmd_vy_mps", s.cmd_vy_mps},
                        {"cmd_yaw_rate_radps", s.cmd_yaw_rate_radps},
                        {"window_start_s", s.window_start_s},
                        {"complete", s.complete},
                        {"mean_vx_mps", s.complete ? nlohmann::json(s.mean_vx_mps) : nlohmann::json()},
                        {"mean_vy_mps", s.complete ? nlohmann::json(s.mean_vy_mps) : nlohmann::json()},
                        {"error_vx_mps", s.complete ? nlohmann::json(s.error_vx_mps) : nlohmann::json()},
                        {"error_vy_mps", s.complete ? nlohmann::json(s.error_vy_mps) : nlohmann::json()},
                        {"mean_yaw_rate_radps", s.complete ? nlohmann::json(s.mean_yaw_rate_radps) : nlohmann::json()},
                        {"error_yaw_rate_radps", s.complete ? nlohmann::json(s.error_yaw_rate_radps) : nlohmann::json()}});
  }
  json["segments"] = segments;
  const control::ControllerTelemetry& c = summary.counters;
  json["safety"] = {{"qp_failures", c.qp_failures},
                    {"torque_saturations", c.torque_saturations},
                    {"footstep_clamps", c.footstep_clamps},
                    {"reference_clamps", c.reference_clamps},
                    {"late_touchdowns", c.late_touchdowns},
                    {"invalid_measurements", c.invalid_measurements},
                    {"invalid_measurements_limit", control::kMaxConsecutiveInvalidMeasurements},
                    {"invalid_measurement_fault", c.invalid_measurement_fault},
                    {"command_clamps", c.command_clamps},
                    {"tick_overruns", summary.tick_overruns},
                    {"max_tick_ms", 1e3 * summary.max_tick_s}};
  return json.dump(2);
}

}  // namespace lipwalk::sim
