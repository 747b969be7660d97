#include "config/walk_config.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/error.h"
#include "config/schema.h"

namespace lipwalk::config {

using settings::Closed;
using settings::OpenClosed;

namespace {

constexpr std::uint64_t kAnySeed = std::numeric_limits<std::uint64_t>::max();

}  // namespace

// The keys of the run itself; the controller's are declared by its stages' settings structs.
template <class Fields>
void SimConfig::Describe(Fields& f) {
  using S = SimConfig;
  f.Number("duration_s", &S::duration_s, OpenClosed(0.0, 3600.0), "simulated time");
  f.Int("seed", &S::seed, 0, kAnySeed, "seeds every random draw of the run");
  f.Text("model", &S::model, "scene MJCF path; empty: the shipped models/scene.xml");
  f.Number("log_rate_hz", &S::log_rate_hz, Closed(10.0, 1000.0), "rows per second of log.csv");
  f.Number("stop_at_end_s", &S::stop_at_end_s, Closed(0.0, 3600.0),
           "last seconds: clean stop, stepping in place (0: walk to the end)");
}

template <class Fields>
void CommandSegment::Describe(Fields& f) {
  using S = CommandSegment;
  f.Flow();
  f.Number("t_s", &S::t_s, Closed(0.0, 3600.0), "start, in simulated time").Required();
  f.Number("vx_mps", &S::vx_mps, Closed(-2.0, 2.0), "forward velocity");
  f.Number("vy_mps", &S::vy_mps, Closed(-0.6, 0.6), "lateral velocity, +y to the left");
  f.Number("yaw_rate_radps", &S::yaw_rate_radps, Closed(-1.0, 1.0), "turning rate");
}

template <class Fields>
void Disturbance::Describe(Fields& f) {
  using S = Disturbance;
  f.Flow();
  f.Number("t_s", &S::t_s, Closed(0.0, 3600.0), "start, in simulated time").Required();
  f.Numbers("force_N", &S::force_N, Closed(-2000.0, 2000.0), "world frame").Required();
  f.Number("duration_s", &S::duration_s, OpenClosed(0.0, 5.0), "how long the force lasts");
}

template <class Fields>
void Terrain::Describe(Fields& f) {
  using S = Terrain;
  f.Flow();
  f.Choice("kind", &S::kind, TerrainKindNames(),
           "ground after start_x_m (all but flat need models/scene_terrain.xml); keys a kind "
           "does not use are ignored");
  f.Number("slope_deg", &S::slope_deg, Closed(-20.0, 20.0),
           "slope: + uphill along +x; cross_slope: + rises toward +y");
  f.Number("height_m", &S::height_m, Closed(-0.3, 0.3),
           "step: + up, - down; bumps: largest bump (>= 0)");
  f.Number("cell_m", &S::cell_m, Closed(0.02, 2.0), "bumps: side of a square cell");
  f.Number("start_x_m", &S::start_x_m, Closed(-1.0, 10.0), "end of the flat start area (x)");
  f.Invariant(
      "height_m", [](const S& t) { return t.kind != TerrainKind::kBumps || t.height_m >= 0.0; },
      "bumps need height_m >= 0");
}

template <class Fields>
void Payload::Describe(Fields& f) {
  using S = Payload;
  f.Flow();
  f.Number("mass_kg", &S::mass_kg, Closed(-10.0, 50.0), "added to the torso (world only)");
  f.Numbers("com_offset_m", &S::com_offset_m, Closed(-0.2, 0.2),
            "torso centre-of-mass shift, torso frame (+x forward)");
}

template <class Fields>
void RobotEstimateError::Describe(Fields& f) {
  using S = RobotEstimateError;
  f.Flow();
  f.Number("velocity_noise_mps", &S::velocity_noise_mps, Closed(0.0, 1.0),
           "white noise on its velocity, std");
  f.Number("velocity_bias_mps", &S::velocity_bias_mps, Closed(0.0, 1.0),
           "std of its constant velocity bias per axis");
}

template <class Fields>
void Sensors::Describe(Fields& f) {
  using S = Sensors;
  f.Number("encoder_resolution_rad", &S::encoder_resolution_rad, Closed(0.0, 0.1),
           "joint encoder quantum (2 pi / 2^18: an 18-bit absolute encoder); 0: exact");
  f.Number("encoder_noise_rad", &S::encoder_noise_rad, Closed(0.0, 0.1),
           "joint position white noise, std");
  f.Choice("joint_velocity", &S::joint_velocity, JointVelocitySourceNames(),
           "joint rates: differentiated encoders, or the simulator's exact rates");
  f.Number("joint_velocity_filter_s", &S::joint_velocity_filter_s, Closed(0.0, 0.1),
           "low-pass time constant on the differentiated encoders");
  f.Number("joint_velocity_noise_radps", &S::joint_velocity_noise_radps, Closed(0.0, 1.0),
           "joint velocity white noise, std");
  f.Number("torque_noise_Nm", &S::torque_noise_Nm, Closed(0.0, 50.0),
           "white noise on the drives' reported torque, std");
  f.Number("imu_tilt_noise_rad", &S::imu_tilt_noise_rad, Closed(0.0, 0.1),
           "IMU orientation roll / pitch white noise, std");
  f.Number("imu_yaw_drift_radps", &S::imu_yaw_drift_radps, Closed(0.0, 0.1),
           "IMU orientation heading drift rate");
  f.Number("gyro_noise_radps", &S::gyro_noise_radps, Closed(0.0, 1.0),
           "gyro white noise, std, each axis");
  f.Number("gyro_bias_walk_radps_per_sqrt_s", &S::gyro_bias_walk_radps_per_sqrt_s, Closed(0.0, 0.1),
           "gyro bias random walk");
  f.Number("accelerometer_noise_mps2", &S::accelerometer_noise_mps2, Closed(0.0, 10.0),
           "accelerometer white noise, std, each axis");
  f.Number("accelerometer_bias_mps2", &S::accelerometer_bias_mps2, Closed(0.0, 10.0),
           "std of the accelerometer's constant bias per axis");
  f.Int("latency_ticks", &S::latency_ticks, 0, 20, "every reading is this many control ticks old");
  f.Section("robot_estimate", &S::robot_estimate,
            "error of the robot's own base estimate (estimator: robot)");
}

template <class Fields>
void MeasurementFault::Describe(Fields& f) {
  using S = MeasurementFault;
  f.Flow();
  f.Number("t_s", &S::t_s, Closed(0.0, 3600.0), "start, in simulated time");
  f.Int("ticks", &S::ticks, 0, 100000, "control ticks with one invalid field each (0: none)");
}

template <class Fields>
void WorldConfig::Describe(Fields& f) {
  using S = WorldConfig;
  f.Number("friction", &S::friction, Closed(0.05, 3.0), "ground sliding friction coefficient");
  f.Section("terrain", &S::terrain, "the ground");
  f.Section("payload", &S::payload, "payload on the torso (world only)");
  f.Section("sensors", &S::sensors, "the robot's sensor models, seeded by sim.seed");
  f.Int("actuation_delay_ticks", &S::actuation_delay_ticks, 0, 20,
        "torques reach the motors this many control ticks late");
  f.Section("measurement_fault", &S::measurement_fault, "invalid measurements from t_s on");
}

const settings::Names<robot::RobotKind>& RobotKindNames() {
  static const settings::Names<robot::RobotKind> names = {
      {robot::kRobotKindNames[0], robot::RobotKind::kDigitLike},
      {robot::kRobotKindNames[1], robot::RobotKind::kDigitV3}};
  return names;
}

template <class Fields>
void WalkConfig::Describe(Fields& f) {
  using S = WalkConfig;
  f.Choice("robot", &S::robot, RobotKindNames(),
           "the robot (and the defaults of every other key); digit_v3: Agility's Digit v3 with "
           "its closed chains and springs, digit_like: the open-chain stand-in");
  f.Section("sim", &S::sim, "simulation");
  f.List("command", &S::command, "piecewise-constant velocity schedule, sorted by t_s",
         schema::StrictlyIncreasing("t_s", &CommandSegment::t_s));
  f.List("disturbances", &S::disturbances, "forces on the torso, in any order");
  f.Section("world", &S::world, "the simulated world's departures from the model");
  control::WalkingSettings::Describe(f);
}

}  // namespace lipwalk::config

