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

// The field tables: every configuration key, once. A field is one line here (key, member,
// allowed values, meaning) plus its member and default in walk_config.h.
namespace lipwalk::config::schema {
namespace {

constexpr std::uint64_t kAnySeed = std::numeric_limits<std::uint64_t>::max();
const Range kWeight = Closed(0.0, 1e6);
const Range kGain = Closed(0.0, 1000.0);  // 1/s

}  // namespace

const Names<VelocitySource>& VelocitySourceNames() {
  static const Names<VelocitySource> names = {
      {"angular_momentum", VelocitySource::kAngularMomentum},
      {"com_velocity", VelocitySource::kComVelocity}};
  return names;
}

const Names<FootstepGain>& FootstepGainNames() {
  static const Names<FootstepGain> names = {{"deadbeat", FootstepGain::kDeadbeat},
                                            {"lqr", FootstepGain::kLqr}};
  return names;
}

const Names<ReferenceIntegration>& ReferenceIntegrationNames() {
  static const Names<ReferenceIntegration> names = {
      {"previous_reference", ReferenceIntegration::kPreviousReference},
      {"measured", ReferenceIntegration::kMeasured}};
  return names;
}

template <>
const Schema<SimConfig>& SchemaOf() {
  using S = SimConfig;
  static const Schema<S> schema{Style::kBlock, {
      Number("duration_s", &S::duration_s, OpenClosed(0.0, 3600.0), "simulated time"),
      Int("seed", &S::seed, 0, kAnySeed, "seeds every random draw of the run"),
      Text("model", &S::model, "scene MJCF path; empty: the shipped models/scene.xml"),
      Number("log_rate_hz", &S::log_rate_hz, Closed(10.0, 1000.0), "rows per second of log.csv"),
      Number("friction", &S::friction, Closed(0.05, 3.0), "floor sliding friction coefficient"),
      Number("stop_at_end_s", &S::stop_at_end_s, Closed(0.0, 3600.0),
             "last seconds: clean stop, stepping in place (0: walk to the end)"),
  }};
  return schema;
}

template <>
const Schema<CommandSegment>& SchemaOf() {
  using S = CommandSegment;
  static const Schema<S> schema{Style::kFlow, {
      Number("t_s", &S::t_s, Closed(0.0, 3600.0), "start, in simulated time").Required(),
      Number("vx_mps", &S::vx_mps, Closed(-1.5, 1.5), "forward velocity"),
      Number("vy_mps", &S::vy_mps, Closed(-0.6, 0.6), "lateral velocity, +y to the left"),
      Number("yaw_rate_radps", &S::yaw_rate_radps, Closed(-1.0, 1.0), "turning rate"),
  }};
  return schema;
}

template <>
const Schema<Disturbance>& SchemaOf() {
  using S = Disturbance;
  static const Schema<S> schema{Style::kFlow, {
      Number("t_s", &S::t_s, Closed(0.0, 3600.0), "start, in simulated time").Required(),
      Numbers("force_N", &S::force_N, Closed(-2000.0, 2000.0), "world frame").Required(),
      Number("duration_s", &S::duration_s, OpenClosed(0.0, 5.0), "how long the force lasts"),
  }};
  return schema;
}

template <>
const Schema<GaitConfig>& SchemaOf() {
  using S = GaitConfig;
  static const Schema<S> schema{Style::kBlock, {
      Number("step_time_s", &S::step_time_s, Closed(0.2, 0.6), "step duration T"),
      Number("step_width_m", &S::step_width_m, Closed(0.1, 0.4), "nominal step width"),
      Number("com_height_m", &S::com_height_m, Closed(0.6, 1.1), "LIP height z0"),
      Number("swing_clearance_m", &S::swing_clearance_m, Closed(0.02, 0.25), "swing apex"),
      Number("landing_depth_m", &S::landing_depth_m, Closed(0.0, 0.03),
             "swing target below the floor"),
      Number("touchdown_min_phase", &S::touchdown_min_phase, Closed(0.3, 1.0),
             "earliest switch on contact, x T"),
      Number("swing_horizontal_finish_phase", &S::swing_horizontal_finish_phase,
             Closed(0.3, 1.0), "swing foot's horizontal motion done at, x T"),
      Number("late_touchdown_phase", &S::late_touchdown_phase, Closed(1.0, 2.0),
             "switch anyway, x T"),
      Number("stand_s", &S::stand_s, Closed(0.0, 10.0), "balance before stepping"),
      Number("step_in_place_s", &S::step_in_place_s, Closed(0.0, 30.0),
             "stepping in place before the command"),
      Number("turn_lookahead_steps", &S::turn_lookahead_steps, Closed(0.0, 2.0),
             "turning: steps planned in the heading of touchdown + this x T"),
  }};
  return schema;
}

template <>
const Schema<EnvelopeConfig>& SchemaOf() {
  using S = EnvelopeConfig;
  static const Schema<S> schema{Style::kBlock, {
      Number("max_forward_mps", &S::max_forward_mps, Closed(0.0, 1.5), "largest vx"),
      Number("max_backward_mps", &S::max_backward_mps, Closed(0.0, 1.5), "largest -vx"),
      Number("max_lateral_mps", &S::max_lateral_mps, Closed(0.0, 0.6), "largest |vy|"),
      Number("max_yaw_rate_radps", &S::max_yaw_rate_radps, Closed(0.0, 1.0),
             "largest |yaw rate|"),
      Number("acceleration_mps2", &S::acceleration_mps2, Closed(0.01, 5.0),
             "rate limit on vx and vy"),
      Number("yaw_acceleration_radps2", &S::yaw_acceleration_radps2, Closed(0.01, 10.0),
             "rate limit on the yaw rate"),
  }};
  return schema;
}

template <>
const Schema<PlaneAdaptation>& SchemaOf() {
  using S = PlaneAdaptation;
  static const Schema<S> schema{Style::kFlow, {
      Flag("adapt", &S::adapt, "the neural regulator corrects the footstep"),
  }};
  return schema;
}

template <>
const Schema<FootstepConfig>& SchemaOf() {
  using S = FootstepConfig;
  static const Schema<S> schema{Style::kBlock, {
      Section("sagittal", &S::sagittal, "neural regulator on the sagittal plane"),
      Section("frontal", &S::frontal, "neural regulator on the frontal plane"),
      Choice("velocity_source", &S::velocity_source, VelocitySourceNames(),
             "LIP velocity estimate"),
      Choice("sagittal_gain", &S::sagittal_gain, FootstepGainNames(), "footstep gain K"),
      Choice("frontal_gain", &S::frontal_gain, FootstepGainNames(), "footstep gain K"),
      Number("lqr_q_position", &S::lqr_q_position, Closed(0.0, 1e6), "LQR weight, position"),
      Number("lqr_q_velocity", &S::lqr_q_velocity, Closed(0.0, 1e6), "LQR weight, velocity"),
      Number("lqr_r_placement", &S::lqr_r_placement, Closed(1e-6, 1e6),
             "LQR weight, footstep correction"),
  }};
  return schema;
}

template <>
const Schema<RegulatorConfig>& SchemaOf() {
  using S = RegulatorConfig;
  static const Schema<S> schema{Style::kBlock, {
      Int("hidden_units", &S::hidden_units, 1, 64, "neurons in the hidden layer"),
      Number("learning_rate", &S::learning_rate, Closed(0.0, 0.5),
             "normalized learning rate: fraction of the one-step least-squares correction"),
      Number("output_limit_m", &S::output_limit_m, OpenClosed(0.0, 0.5),
             "bound on the footstep correction"),
      Int("seed", &S::seed, 0, kAnySeed, "initial weights"),
  }};
  return schema;
}

template <>
const Schema<IkConfig>& SchemaOf() {
  using S = IkConfig;
  static const Schema<S> schema{Style::kBlock, {
      Choice("reference_integration", &S::reference_integration, ReferenceIntegrationNames(),
             "q_d integrates from"),
      Number("com_height_weight", &S::com_height_weight, kWeight, "task weight"),
      Number("com_height_gain", &S::com_height_gain, kGain, "1/s"),
      Number("com_xy_weight", &S::com_xy_weight, kWeight, "while walking"),
      Number("com_xy_gain", &S::com_xy_gain, kGain, "1/s, while walking"),
      Number("com_xy_weight_standing", &S::com_xy_weight_standing, kWeight, "while standing"),
      Number("com_xy_gain_standing", &S::com_xy_gain_standing, kGain, "1/s, while standing"),
      Number("torso_weight", &S::torso_weight, kWeight, "torso upright"),
      Number("torso_gain", &S::torso_gain, kGain, "1/s"),
      Number("swing_position_weight", &S::swing_position_weight, kWeight, "swing foot"),
      Number("swing_position_gain", &S::swing_position_gain, kGain, "1/s"),
      Number("swing_orientation_weight", &S::swing_orientation_weight, kWeight, "swing foot"),
      Number("swing_orientation_gain", &S::swing_orientation_gain, kGain, "1/s"),
      Number("posture_weight", &S::posture_weight, kWeight, "legs to the nominal posture"),
      Number("arm_posture_weight", &S::arm_posture_weight, kWeight, "arms to the nominal posture"),
      Number("damping", &S::damping, kWeight, "weight on joint velocity"),
      Number("max_reference_offset_rad", &S::max_reference_offset_rad, OpenClosed(0.0, 2.0),
             "clamp on |q_d - q|"),
  }};
  return schema;
}

template <>
const Schema<PdGains>& SchemaOf() {
  using S = PdGains;
  static const Schema<S> schema{Style::kFlow, {
      Number("kp", &S::kp, Closed(0.0, 5000.0), "Nm/rad"),
      Number("kd", &S::kd, Closed(0.0, 500.0), "Nm s/rad"),
  }};
  return schema;
}

template <>
const Schema<PdConfig>& SchemaOf() {
  using S = PdConfig;
  static const Schema<S> schema{Style::kBlock, {
      Section("hip_roll", &S::hip_roll, ""),
      Section("hip_yaw", &S::hip_yaw, ""),
      Section("hip_pitch", &S::hip_pitch, ""),
      Section("knee", &S::knee, ""),
      Section("ankle", &S::ankle, "swing ankle; the stance ankle gets no torque"),
      Section("arm", &S::arm, ""),
      Number("stance_kd_ramp_s", &S::stance_kd_ramp_s, Closed(0.0, 0.1),
             "new stance leg's Kd ramps from 0"),
  }};
  return schema;
}

template <>
const Schema<WalkConfig>& SchemaOf() {
  using S = WalkConfig;
  static const Schema<S> schema{Style::kBlock, {
      Section("sim", &S::sim, "simulation"),
      List("command", &S::command, "piecewise-constant velocity schedule, sorted by t_s",
           StrictlyIncreasing("t_s", &CommandSegment::t_s)),
      List("disturbances", &S::disturbances, "forces on the torso, in any order"),
      Section("envelope", &S::envelope, "command limits: clamped beyond, rate limited"),
      Section("gait", &S::gait, "step timing and geometry"),
      Section("footstep", &S::footstep, "footstep controller"),
      Section("regulator", &S::regulator, "neural regulator of the footstep"),
      Section("ik", &S::ik, "QP inverse kinematics"),
      Section("pd", &S::pd, "joint PD: kp [0, 5000] Nm/rad, kd [0, 500] Nm s/rad"),
  }};
  return schema;
}

}  // namespace lipwalk::config::schema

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

