#pragma once
// The configuration of one walking run: plain structs with the defaults of the demo profile, read
// from one YAML file. Every key, its allowed range and its meaning are listed once, in the field
// tables of walk_config.cc; parsing, validation, ToYaml and equality all come from those tables.
// Every function here reports bad input as a single-line lipwalk::InputError that starts with the
// file (or source) name, then line:column when the value came from YAML text, then the key path.

#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace lipwalk::config {

struct SimConfig {
  double duration_s = 60.0;
  std::uint64_t seed = 1;
  std::string model;  // scene MJCF path as written; empty = the shipped models/scene.xml
  double log_rate_hz = 100.0;
  double friction = 1.0;  // floor sliding friction coefficient
  double stop_at_end_s = 0.0;  // the last seconds: stop walking, step in place; 0 walks on
};

// One piece of the piecewise-constant velocity command: it holds from t_s (simulated time since
// the start of the run) until the next segment's t_s. The start-up sequence (gait.stand_s, then
// gait.step_in_place_s) runs first whatever the schedule says.
struct CommandSegment {
  double t_s = 0.0;
  double vx_mps = 0.0;
  double vy_mps = 0.0;          // +y to the left
  double yaw_rate_radps = 0.0;  // about +z, counter-clockwise (a left turn) positive
};

// A force on the torso, in the world frame, from t_s for duration_s.
struct Disturbance {
  double t_s = 0.0;
  std::array<double, 3> force_N{};
  double duration_s = 0.1;
};

struct GaitConfig {
  double step_time_s = 0.3;
  double step_width_m = 0.22;
  double com_height_m = 0.95;  // LIP z0
  double swing_clearance_m = 0.09;
  double landing_depth_m = 0.003;      // the swing target ends this far below the floor
  // Earliest stance switch on contact, fraction of T. The swing foot first brushes the floor
  // near 0.83 T, still short of its target: switching then made every step land short and early,
  // which the deadbeat law turns into a persistent -0.17 m/s error. 0.95 T waits for the landing.
  double touchdown_min_phase = 0.95;
  double swing_horizontal_finish_phase = 0.85;  // the last part of the swing only lowers the foot
  double late_touchdown_phase = 1.3;   // switch without contact at this fraction of T
  double stand_s = 1.0;                // balance before stepping
  double step_in_place_s = 2.0;        // stepping in place before the command applies
  double turn_lookahead_steps = 0.5;   // turning: plan in the heading of touchdown + this x T
};

// Whether the neural regulator corrects the footstep on one plane.
// The controller's command envelope: commands beyond it are clamped (with a warning, counted),
// changes are rate limited.
struct EnvelopeConfig {
  double max_forward_mps = 1.0;
  double max_backward_mps = 0.8;
  double max_lateral_mps = 0.6;
  double max_yaw_rate_radps = 1.0;
  double acceleration_mps2 = 0.5;        // rate limit on vx and vy
  double yaw_acceleration_radps2 = 1.0;  // rate limit on the yaw rate
};

struct PlaneAdaptation {
  bool adapt = false;
};

// The CoM velocity the footstep controller uses.
enum class VelocitySource { kAngularMomentum, kComVelocity };

// The linear footstep gain K of one plane: the paper's deadbeat, or LQR on the step-to-step
// model with the weights below (cost sum e'Qe + R du^2 over pre-impact errors).
enum class FootstepGain { kDeadbeat, kLqr };

struct FootstepConfig {
  // Sagittal adaptation is on: it removes the template's speed undershoot (the notes' finding).
  PlaneAdaptation sagittal{true};
  PlaneAdaptation frontal{true};
  VelocitySource velocity_source = VelocitySource::kAngularMomentum;
  FootstepGain sagittal_gain = FootstepGain::kDeadbeat;
  FootstepGain frontal_gain = FootstepGain::kDeadbeat;
  double lqr_q_position = 1.0;   // weight on the pre-impact position error (1/m^2)
  double lqr_q_velocity = 1.0;   // weight on the pre-impact velocity error (s^2/m^2)
  double lqr_r_placement = 1.0;  // weight on the footstep correction (1/m^2)
};

