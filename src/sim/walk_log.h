#pragma once
// The walk's log (log.csv): one row every few ticks (config sim.log_rate_hz), its
// schema declared once, in LogColumns(): each column's name and how to get its value from the
// tick. The same table writes the header and the rows; scripts/ read the columns by name.

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "control/walking_controller.h"
#include "robot/robot_model.h"
#include "sim/walk_loop.h"

namespace lipwalk::sim {

// What one row is made of: the tick, and what is derived from it once per row.
struct LogRow {
  const TickContext& tick;
  const control::WalkingController& controller;
  const robot::RobotModel& model;  // the controller's: actuator ids, sole sites
  Eigen::Matrix3d base_rotation_W;
  double base_yaw_rad;
  Eigen::Vector3d com_W;  // the controller's kinematics
};

// How a column's value is written: a number, an integer (mode, counts) or a character (stance
// 'L' / 'R'). Each is exactly a double, so that in-memory logs keep one type.
enum class LogValueKind { kReal, kInteger, kCharacter };

struct LogColumn {
  std::string name;
  // Streams the value with the log's formatting (std::setprecision(6), default notation).
  std::function<void(std::ostream&, const LogRow&)> write;
  LogValueKind kind = LogValueKind::kReal;
  // The same value as a double (a character as its code), unrounded.
  std::function<double(const LogRow&)> value;
};

// Every column, in order.
const std::vector<LogColumn>& LogColumns();

// The row of one tick (what WalkLog writes): `tick` after the loop's step, `controller_model`
// the controller's model.
LogRow MakeLogRow(const TickContext& tick, const robot::RobotModel& controller_model);

// Ticks between two rows for a log rate (at least 1): rows at ticks 0, n, 2n, ...
int LogEvery(double log_rate_hz, double control_dt_s);

// The log's rows kept in memory as numbers, column by column, at the rows WalkLog would write
// (for the Python binding: the same values a log.csv holds, before rounding to 6 digits).
// Storage for `expected_ticks` is reserved up front so that the ticks do not allocate.
class WalkLogRecorder final : public LoopPart {
 public:
  WalkLogRecorder(const robot::RobotModel& controller_model, double log_rate_hz,
                  double control_dt_s, long expected_ticks);

  void AfterTick(const TickContext& tick) override;
  // columns()[c][r]: column c of LogColumns(), row r.
  const std::vector<std::vector<double>>& columns() const { return columns_; }
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }

 private:
  const robot::RobotModel* model_;
  int log_every_;
  std::vector<std::vector<double>> columns_;
};

// Writes the header at construction, then a row every `log_every` ticks (the first tick's row
// included) to `partial_path`; Commit() renames it to `final_path`, so that an interrupted run
// never leaves a log that looks complete.
class WalkLog final : public LoopPart {
 public:
  // `control_dt_s`: the loop's period; the rows are 1 / (log_rate_hz control_dt_s) ticks apart.
  WalkLog(const std::filesystem::path& final_path, const robot::RobotModel& controller_model,
          double log_rate_hz, double control_dt_s);

  void AfterTick(const TickContext& tick) override;
  void Commit();

 private:
  std::filesystem::path final_path_;
  std::filesystem::path partial_path_;
  const robot::RobotModel* model_;
  int log_every_;
  std::ofstream out_;
};

}  // namespace lipwalk::sim