namespace lipwalk::config {

namespace {

// Records where each document starts, to find a second one.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;

  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// The one document of a configuration (a Null node for an empty text). yaml-cpp 0.7 neither
// rejects nor consumes a stray ',' at block level: YAML::Load returns an empty document and
// ignores the rest, and YAML::LoadAll loops forever on it. So documents are counted with a
// bounded loop first, and a "document" that starts anywhere but at a "---" is that token.
YAML::Node LoadOneDocument(const std::string& yaml_text, const schema::Where& where) {
  DocumentStarts starts;
  YAML::Node document;
  try {
    std::istringstream input(yaml_text);
    YAML::Parser parser(input);
    while (starts.marks.size() < 2 && parser.HandleNextDocument(starts)) {
    }
    if (starts.marks.size() < 2) document = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& error) {
    where.At(error.mark).Fail("malformed YAML: " + error.msg);
  }
  if (starts.marks.size() >= 2) {
    const YAML::Mark second = starts.marks[1];
    const std::size_t pos = static_cast<std::size_t>(second.pos);
    if (yaml_text.compare(pos, 3, "---") == 0) {
      where.At(second).Fail("a configuration is one YAML document; a second one starts here");
    }
    where.At(second).Fail("malformed YAML: unexpected " +
                          schema::QuoteYaml(yaml_text.substr(pos, 1)));
  }
  return document;
}

}  // namespace

WalkConfig RobotDefaults(robot::RobotKind kind) {
  WalkConfig config;
  config.robot = kind;
  if (kind != robot::RobotKind::kDigitV3) return config;
  // Digit v3 (docs/digit_v3.md, "Walking"): the stiff joint gains its compliant legs need, the
  // toe motors for the swing foot.
  // The Kd terms run in the drives (docs/digit_v3.md, "Damping in the drives"): in the controller
  // they act on rates 2.5 ms old plus the actuation delay, and with 2 ms of it the robot fell
  // standing. drive_kd_max: the drives' damping limits (the low-level API's: hip roll 66.8, hip
  // yaw 26.1, hip pitch and knee 38.05, toes 28.55, arms 66.8 and 26.1 N m s/rad, rounded
  // down); the swing knee and hip pitch need 60 (38 fell turning), the rest stays on the sample.
  config.pd.damping_in_drive = true;
  config.pd.hip_roll = {600, 60, 66.8};
  config.pd.hip_yaw = {300, 26, 26.1};
  config.pd.hip_pitch = {600, 60, 38.0};
  config.pd.knee = {1400, 60, 38.0};
  config.pd.ankle = {400, 20, 28.5};
  config.pd.arm = {400, 26, 26.1};
  // With the rates' delay gone from the damping, the IK's torso and CoM height feedback (20 and
  // 10 /s) shook the standing robot off its feet under 2 ms of actuation delay.
  config.ik.torso_orientation.gain_per_s = 10.0;
  config.ik.com_height.gain_per_s = 5.0;
  // Feed-forward through the rods (the open tree's inverse dynamics misses their forces).
  config.pd.gravity_feedforward = true;
  // The compliant legs let the CoM bob +-5 cm each step (the LIP's constant height lost): a
  // vertical spring-damper on the CoM through the stance leg's force holds it (10 Hz-ish, damped).
  // The damping is about 1.5 x critical for the legs' spring-mass mode (a stance leg deflects
  // ~18 mm under ~670 N: k ~ 37 kN/m, critical 2 sqrt(k / m) ~ 55 /s); at 20 /s the robot hopped
  // once a step (ground force 0.2-1.6 x weight, both feet off the ground 9 % of the time).
  config.pd.support_height_kp_per_s2 = 100.0;
  config.pd.support_height_kd_per_s = 80.0;
  // The loaded leg's reference follows the measurement (no wind-up against the ground through
  // the springs), the swing leg tracks its path.
  config.pd.reference_integration = control::ReferenceIntegration::kMeasuredWhenLoaded;
  // The stance knee keeps its full Kd (in the drive): at 0.3 of it, the new stance leg gave way
  // after a backward step's landing (knee at its 231 N m, the CoM dropped 2 cm and rebounded
  // into a hop) and lateral walking lost the frontal state on some seeds
  // (docs/digit_v3.md, "The stance knee's damping and the speed trim").
  // With it the robot crept 5 mm/s in place and walked 7 % fast, at a zero pre-impact error: the
  // speed trim (footstep.velocity_trim, forward, on both robots) removes that.
  // Nearly as tall as the stand (CoM 0.952 m): a bent knee saturates (231 N m) in stance.
  config.gait.com_height_m = 0.97;
  config.gait.swing_clearance_m = 0.07;
  // Sideways at 0.5 m/s the fixed 0.22 m width leaves the narrow step 0.08 m (at the feet's
  // bound): 3 of 12 walks fell (sim.seed 1-6, both ways); keeping it 0.12 wide, 1 of 12.
  config.gait.min_narrow_step_width_m = 0.12;
  config.gait.touchdown_min_phase = 0.85;
  // Its steps switch at 0.85-0.9 T: planned at T it walked 10 % fast (0.55 m/s for 0.5); at 0.85
  // it crept forward in place (0.2-0.44 m in 60 s); 0.92 walks 0.538 and drifts 0.08-0.15 m.
  config.gait.planned_touchdown_phase = 0.92;
  // Arm swing is not tuned on Digit v3 yet (its shoulder frames differ from digit_like's).
  config.gait.arm_swing_rad_per_m = 0.0;
  // Step-timing adaptation made Digit v3 drift 0.56 m in place and fall in the long walk
  // (docs/step_timing.md): off until its gait is steadier.
  config.gait.timing.adapt = false;
  // Speed schedules (docs/digit_v3.md, "Forward 1.2 m/s and the envelope ramp"): at 1 m/s the
  // swing foot met the ground late and the gait hopped (both feet off the ground 13 % of the
  // time, 6 of 6 walks fell); a 2 cm deeper landing and 0.28 s steps there walk it (6 of 6).
  // Backward the shorter steps hopped (29 % at -0.6 m/s): there the steps lengthen instead.
  config.gait.landing_depth_m_per_mps = 0.017;
  config.gait.timing.shortening_s_per_mps = 0.02;
  config.gait.timing.backward_shortening_s_per_mps = -0.06;
  // The command envelope is what it walked from every one of three starts in `lipwalk experiment
  // envelope --set robot=digit_v3` (64c1d4a): forward 1.1 (kept at 1.0), backward 0.5, sideways
  // 0.4, turning 0.5 rad/s in place and at -0.5 while walking 0.5 m/s (+0.5 walked 2 of 3).
  config.envelope.max_backward_mps = 0.5;
  config.envelope.max_lateral_mps = 0.4;
  config.envelope.max_yaw_rate_radps = 0.5;
  // The estimator stays `onboard` (the WalkConfig default): its leg-load contact solves the
  // closed chains (springs and rod forces) on Digit v3 (docs/estimation.md). A landing foot
  // often carries a quarter of the weight until the old one lifts: at 0.4 the step ran to its
  // late switch.
  config.estimation.contact_on_load_fraction = 0.25;
  config.estimation.contact_off_load_fraction = 0.15;
  return config;
}

namespace {

// The robot a configuration document names (digit_like when it names none); a bad value is
// reported by the full parse that follows.
robot::RobotKind RobotNamedIn(const YAML::Node& document) {
  if (document.IsMap() && document["robot"] && document["robot"].IsScalar()) {
    for (const auto& [name, kind] : RobotKindNames()) {
      if (document["robot"].Scalar() == name) return kind;
    }
  }
  return robot::RobotKind::kDigitLike;
}

// The leaves of `node` (maps recursed; scalars and lists whole) that differ from `reference`.
YAML::Node Differences(const YAML::Node& node, const YAML::Node& reference) {
  if (node.IsMap()) {
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& item : node) {
      const std::string key = item.first.Scalar();
      const YAML::Node child = Differences(item.second, reference[key]);
      if (!child.IsNull()) out[key] = child;
    }
    return out.size() > 0 ? out : YAML::Node();
  }
  const bool same = reference && YAML::Dump(node) == YAML::Dump(reference);
  return same ? YAML::Node() : node;
}

}  // namespace