struct RegulatorConfig {
  int hidden_units = 24;
  double learning_rate = 0.2;   // normalized: see src/adaptation/neural_regulator.h
  double output_limit_m = 0.1;  // bound on the regulator's footstep correction
  std::uint64_t seed = 7;       // initial weights
};

// What the IK integrates the joint velocity onto to get the next joint reference.
enum class ReferenceIntegration { kPreviousReference, kMeasured };

// Task weights (dimensionless) and feedback gains (1/s) of the QP inverse kinematics.
struct IkConfig {
  ReferenceIntegration reference_integration = ReferenceIntegration::kPreviousReference;
  double com_height_weight = 100.0;
  double com_height_gain = 10.0;
  double com_xy_weight = 1.0;
  double com_xy_gain = 1.0;
  double com_xy_weight_standing = 100.0;
  double com_xy_gain_standing = 5.0;
  double torso_weight = 100.0;
  double torso_gain = 20.0;
  double swing_position_weight = 100.0;
  double swing_position_gain = 30.0;
  double swing_orientation_weight = 30.0;
  double swing_orientation_gain = 20.0;
  double posture_weight = 0.01;
  double arm_posture_weight = 1.0;
  double damping = 1.0e-3;
  double max_reference_offset_rad = 0.5;  // clamp on |q_d - q|
};

struct PdGains {
  double kp = 0.0;  // Nm/rad
  double kd = 0.0;  // Nm s/rad
};

struct PdConfig {
  PdGains hip_roll{500.0, 100.0};
  PdGains hip_yaw{600.0, 30.0};
  PdGains hip_pitch{600.0, 100.0};
  PdGains knee{600.0, 100.0};
  PdGains ankle{200.0, 5.0};  // swing ankle; the stance ankle gets zero torque
  PdGains arm{100.0, 10.0};
  double stance_kd_ramp_s = 0.015;  // the new stance leg's Kd ramps up from 0 over this time
};

struct WalkConfig {
  SimConfig sim;
  std::vector<CommandSegment> command{CommandSegment{}};  // sorted by t_s
  std::vector<Disturbance> disturbances;
  EnvelopeConfig envelope;
  GaitConfig gait;
  FootstepConfig footstep;
  RegulatorConfig regulator;
  IkConfig ik;
  PdConfig pd;
};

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
// (the flag, typically). Other keys keep their current values.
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
std::string ToString(VelocitySource source);
std::string ToString(ReferenceIntegration integration);

// Field-by-field equality, exact for numbers (a configuration round-trips bit for bit).
bool operator==(const EnvelopeConfig& a, const EnvelopeConfig& b);
bool operator!=(const EnvelopeConfig& a, const EnvelopeConfig& b);
bool operator==(const SimConfig& a, const SimConfig& b);
bool operator!=(const SimConfig& a, const SimConfig& b);
bool operator==(const CommandSegment& a, const CommandSegment& b);
bool operator!=(const CommandSegment& a, const CommandSegment& b);
bool operator==(const Disturbance& a, const Disturbance& b);
bool operator!=(const Disturbance& a, const Disturbance& b);
bool operator==(const GaitConfig& a, const GaitConfig& b);
bool operator!=(const GaitConfig& a, const GaitConfig& b);
bool operator==(const PlaneAdaptation& a, const PlaneAdaptation& b);
bool operator!=(const PlaneAdaptation& a, const PlaneAdaptation& b);
bool operator==(const FootstepConfig& a, const FootstepConfig& b);
bool operator!=(const FootstepConfig& a, const FootstepConfig& b);
bool operator==(const RegulatorConfig& a, const RegulatorConfig& b);
bool operator!=(const RegulatorConfig& a, const RegulatorConfig& b);
bool operator==(const IkConfig& a, const IkConfig& b);
bool operator!=(const IkConfig& a, const IkConfig& b);
bool operator==(const PdGains& a, const PdGains& b);
bool operator!=(const PdGains& a, const PdGains& b);
bool operator==(const PdConfig& a, const PdConfig& b);
bool operator!=(const PdConfig& a, const PdConfig& b);
bool operator==(const WalkConfig& a, const WalkConfig& b);
bool operator!=(const WalkConfig& a, const WalkConfig& b);

// Writes ToYaml(config), so that test failures show the configuration.
std::ostream& operator<<(std::ostream& out, const WalkConfig& config);

}  // namespace lipwalk::config
