#pragma once
// The configuration of one walking run, read from one YAML file. Every key, its allowed range and
// its meaning are declared once, in the Describe() of the struct that holds it (the stages'
// settings structs for the controller); parsing, validation, ToYaml and equality all walk them.
// Every function here reports bad input as a single-line lipwalk::InputError that starts with the
// file (or source) name, then line:column when the value came from YAML text, then the key path.

#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "config/world_config.h"
#include "control/walking_settings.h"
#include "robot/robot_model.h"

namespace lipwalk::config {

struct SimConfig {
  double duration_s = 60.0;
  std::uint64_t seed = 1;
  std::string model;  // scene MJCF path as written; empty = the shipped models/scene.xml
  double log_rate_hz = 100.0;
  double stop_at_end_s = 0.0;  // the last seconds: stop walking, step in place; 0 walks on

  template <class Fields>
  static void Describe(Fields& f);  // walk_config.cc
};

// One piece of the piecewise-constant velocity command: it holds from t_s (simulated time since
// the start of the run) until the next segment's t_s. The start-up sequence (gait.stand_s, then
// gait.step_in_place_s) runs first whatever the schedule says.
struct CommandSegment {
  double t_s = 0.0;
  double vx_mps = 0.0;
  double vy_mps = 0.0;          // +y to the left
  double yaw_rate_radps = 0.0;  // about +z, counter-clockwise (a left turn) positive

  template <class Fields>
  static void Describe(Fields& f);  // walk_config.cc
};

// A force on the torso, in the world frame, from t_s for duration_s.
struct Disturbance {
  double t_s = 0.0;
  std::array<double, 3> force_N{};
  double duration_s = 0.1;

  template <class Fields>
  static void Describe(Fields& f);  // walk_config.cc
};

// A run: the simulation, its schedule and the controller's settings, which are the settings
// structs of the controller's stages themselves (control::WalkingSettings, its sections gait,
// envelope, footstep, regulator, ik, pd): a WalkConfig is passed to the controller as it is, and
// the simulation (sim::WalkSession) reads its sim, command, disturbances and world.
//
// `robot` picks the robot and the defaults of every other key (RobotDefaults): a file that says
// `robot: digit_v3` and nothing else is Digit v3's tuned configuration.
struct WalkConfig : control::WalkingSettings {
  robot::RobotKind robot = robot::RobotKind::kDigitLike;
  SimConfig sim;
  std::vector<CommandSegment> command{CommandSegment{}};  // sorted by t_s
  std::vector<Disturbance> disturbances;
  WorldConfig world;

  template <class Fields>
  static void Describe(Fields& f);  // walk_config.cc
};

// The defaults of a robot: WalkConfig{} with that robot's tuned values (gains, gait).
WalkConfig RobotDefaults(robot::RobotKind kind);

// Reads and validates a configuration file. A missing key keeps its default; an empty or missing
// list (command, disturbances) is the default list.
WalkConfig LoadWalkConfig(const std::string& path);
// The same from text; source_name starts every error message (the file name, usually).
WalkConfig ParseWalkConfig(const std::string& yaml_text, const std::string& source_name);
// Every key with its value, commented with its meaning and range. Parses back to an equal config.
std::string ToYaml(const WalkConfig& config);

// The demo profile (configs/demo.yaml): the defaults, with a 30 s schedule of standing, stepping
// in place, then vx 0.1 and 0.2 m/s.
WalkConfig DemoConfig();

// Checks a configuration built or edited in code (ranges, sorted schedule) with the same rules as
// the parser; source_name starts the message.
void ValidateWalkConfig(const WalkConfig& config, const std::string& source_name);

// Sets one key from "key.path=value", the value in YAML ("gait.step_time_s=0.35",
// "command=[{t_s: 0, vx_mps: 0.2}]"), with the parser's checks; source_name starts the message
// (the flag, typically). Other keys keep their current values. "robot=..." changes the robot:
// every key still at the old robot's default takes the new robot's default.
void ApplyOverride(WalkConfig& config, const std::string& assignment,
                   const std::string& source_name);

// One line per settable key (each list is one key), in file order: for help text and for the
// test that checks every key is exercised.
struct KeyInfo {
  std::string path;           // "gait.step_time_s"
  std::string allowed;        // "[0.2, 0.6]", "one of angular_momentum | com_velocity", ...
  std::string doc;            // meaning and unit
  std::string default_value;  // as YAML
};
std::vector<KeyInfo> WalkConfigKeys();

// The command in force at time t_s: the last segment that has started, or all zeros before the
// first one (and for an empty schedule).
CommandSegment CommandAt(const std::vector<CommandSegment>& schedule, double t_s);

// Names as written in the YAML file.
std::string ToString(control::VelocitySource source);
std::string ToString(control::ReferenceIntegration integration);
std::string ToString(estimation::EstimatorKind kind);

// Field-by-field equality, exact for numbers (a configuration round-trips bit for bit).
bool operator==(const SimConfig& a, const SimConfig& b);
bool operator!=(const SimConfig& a, const SimConfig& b);
bool operator==(const CommandSegment& a, const CommandSegment& b);
bool operator!=(const CommandSegment& a, const CommandSegment& b);
bool operator==(const Disturbance& a, const Disturbance& b);
bool operator!=(const Disturbance& a, const Disturbance& b);
bool operator==(const WorldConfig& a, const WorldConfig& b);
bool operator!=(const WorldConfig& a, const WorldConfig& b);
bool operator==(const WalkConfig& a, const WalkConfig& b);
bool operator!=(const WalkConfig& a, const WalkConfig& b);

// Writes ToYaml(config), so that test failures show the configuration.
std::ostream& operator<<(std::ostream& out, const WalkConfig& config);

}  // namespace lipwalk::config