WalkConfig ParseWalkConfig(const std::string& yaml_text, const std::string& source_name) {
  const schema::Where where(source_name);
  const YAML::Node document = LoadOneDocument(yaml_text, where);
  WalkConfig config;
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

std::string ToString(VelocitySource source) {
  return schema::NameOf(schema::VelocitySourceNames(), source);
}

std::string ToString(ReferenceIntegration integration) {
  return schema::NameOf(schema::ReferenceIntegrationNames(), integration);
}

#define LIPWALK_CONFIG_EQUALITY(T)                                                    \
  bool operator==(const T& a, const T& b) { return schema::EqualStruct(a, b); }       \
  bool operator!=(const T& a, const T& b) { return !schema::EqualStruct(a, b); }
LIPWALK_CONFIG_EQUALITY(SimConfig)
LIPWALK_CONFIG_EQUALITY(EnvelopeConfig)
LIPWALK_CONFIG_EQUALITY(CommandSegment)
LIPWALK_CONFIG_EQUALITY(Disturbance)
LIPWALK_CONFIG_EQUALITY(GaitConfig)
LIPWALK_CONFIG_EQUALITY(PlaneAdaptation)
LIPWALK_CONFIG_EQUALITY(FootstepConfig)
LIPWALK_CONFIG_EQUALITY(RegulatorConfig)
LIPWALK_CONFIG_EQUALITY(IkConfig)
LIPWALK_CONFIG_EQUALITY(PdGains)
LIPWALK_CONFIG_EQUALITY(PdConfig)
LIPWALK_CONFIG_EQUALITY(WalkConfig)
#undef LIPWALK_CONFIG_EQUALITY

std::ostream& operator<<(std::ostream& out, const WalkConfig& config) {
  return out << ToYaml(config);
}

}  // namespace lipwalk::config
