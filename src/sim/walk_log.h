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

struct LogColumn {
  std::string name;
  // Streams the value with the log's formatting (std::setprecision(6), default notation).
  std::function<void(std::ostream&, const LogRow&)> write;
};

// Every column, in order.
const std::vector<LogColumn>& LogColumns();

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