WalkConfig ParseWalkConfig(const std::string& yaml_text, const std::string& source_name) {
  const schema::Where where(source_name);
  const YAML::Node document = LoadOneDocument(yaml_text, where);
  WalkConfig config = RobotDefaults(RobotNamedIn(document));
  schema::ParseStruct(document, where.At(document.Mark()), config);
  return config;
}

WalkConfig LoadWalkConfig(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(path + ": is a directory, not a configuration file");
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw InputError(path + ": cannot open the configuration file: " + std::strerror(errno));
  }
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) {
    throw InputError(path + ": cannot read the configuration file: " + std::strerror(errno));
  }
  return ParseWalkConfig(text.str(), path);
}

std::string ToYaml(const WalkConfig& config) {
  std::string out =
      "# lipwalk walk configuration: every key with its value. Comments give each key's meaning\n"
      "# and allowed values; a key left out takes its default.\n";
  schema::WriteBlockStruct(config, 0, out);
  return out;
}

WalkConfig DemoConfig() {
  WalkConfig config;
  config.sim.duration_s = 30.0;
  // Stand and step in place (gait.stand_s + gait.step_in_place_s = 3 s), then walk.
  config.command = {{0.0, 0.0, 0.0, 0.0}, {3.0, 0.1, 0.0, 0.0}, {15.0, 0.2, 0.0, 0.0}};
  config.sim.stop_at_end_s = 4.0;  // and ends with a clean stop, stepping in place
  return config;
}

