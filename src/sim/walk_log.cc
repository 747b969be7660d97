#include "sim/walk_log.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <type_traits>
#include <utility>

#include "common/error.h"
#include "robot/kinematics.h"

namespace lipwalk::sim {
namespace {

// A column whose value is `value(row)`, streamed as its own type (double, int or char).
template <typename Value>
LogColumn Column(std::string name, Value value) {
  using Type = decltype(value(std::declval<const LogRow&>()));
  static_assert(
      std::is_same_v<Type, double> || std::is_same_v<Type, int> || std::is_same_v<Type, char>,
      "a log column is a double, an int or a char");
  const LogValueKind kind = std::is_same_v<Type, double> ? LogValueKind::kReal
                            : std::is_same_v<Type, int>  ? LogValueKind::kInteger
                                                         : LogValueKind::kCharacter;
  return LogColumn{std::move(name),
                   [value](std::ostream& out, const LogRow& row) { out << value(row); }, kind,
                   [value](const LogRow& row) { return static_cast<double>(value(row)); }};
}

const control::ControllerTelemetry& T(const LogRow& row) { return row.controller.telemetry(); }

void AddBaseAndCommandColumns(std::vector<LogColumn>* c) {
  c->push_back(Column("t", [](const LogRow& r) { return r.tick.base.time_s; }));
  c->push_back(Column("base_x", [](const LogRow& r) { return r.tick.base.position_W.x(); }));
  c->push_back(Column("base_y", [](const LogRow& r) { return r.tick.base.position_W.y(); }));
  c->push_back(Column("base_z", [](const LogRow& r) { return r.tick.base.position_W.z(); }));
  c->push_back(Column("base_yaw", [](const LogRow& r) { return r.base_yaw_rad; }));
  for (int axis = 0; axis < 2; ++axis) {
    const std::string name = std::string("base_v") + "xy"[axis];
    c->push_back(
        Column(name, [axis](const LogRow& r) { return r.tick.base.linear_velocity_W(axis); }));
  }
  c->push_back(Column("com_x", [](const LogRow& r) { return r.com_W.x(); }));
  c->push_back(Column("com_y", [](const LogRow& r) { return r.com_W.y(); }));
  c->push_back(Column("com_z", [](const LogRow& r) { return r.com_W.z(); }));
  c->push_back(Column("cmd_vx", [](const LogRow& r) { return r.tick.command.vx_mps; }));
  c->push_back(Column("cmd_vy", [](const LogRow& r) { return r.tick.command.vy_mps; }));
  c->push_back(
      Column("cmd_applied_vx", [](const LogRow& r) { return T(r).command_applied.vx_mps; }));
  c->push_back(
      Column("cmd_applied_vy", [](const LogRow& r) { return T(r).command_applied.vy_mps; }));
}

void AddFootstepColumns(std::vector<LogColumn>* c) {
  c->push_back(Column(
      "stance", [](const LogRow& r) { return T(r).stance == robot::Side::kLeft ? 'L' : 'R'; }));
  c->push_back(Column("mode", [](const LogRow& r) { return static_cast<int>(T(r).mode); }));
  c->push_back(Column("steps", [](const LogRow& r) { return T(r).steps; }));
  c->push_back(Column("lateral_error", [](const LogRow& r) { return T(r).last_error_y.norm(); }));
  c->push_back(Column("sagittal_error", [](const LogRow& r) { return T(r).last_error_x.norm(); }));
  c->push_back(Column("lip_x_p", [](const LogRow& r) { return T(r).lip_x.x(); }));
  c->push_back(Column("lip_x_v", [](const LogRow& r) { return T(r).lip_x.y(); }));
  c->push_back(Column("lip_y_p", [](const LogRow& r) { return T(r).lip_y.x(); }));
  c->push_back(Column("lip_y_v", [](const LogRow& r) { return T(r).lip_y.y(); }));
  c->push_back(Column("x_star_p", [](const LogRow& r) { return T(r).x_star.x(); }));
  c->push_back(Column("x_star_v", [](const LogRow& r) { return T(r).x_star.y(); }));
  c->push_back(Column("y_star_p", [](const LogRow& r) { return T(r).y_star.x(); }));
  c->push_back(Column("y_star_v", [](const LogRow& r) { return T(r).y_star.y(); }));
  c->push_back(Column("u_x", [](const LogRow& r) { return T(r).u_x_m; }));
  c->push_back(Column("u_y", [](const LogRow& r) { return T(r).u_y_m; }));
  c->push_back(Column("phi_x", [](const LogRow& r) { return T(r).phi_x_m; }));
  c->push_back(Column("phi_y", [](const LogRow& r) { return T(r).phi_y_m; }));
  c->push_back(Column("stance_foot_x", [](const LogRow& r) { return T(r).stance_foot_W.x(); }));
  c->push_back(Column("stance_foot_y", [](const LogRow& r) { return T(r).stance_foot_W.y(); }));
}

void AddPushSwingAndHeadingColumns(std::vector<LogColumn>* c) {
  c->push_back(Column("push_fx", [](const LogRow& r) { return r.tick.push_W_N.x(); }));
  c->push_back(Column("push_fy", [](const LogRow& r) { return r.tick.push_W_N.y(); }));
  c->push_back(Column("push_fz", [](const LogRow& r) { return r.tick.push_W_N.z(); }));
  c->push_back(Column("qp_status", [](const LogRow& r) {
    return static_cast<int>(r.controller.last_ik().status);
  }));
  for (int axis = 0; axis < 3; ++axis) {
    const std::string name = std::string("swing_") + "xyz"[axis];
    c->push_back(Column(name, [axis](const LogRow& r) { return T(r).swing_foot_W(axis); }));
  }
  for (int axis = 0; axis < 3; ++axis) {
    const std::string name = std::string("swing_ref_") + "xyz"[axis];
    c->push_back(Column(name, [axis](const LogRow& r) { return T(r).swing_reference_W(axis); }));
  }
  c->push_back(Column("base_roll", [](const LogRow& r) {
    return std::atan2(r.base_rotation_W(2, 1), r.base_rotation_W(2, 2));
  }));
  c->push_back(Column("base_pitch", [](const LogRow& r) {
    return std::asin(std::clamp(-r.base_rotation_W(2, 0), -1.0, 1.0));
  }));
  c->push_back(Column("heading", [](const LogRow& r) { return T(r).heading_rad; }));
  c->push_back(
      Column("cmd_yaw_rate", [](const LogRow& r) { return r.tick.command.yaw_rate_radps; }));
  for (int axis = 0; axis < 2; ++axis) {
    const std::string name = std::string("trim_v") + "xy"[axis];
    c->push_back(Column(name, [axis](const LogRow& r) { return T(r).velocity_trim_H_mps(axis); }));
  }
  c->push_back(Column("cmd_applied_yaw_rate",
                      [](const LogRow& r) { return T(r).command_applied.yaw_rate_radps; }));
  c->push_back(Column("stance_foot_yaw", [](const LogRow& r) {
    const int sole = r.model.sole_site(T(r).stance);
    return robot::YawOf(r.controller.kinematics().site_pose(sole).rotation_W);
  }));
}

// The onboard estimate beside the truth columns (base_*): position, velocity, the feet's contact
// (estimated and true) and the estimated vertical leg load / the robot's weight. Always the
// onboard estimator's, whichever estimate the controller walks on.
void AddEstimationColumns(std::vector<LogColumn>* c) {
  c->push_back(
      Column("base_vz", [](const LogRow& r) { return r.tick.base.linear_velocity_W.z(); }));
  for (int axis = 0; axis < 3; ++axis) {
    c->push_back(Column(std::string("est_base_") + "xyz"[axis], [axis](const LogRow& r) {
      return r.controller.estimator().onboard().position_W(axis);
    }));
  }
  for (int axis = 0; axis < 3; ++axis) {
    c->push_back(Column(std::string("est_base_v") + "xyz"[axis], [axis](const LogRow& r) {
      return r.controller.estimator().onboard().linear_velocity_W(axis);
    }));
  }
  c->push_back(Column("est_base_yaw", [](const LogRow& r) {
    return robot::YawOf(r.controller.estimator().onboard().orientation_W.toRotationMatrix());
  }));
  for (robot::Side side : {robot::Side::kLeft, robot::Side::kRight}) {
    const int s = static_cast<int>(side);
    const std::string name = robot::SideName(side);
    c->push_back(Column("contact_" + name, [s](const LogRow& r) {
      return static_cast<int>(r.controller.estimator().onboard().contact[s]);
    }));
    c->push_back(Column("true_contact_" + name, [s](const LogRow& r) {
      return static_cast<int>(r.tick.base.foot_contact[s]);
    }));
    c->push_back(Column("load_" + name, [side](const LogRow& r) {
      return r.controller.estimator().contact().load_fraction(side);
    }));
  }
}

const char* const kLegJointColumns[robot::kLegJointCount] = {
    "hip_roll", "hip_yaw", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"};

// Per leg joint, left leg first: position and rate as measured (what the controller got) and
// the torque commanded (with drive damping: the drive law at the measured rate).
void AddJointColumns(std::vector<LogColumn>* c) {
  for (robot::Side side : {robot::Side::kLeft, robot::Side::kRight}) {
    for (int j = 0; j < robot::kLegJointCount; ++j) {
      const std::string suffix =
          std::string("_") + robot::SideName(side) + "_" + kLegJointColumns[j];
      const auto joint = static_cast<robot::LegJoint>(j);
      auto actuator = [side, joint](const LogRow& r) {
        return r.model.leg(side, joint).actuator_id;
      };
      c->push_back(Column("q" + suffix, [actuator](const LogRow& r) {
        return r.tick.measurement->joint_position_rad(actuator(r));
      }));
      c->push_back(Column("qd" + suffix, [actuator](const LogRow& r) {
        return r.tick.measurement->joint_velocity_radps(actuator(r));
      }));
      c->push_back(Column("tau" + suffix, [actuator](const LogRow& r) {
        const int a = actuator(r);
        const double rate = r.tick.measurement->joint_velocity_radps(a);
        const control::TorqueCommand& command = *r.tick.torque;
        return std::isfinite(rate) ? command.DriveTorqueNm(a, rate) : command.torque_Nm(a);
      }));
    }
  }
}

std::vector<LogColumn> MakeLogColumns() {
  std::vector<LogColumn> columns;
  AddBaseAndCommandColumns(&columns);
  AddFootstepColumns(&columns);
  AddPushSwingAndHeadingColumns(&columns);
  AddEstimationColumns(&columns);
  AddJointColumns(&columns);
  return columns;
}

}  // namespace

const std::vector<LogColumn>& LogColumns() {
  static const std::vector<LogColumn> columns = MakeLogColumns();
  return columns;
}

LogRow MakeLogRow(const TickContext& tick, const robot::RobotModel& controller_model) {
  const control::WalkingController& controller = *tick.controller;
  const Eigen::Matrix3d base_rotation_W = tick.base.orientation_W.toRotationMatrix();
  return LogRow{tick,
                controller,
                controller_model,
                base_rotation_W,
                robot::YawOf(base_rotation_W),
                controller.kinematics().com_position_W()};
}

int LogEvery(double log_rate_hz, double control_dt_s) {
  return std::max(1, static_cast<int>(std::lround((1.0 / control_dt_s) / log_rate_hz)));
}

WalkLog::WalkLog(const std::filesystem::path& final_path, const robot::RobotModel& controller_model,
                 double log_rate_hz, double control_dt_s)
    : final_path_(final_path),
      partial_path_(final_path.string() + ".partial"),
      model_(&controller_model),
      log_every_(LogEvery(log_rate_hz, control_dt_s)),
      out_(partial_path_) {
  if (!out_) throw RunError("cannot write '" + partial_path_.string() + "'");
  const std::vector<LogColumn>& columns = LogColumns();
  for (std::size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i].name;
  out_ << "\n" << std::setprecision(6);
}

void WalkLog::AfterTick(const TickContext& tick) {
  if (tick.index % log_every_ != 0) return;
  const LogRow row = MakeLogRow(tick, *model_);
  bool first = true;
  for (const LogColumn& column : LogColumns()) {
    if (!first) out_ << ',';
    first = false;
    column.write(out_, row);
  }
  out_ << '\n';
}

void WalkLog::Commit() {
  out_.close();
  std::filesystem::rename(partial_path_, final_path_);
}

WalkLogRecorder::WalkLogRecorder(const robot::RobotModel& controller_model, double log_rate_hz,
                                 double control_dt_s, long expected_ticks)
    : model_(&controller_model),
      log_every_(LogEvery(log_rate_hz, control_dt_s)),
      columns_(LogColumns().size()) {
  const long rows = std::max(0L, expected_ticks) / log_every_ + 1;
  for (std::vector<double>& column : columns_) column.reserve(static_cast<std::size_t>(rows));
}

void WalkLogRecorder::AfterTick(const TickContext& tick) {
  if (tick.index % log_every_ != 0) return;
  const LogRow row = MakeLogRow(tick, *model_);
  const std::vector<LogColumn>& columns = LogColumns();
  for (std::size_t c = 0; c < columns.size(); ++c) columns_[c].push_back(columns[c].value(row));
}

}  // namespace lipwalk::sim