void ValidateWalkConfig(const WalkConfig& config, const std::string& source_name) {
  schema::CheckStruct(config, schema::Where(source_name, false));
}

void ApplyOverride(WalkConfig& config, const std::string& assignment,
                   const std::string& source_name) {
  const schema::Where where(source_name, false);
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0) {
    where.Fail("expected key.path=value, got " + schema::QuoteYaml(assignment));
  }
  const std::string path = assignment.substr(0, equals);
  std::vector<std::string> keys;
  for (std::size_t start = 0;;) {
    const std::size_t dot = path.find('.', start);
    keys.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (keys.back().empty()) where.Fail("expected key.path=value, got an empty key in " + path);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node node;
  try {
    node = YAML::Load(assignment.substr(equals + 1));
  } catch (const YAML::ParserException& error) {
    where.Key(path, YAML::Mark::null_mark()).Fail("malformed YAML value: " + error.msg);
  }
  // Nest the value under its keys, {a: {b: value}}, and parse that like a file.
  for (auto key = keys.rbegin(); key != keys.rend(); ++key) {
    YAML::Node parent(YAML::NodeType::Map);
    parent[*key] = node;
    node.reset(parent);  // rebinds; `node = parent` would alias the two nodes
  }
  WalkConfig edited = config;
  schema::ParseStruct(node, where, edited);
  if (edited.robot != config.robot) {
    // Rebase: what the configuration set away from the old robot's defaults, over the new one's.
    const YAML::Node changed =
        Differences(YAML::Load(ToYaml(config)), YAML::Load(ToYaml(RobotDefaults(config.robot))));
    WalkConfig rebased = RobotDefaults(edited.robot);
    if (changed.IsMap()) {
      YAML::Node kept = changed;
      kept.remove("robot");
      schema::ParseStruct(kept, where, rebased);
    }
    edited = std::move(rebased);
  }
  config = std::move(edited);
}

std::vector<KeyInfo> WalkConfigKeys() {
  const WalkConfig defaults;
  std::vector<KeyInfo> keys;
  schema::ListKeys(defaults, "", keys);
  return keys;
}

CommandSegment CommandAt(const std::vector<CommandSegment>& schedule, double t_s) {
  CommandSegment current;
  for (const CommandSegment& segment : schedule) {
    if (segment.t_s > t_s) break;
    current = segment;
  }
  return current;
}

std::string ToString(control::VelocitySource source) {
  return schema::NameOf(control::VelocitySourceNames(), source);
}

std::string ToString(control::ReferenceIntegration integration) {
  return schema::NameOf(control::ReferenceIntegrationNames(), integration);
}

std::string ToString(estimation::EstimatorKind kind) {
  return schema::NameOf(estimation::EstimatorKindNames(), kind);
}

#define LIPWALK_CONFIG_EQUALITY(T)                                              \
  bool operator==(const T& a, const T& b) { return schema::EqualStruct(a, b); } \
  bool operator!=(const T& a, const T& b) { return !schema::EqualStruct(a, b); }
LIPWALK_CONFIG_EQUALITY(SimConfig)
LIPWALK_CONFIG_EQUALITY(CommandSegment)
LIPWALK_CONFIG_EQUALITY(Disturbance)
LIPWALK_CONFIG_EQUALITY(WorldConfig)
LIPWALK_CONFIG_EQUALITY(WalkConfig)
#undef LIPWALK_CONFIG_EQUALITY

std::string ToString(TerrainKind kind) { return schema::NameOf(TerrainKindNames(), kind); }

std::ostream& operator<<(std::ostream& out, const WalkConfig& config) {
  return out << ToYaml(config);
}

}  // namespace lipwalk::config
