#include "config/walk_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/data_dir.h"
#include "common/error.h"

namespace lipwalk::config {
namespace {

std::string DataPath(const std::string& relative) { return (DataDir() / relative).string(); }

// The message of the InputError that `parse` throws; a test failure if it throws nothing.
template <class F>
std::string ErrorOf(F parse) {
  try {
    parse();
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

std::string ParseError(const std::string& yaml) {
  return ErrorOf([&] { ParseWalkConfig(yaml, "bad.yaml"); });
}

bool StartsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

WalkConfig RoundTrip(const WalkConfig& config) {
  return ParseWalkConfig(ToYaml(config), "round-trip.yaml");
}

// ---- Defaults and the shipped profiles ----

TEST(WalkConfigDefaults, PassValidation) {
  EXPECT_NO_THROW(ValidateWalkConfig(WalkConfig{}, "defaults"));
  EXPECT_NO_THROW(ValidateWalkConfig(DemoConfig(), "demo"));
}

TEST(WalkConfigDefaults, EmptyInputsGiveTheDefaults) {
  for (const std::string yaml :
       {"", "# only a comment\n", "~\n", "sim:\n", "command: []\n", "command:\n", "gait: {}\n",
        "disturbances: []\n", "sim:\n  model:\n"}) {
    SCOPED_TRACE(yaml);
    EXPECT_EQ(ParseWalkConfig(yaml, "empty.yaml"), WalkConfig{});
  }
}

TEST(WalkConfigDefaults, KeysLeftOutKeepTheirDefaults) {
  const WalkConfig c =
      ParseWalkConfig("gait:\n  step_time_s: 0.35\npd:\n  knee: {kp: 700}\n", "partial.yaml");
  WalkConfig expected;
  expected.gait.step_time_s = 0.35;
  expected.pd.knee.kp_Nm_per_rad = 700.0;
  EXPECT_EQ(c, expected);
  EXPECT_EQ(c.pd.knee.kd_Nms_per_rad, 100.0);
}

TEST(WalkConfigDefaults, DemoConfigIsTheDefaultsWithTheDemoSchedule) {
  WalkConfig demo = DemoConfig();
  EXPECT_EQ(demo.sim.duration_s, 30.0);
  ASSERT_EQ(demo.command.size(), 3u);
  EXPECT_EQ(demo.command[1].vx_mps, 0.1);
  EXPECT_EQ(demo.command[2].vx_mps, 0.2);
  // Everything but the schedule (its commands, its length, its final stop) is the default.
  demo.sim.duration_s = WalkConfig{}.sim.duration_s;
  demo.sim.stop_at_end_s = WalkConfig{}.sim.stop_at_end_s;
  demo.command = WalkConfig{}.command;
  EXPECT_EQ(demo, WalkConfig{});
}

TEST(ShippedConfigs, DemoFileIsDemoConfig) {
  EXPECT_EQ(LoadWalkConfig(DataPath("configs/demo.yaml")), DemoConfig());
}

TEST(ShippedConfigs, EveryOneLoadsValidatesAndRoundTrips) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(DataPath("configs"))) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    names.insert(entry.path().filename().string());
    const WalkConfig config = LoadWalkConfig(entry.path().string());
    EXPECT_NO_THROW(ValidateWalkConfig(config, entry.path().string()));
    EXPECT_EQ(RoundTrip(config), config);
    // Each file says what it is on its first line.
    std::ifstream file(entry.path());
    std::string first_line;
    std::getline(file, first_line);
    EXPECT_TRUE(StartsWith(first_line, "# ")) << first_line;
  }
  for (const char* expected :
       {"demo.yaml", "paper-velocity.yaml", "lateral.yaml", "in-place.yaml", "long-walk.yaml"}) {
    EXPECT_EQ(names.count(expected), 1u) << expected;
  }
}

TEST(ShippedConfigs, ProfilesHaveTheirSchedules) {
  const WalkConfig paper = LoadWalkConfig(DataPath("configs/paper-velocity.yaml"));
  EXPECT_EQ(paper.sim.duration_s, 80.0);
  ASSERT_EQ(paper.command.size(), 4u);
  const double vx[] = {0.0, 0.15, 0.25, 0.3};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(paper.command[i], (CommandSegment{20.0 * i, vx[i], 0.0, 0.0}));
  }

  const WalkConfig lateral = LoadWalkConfig(DataPath("configs/lateral.yaml"));
  EXPECT_EQ(lateral.sim.duration_s, 60.0);
  ASSERT_EQ(lateral.command.size(), 2u);
  EXPECT_EQ(lateral.command[0], (CommandSegment{0.0, 0.0, 0.1, 0.0}));
  EXPECT_EQ(lateral.command[1], (CommandSegment{30.0, 0.0, -0.1, 0.0}));

  const WalkConfig in_place = LoadWalkConfig(DataPath("configs/in-place.yaml"));
  EXPECT_EQ(in_place.sim.duration_s, 60.0);
  EXPECT_EQ(in_place.command, WalkConfig{}.command);

  const WalkConfig long_walk = LoadWalkConfig(DataPath("configs/long-walk.yaml"));
  EXPECT_EQ(long_walk.sim.duration_s, 600.0);
  ASSERT_EQ(long_walk.command.size(), 1u);
  EXPECT_EQ(long_walk.command[0], (CommandSegment{0.0, 0.2, 0.0, 0.0}));

  // All but the schedule is the default in each profile.
  for (WalkConfig config : {paper, lateral, in_place, long_walk}) {
    config.sim.duration_s = WalkConfig{}.sim.duration_s;
    config.command = WalkConfig{}.command;
    EXPECT_EQ(config, WalkConfig{});
  }
}

// ---- Every key: settable, compared, serialized ----

// A valid value different from the default, derived from the key's allowed values, so that a key
// added to the tables is exercised here without editing this test.
std::string OtherValue(const KeyInfo& key) {
  if (key.path == "sim.model") return "\"models/a \\\"quoted\\\" # scene: \\u00e9\\n.xml\"";
  if (key.path == "command") {
    return "[{t_s: 0, vx_mps: 0.1}, {t_s: 2.5, vx_mps: -0.2, vy_mps: 0.05}]";
  }
  if (key.path == "disturbances") {
    return "[{t_s: 1.5, force_N: [10, -20.5, 0], duration_s: 0.2}, {t_s: 0.5, force_N: [0, 0, "
           "-1999.75]}]";
  }
  if (key.allowed == "true | false") return key.default_value == "true" ? "false" : "true";
  if (StartsWith(key.allowed, "one of ")) {
    std::istringstream names(key.allowed.substr(7));
    std::string name;
    while (names >> name) {
      if (name != "|" && name != key.default_value) return name;
    }
  }
  if (key.allowed == "integer >= 0") return key.default_value == "0" ? "18446744073709551615" : "0";
  long long lo_int = 0;
  long long hi_int = 0;
  if (std::sscanf(key.allowed.c_str(), "integer in [%lld, %lld]", &lo_int, &hi_int) == 2) {
    return std::to_string(std::to_string(lo_int) == key.default_value ? hi_int : lo_int);
  }
  double lo = 0.0;
  double hi = 0.0;
  int count = 0;
  if (std::sscanf(key.allowed.c_str(), "%d numbers, each in [%lf, %lf]", &count, &lo, &hi) == 3) {
    std::string list = "[";
    for (int i = 0; i < count; ++i)
      list += (i ? ", " : "") + std::to_string(lo + (hi - lo) / (i + 3));
    return list + "]";
  }
  if (std::sscanf(key.allowed.c_str() + 1, "%lf, %lf", &lo, &hi) == 2) {
    // A value with a long decimal expansion, to check the round trip is exact.
    const double value = lo + (hi - lo) / 3.0;
    std::ostringstream text;
    text.precision(17);
    text << value;
    return text.str();
  }
  ADD_FAILURE() << "no test value for " << key.path << " (" << key.allowed << ")";
  return key.default_value;
}

TEST(WalkConfigKeys, ListsEveryKeyOnceWithItsDefault) {
  const std::vector<KeyInfo> keys = WalkConfigKeys();
  std::set<std::string> paths;
  for (const KeyInfo& key : keys) {
    EXPECT_TRUE(paths.insert(key.path).second) << key.path;
    // The default, set explicitly, changes nothing.
    WalkConfig config;
    ApplyOverride(config, key.path + "=" + key.default_value, "--set");
    EXPECT_EQ(config, WalkConfig{}) << key.path;
  }
  // Tunables that once never reached YAML are keys now.
  for (const char* path :
       {"control_period_s", "gait.swing_target_freeze_phase", "footstep.sagittal_error_weights",
        "footstep.max_step_length_m", "regulator.input_weight_std", "ik.posture.gain_per_s",
        "ik.max_qp_iterations", "pd.swing_feedforward", "pd.damping_mode_kd_Nms_per_rad"}) {
    EXPECT_EQ(paths.count(path), 1u) << path;
  }
  EXPECT_EQ(paths.count("gait.step_time_s"), 1u);
  EXPECT_EQ(paths.count("pd.hip_roll.kp"), 1u);
  EXPECT_EQ(paths.count("footstep.frontal.adapt"), 1u);
}

TEST(WalkConfigKeys, EachKeyIsComparedAndRoundTrips) {
  WalkConfig everything;
  for (const KeyInfo& key : WalkConfigKeys()) {
    SCOPED_TRACE(key.path);
    const std::string assignment = key.path + "=" + OtherValue(key);
    WalkConfig one;
    ApplyOverride(one, assignment, "--set");
    EXPECT_NE(one, WalkConfig{}) << assignment;  // equality sees this field
    EXPECT_EQ(RoundTrip(one), one);              // ToYaml writes it and the parser reads it
    ApplyOverride(everything, assignment, "--set");
  }
  EXPECT_EQ(RoundTrip(everything), everything);
  EXPECT_EQ(ToYaml(RoundTrip(everything)), ToYaml(everything));
  EXPECT_EQ(everything.sim.model, "models/a \"quoted\" # scene: \xc3\xa9\n.xml");
  EXPECT_EQ(everything.sim.seed, 0u);
  EXPECT_EQ(everything.regulator.seed, 0u);
  EXPECT_EQ(everything.footstep.velocity_source, control::VelocitySource::kComVelocity);
}

// Each bounded key (numbers, integers, number lists) rejects a value just beyond its upper bound,
// naming the key; derived from the key's allowed values, so new keys are covered.
TEST(WalkConfigKeys, EachBoundedKeyIsRangeChecked) {
  int checked = 0;
  std::set<std::string> world_keys;
  for (const KeyInfo& key : WalkConfigKeys()) {
    SCOPED_TRACE(key.path);
    double lo = 0.0;
    double hi = 0.0;
    long long lo_int = 0;
    long long hi_int = 0;
    int count = 0;
    std::string beyond;
    if (std::sscanf(key.allowed.c_str(), "integer in [%lld, %lld]", &lo_int, &hi_int) == 2) {
      beyond = std::to_string(hi_int + 1);
    } else if (std::sscanf(key.allowed.c_str(), "%d numbers, each in [%lf, %lf]", &count, &lo,
                           &hi) == 3) {
      beyond = "[";
      for (int i = 0; i < count; ++i) beyond += (i ? ", " : "") + std::to_string(hi + 1.0);
      beyond += "]";
    } else if ((key.allowed[0] == '[' || key.allowed[0] == '(') &&
               std::sscanf(key.allowed.c_str() + 1, "%lf, %lf", &lo, &hi) == 2) {
      beyond = std::to_string(hi + std::max(1.0, std::abs(hi)));
    } else {
      continue;
    }
    WalkConfig config;
    try {
      ApplyOverride(config, key.path + "=" + beyond, "--set");
      ADD_FAILURE() << key.path << "=" << beyond << " was accepted";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(key.path), std::string::npos) << error.what();
    }
    EXPECT_EQ(config, WalkConfig{});
    ++checked;
    if (StartsWith(key.path, "world.")) world_keys.insert(key.path);
  }
  EXPECT_GT(checked, 50);
  for (const char* path : {"world.friction",
                           "world.terrain.slope_deg",
                           "world.terrain.height_m",
                           "world.terrain.cell_m",
                           "world.terrain.start_x_m",
                           "world.payload.mass_kg",
                           "world.payload.com_offset_m",
                           "world.sensors.encoder_resolution_rad",
                           "world.sensors.encoder_noise_rad",
                           "world.sensors.joint_velocity_filter_s",
                           "world.sensors.joint_velocity_noise_radps",
                           "world.sensors.torque_noise_Nm",
                           "world.sensors.imu_tilt_noise_rad",
                           "world.sensors.imu_yaw_drift_radps",
                           "world.sensors.gyro_noise_radps",
                           "world.sensors.gyro_bias_walk_radps_per_sqrt_s",
                           "world.sensors.accelerometer_noise_mps2",
                           "world.sensors.accelerometer_bias_mps2",
                           "world.sensors.latency_ticks",
                           "world.sensors.robot_estimate.velocity_noise_mps",
                           "world.sensors.robot_estimate.velocity_bias_mps",
                           "world.actuation_delay_ticks",
                           "world.measurement_fault.t_s",
                           "world.measurement_fault.ticks"}) {
    EXPECT_EQ(world_keys.count(path), 1u) << path;
  }
}

TEST(RoundTrip, DefaultsAndDemo) {
  EXPECT_EQ(RoundTrip(WalkConfig{}), WalkConfig{});
  EXPECT_EQ(RoundTrip(DemoConfig()), DemoConfig());
}

TEST(RoundTrip, AwkwardValuesAreExact) {
  WalkConfig c;
  c.sim.seed = std::numeric_limits<std::uint64_t>::max();
  c.sim.duration_s = 0.1 + 0.2;  // 0.30000000000000004
  c.sim.model = std::string("tab\there, nul") + '\0' + "byte, \x7f, back\\slash";
  c.regulator.learning_rate = 1.2345678901234567e-5;
  c.regulator.phi_max_m = 5e-324;  // the smallest subnormal
  c.ik.com_height.weight = 999999.99999999988;
  c.command = {{0.0, -0.0, 1e-17, 0.0}, {std::nextafter(0.0, 1.0), 1.5, -0.6, 0.0}};
  ASSERT_NO_THROW(ValidateWalkConfig(c, "awkward"));
  const WalkConfig back = RoundTrip(c);
  EXPECT_EQ(back, c);
  EXPECT_EQ(back.sim.model, c.sim.model);
}

TEST(RoundTrip, ToYamlIsCommented) {
  const std::string yaml = ToYaml(WalkConfig{});
  EXPECT_TRUE(StartsWith(yaml, "# "));
  EXPECT_NE(yaml.find("  step_time_s: 0.3"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("[0.2, 0.6]"), std::string::npos);
  EXPECT_NE(yaml.find("  - {t_s: 0, vx_mps: 0, vy_mps: 0, yaw_rate_radps: 0}"), std::string::npos);
  EXPECT_NE(yaml.find("disturbances: []"), std::string::npos);
  EXPECT_NE(yaml.find("  hip_roll: {kp: 500, kd: 100, drive_kd_max: 500}"), std::string::npos);
  std::ostringstream printed;
  printed << WalkConfig{};
  EXPECT_EQ(printed.str(), yaml);
}

// ---- Bad input: one message, starting with the file name, naming the key and the problem ----

struct BadInput {
  const char* name;
  std::string yaml;
  std::vector<std::string> expected;  // substrings of the message
};

void PrintTo(const BadInput& input, std::ostream* out) { *out << input.name; }

class BadInputTest : public testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, GivesOneClearMessage) {
  const BadInput& input = GetParam();
  const std::string message = ParseError(input.yaml);
  EXPECT_TRUE(StartsWith(message, "bad.yaml:")) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  for (const std::string& part : input.expected) {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
  }
}

const BadInput kBadInputs[] = {
    {"MalformedYaml",
     "sim:\n  duration_s: 10\n   seed: 1\n",
     {"bad.yaml:3:8: ", "malformed YAML", "illegal map value"}},
    {"UnclosedFlow", "sim:\n  duration_s: [1, 2\n", {"bad.yaml:3:1: ", "malformed YAML"}},
    {"Tabs", "sim:\n\tseed: 1\n", {"bad.yaml:2:", "malformed YAML"}},
    {"UnknownKey",
     "gait:\n  step_tme_s: 0.3\n",
     {"bad.yaml:2:3: ", "gait.step_tme_s: unknown key", "did you mean step_time_s?",
      "the keys of gait are: step_time_s, step_width_m, com_height_m"}},
    {"UnknownTopLevelKey",
     "sim: {}\ngati:\n  step_time_s: 0.3\n",
     {"bad.yaml:2:1: ", "gati: unknown key", "did you mean gait?",
      "the top-level keys are: robot, sim, command, disturbances, world, control_period_s, "
      "envelope, "
      "gait, footstep, regulator, ik, pd"}},
    {"UnknownKeyFarFromAny",
     "sim: {speed_of_light: 3}\n",
     {"sim.speed_of_light: unknown key; the keys of sim are: duration_s, seed"}},
    {"UnknownKeyInListItem",
     "command:\n  - {t_s: 0, vx: 0.1}\n",
     {"bad.yaml:2:14: ", "command[0].vx: unknown key", "vx_mps"}},
    {"UnknownNestedKey",
     "pd:\n  knee: {kp: 1, kd_: 2}\n",
     {"pd.knee.kd_: unknown key (did you mean kd?); the keys of pd.knee are: kp, kd"}},
    {"StringForNumber",
     "sim:\n  duration_s: \"abc\"\n",
     {"bad.yaml:2:15: ", "sim.duration_s: expected a number, got the string \"abc\""}},
    {"WordForNumber", "sim: {duration_s: abc}\n", {"sim.duration_s: expected a number"}},
    {"QuotedNumber",
     "sim: {duration_s: '60'}\n",
     {"sim.duration_s: expected a number, got the string \"60\""}},
    {"ListForNumber", "sim: {duration_s: [1]}\n", {"expected a number, got a list"}},
    {"NothingForNumber", "sim: {duration_s: }\n", {"expected a number, got nothing"}},
    {"FractionForInteger",
     "regulator: {hidden_units: 16.5}\n",
     {"regulator.hidden_units: expected an integer, got \"16.5\""}},
    {"NegativeSeed", "sim: {seed: -1}\n", {"sim.seed: -1 is out of range: integer >= 0"}},
    {"HugeSeed", "sim: {seed: 18446744073709551616}\n", {"sim.seed: ", "too large"}},
    {"IntegerOutOfRange",
     "regulator: {hidden_units: 65}\n",
     {"regulator.hidden_units: 65 is out of range: integer in [1, 64]"}},
    {"NotABool",
     "footstep:\n  frontal: {adapt: yes}\n",
     {"bad.yaml:2:20: ", "footstep.frontal.adapt: expected true or false, got \"yes\""}},
    {"UnknownEnumValue",
     "footstep: {velocity_source: imu}\n",
     {"footstep.velocity_source: unknown value \"imu\"; allowed: angular_momentum, com_velocity"}},
    {"OutOfRange",
     "gait:\n  step_time_s: 0.9\n",
     {"bad.yaml:2:16: ", "gait.step_time_s: 0.9 is out of range [0.2, 0.6]"}},
    {"OpenBound", "sim: {duration_s: 0}\n", {"sim.duration_s: 0 is out of range (0, 3600]"}},
    {"NotANumberValue", "sim: {duration_s: .nan}\n", {"sim.duration_s: .nan is out of range"}},
    {"Infinite", "gait: {stand_s: -.inf}\n", {"gait.stand_s: -.inf is out of range [0, 10]"}},
    {"Unrepresentable", "world: {friction: 1e999}\n", {"world.friction: 1e999 is too large"}},
    {"FrictionMovedToWorld",
     "sim: {friction: 0.5}\n",
     {"bad.yaml:1:7: ", "sim.friction: unknown key"}},
    {"UnknownTerrain",
     "world:\n  terrain: {kind: stairs}\n",
     {"bad.yaml:2:",
      "world.terrain.kind: unknown value \"stairs\"; allowed: flat, slope, "
      "cross_slope, step, bumps"}},
    {"SlopeTooSteep",
     "world: {terrain: {kind: slope, slope_deg: 30}}\n",
     {"world.terrain.slope_deg: 30 is out of range [-20, 20]"}},
    {"NegativeBumps",
     "world: {terrain: {kind: bumps, height_m: -0.01}}\n",
     {"world.terrain.height_m: ", "bumps need height_m >= 0"}},
    {"PayloadOffsetLength",
     "world: {payload: {com_offset_m: [0, 0]}}\n",
     {"world.payload.com_offset_m: expected a list of 3 numbers, got a list of 2"}},
    {"NegativeNoise",
     "world:\n  sensors: {gyro_noise_radps: -0.1}\n",
     {"bad.yaml:2:", "world.sensors.gyro_noise_radps: -0.1 is out of range [0, 1]"}},
    {"DelayNotAnInteger",
     "world: {actuation_delay_ticks: 1.5}\n",
     {"world.actuation_delay_ticks: "}},
    {"SectionNotAMapping",
     "gait: 3\n",
     {"bad.yaml:1:7: ", "gait: expected a mapping with the keys step_time_s", "got \"3\""}},
    {"TopLevelNotAMapping",
     "- a\n- b\n",
     {"bad.yaml:1:1: ", "expected a mapping with the keys robot, sim, command", "got a list"}},
    {"KeyNotAName", "? [a, b]\n: 1\n", {"a key must be a plain name, got a list"}},
    {"KeyWithNewline", "\"a\\nb\": 1\n", {"a\\x0ab: unknown key"}},
    {"TwoDocuments",
     "sim: {seed: 1}\n---\nsim: {seed: 2}\n",
     {"bad.yaml:2:1: ", "a configuration is one YAML document; a second one starts here"}},
    // yaml-cpp alone would accept these as an empty document (and YAML::LoadAll never returns).
    {"StrayComma",
     ",\nsim: {duration_s: abc}\n",
     {"bad.yaml:1:1: malformed YAML: unexpected \",\""}},
    {"IndentedStrayComma", "  ,\n", {"bad.yaml:1:3: malformed YAML: unexpected \",\""}},
    {"DuplicateKey",
     "sim:\n  seed: 1\n  seed: 2\n",
     {"bad.yaml:3:3: ", "sim.seed: duplicate key (first at line 2)"}},
    {"CommandNotAList", "command: {t_s: 0}\n", {"command: expected a list, got a mapping"}},
    {"CommandItemNotAMapping",
     "command:\n  - 0.5\n",
     {"bad.yaml:2:5: ", "command[0]: expected a mapping with the keys t_s, vx_mps"}},
    {"CommandWithoutTime",
     "command:\n  - {t_s: 0}\n  - {vx_mps: 0.1}\n",
     {"bad.yaml:3:5: ", "command[1]: missing the key t_s"}},
    {"CommandOutOfRange",
     "command:\n  - {t_s: 0, vx_mps: 2.5}\n",
     {"command[0].vx_mps: 2.5 is out of range [-2, 2]"}},
    {"UnsortedCommand",
     "command:\n  - {t_s: 0}\n  - {t_s: 20, vx_mps: 0.1}\n  - {t_s: 10, vx_mps: 0.2}\n",
     {"bad.yaml:4:6: ", "command[2].t_s: the list must be sorted by t_s", "10 comes after 20"}},
    {"RepeatedCommandTime",
     "command:\n  - {t_s: 5}\n  - {t_s: 5, vx_mps: 0.1}\n",
     {"command[1].t_s: ", "strictly increasing", "5 comes after 5"}},
    {"YawRateOutOfRange",
     "command: [{t_s: 0, yaw_rate_radps: 2}]\n",
     {"command[0].yaw_rate_radps: 2 is out of range [-1, 1]"}},
    {"ForceWrongLength",
     "disturbances:\n  - {t_s: 1, force_N: [0, 50]}\n",
     {"disturbances[0].force_N: expected a list of 3 numbers, got a list of 2"}},
    {"ForceOutOfRange",
     "disturbances:\n  - {t_s: 1, force_N: [0, 5000, 0]}\n",
     {"bad.yaml:2:27: ", "disturbances[0].force_N[1]: 5000 is out of range [-2000, 2000]"}},
    {"ForceNotANumber",
     "disturbances: [{t_s: 1, force_N: [0, x, 0]}]\n",
     {"disturbances[0].force_N[1]: expected a number, got \"x\""}},
    {"DisturbanceWithoutForce",
     "disturbances: [{t_s: 1}]\n",
     {"disturbances[0]: missing the key force_N"}},
    {"DisturbanceTooLong",
     "disturbances: [{t_s: 1, force_N: [1, 0, 0], duration_s: 6}]\n",
     {"disturbances[0].duration_s: 6 is out of range (0, 5]"}},
    {"StringForString", "sim: {model: [a]}\n", {"sim.model: expected a string, got a list"}},
};

INSTANTIATE_TEST_SUITE_P(WalkConfig, BadInputTest, testing::ValuesIn(kBadInputs),
                         [](const testing::TestParamInfo<BadInput>& info) {
                           return std::string(info.param.name);
                         });

class TempFile {
 public:
  TempFile(const std::string& name, const std::string& text)
      : path_(testing::TempDir() + "/" + name) {
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

TEST(LoadWalkConfig, ReadsAFile) {
  const TempFile file("good.yaml", "gait: {step_time_s: 0.4}\n");
  EXPECT_EQ(LoadWalkConfig(file.path()).gait.step_time_s, 0.4);
}

TEST(LoadWalkConfig, ErrorsStartWithThePath) {
  const TempFile file("typo.yaml", "gait:\n  step_tme_s: 0.3\n");
  const std::string message = ErrorOf([&] { LoadWalkConfig(file.path()); });
  EXPECT_TRUE(StartsWith(message, file.path() + ":2:3: gait.step_tme_s: unknown key")) << message;
}

TEST(LoadWalkConfig, MissingFile) {
  const std::string path = testing::TempDir() + "/does-not-exist.yaml";
  const std::string message = ErrorOf([&] { LoadWalkConfig(path); });
  EXPECT_EQ(message, path + ": cannot open the configuration file: No such file or directory");
}

TEST(LoadWalkConfig, Directory) {
  const std::string message = ErrorOf([&] { LoadWalkConfig(DataPath("configs")); });
  EXPECT_EQ(message, DataPath("configs") + ": is a directory, not a configuration file");
}

// ---- Configurations built or edited in code ----

TEST(ValidateWalkConfig, RejectsWhatTheParserRejects) {
  WalkConfig c;
  c.gait.step_time_s = 0.9;
  EXPECT_EQ(ErrorOf([&] { ValidateWalkConfig(c, "--step-time"); }),
            "--step-time: gait.step_time_s: 0.9 is out of range [0.2, 0.6]");

  c = WalkConfig{};
  c.command = {{0.0, 0.0, 0.0, 0.0}, {10.0, 0.1, 0.0, 0.0}, {5.0, 0.2, 0.0, 0.0}};
  EXPECT_EQ(ErrorOf([&] { ValidateWalkConfig(c, "code"); }),
            "code: command[2].t_s: the list must be sorted by t_s (strictly increasing), but 5 "
            "comes after 10");

  c = WalkConfig{};
  c.command[0].yaw_rate_radps = 1.5;
  EXPECT_EQ(ErrorOf([&] { ValidateWalkConfig(c, "code"); }),
            "code: command[0].yaw_rate_radps: 1.5 is out of range [-1, 1]");

  c = WalkConfig{};
  c.disturbances = {{1.0, {0.0, 0.0, 2500.0}, 0.1}};
  EXPECT_EQ(ErrorOf([&] { ValidateWalkConfig(c, "code"); }),
            "code: disturbances[0].force_N[2]: 2500 is out of range [-2000, 2000]");

  c = WalkConfig{};
  c.regulator.hidden_units = 0;
  EXPECT_EQ(ErrorOf([&] { ValidateWalkConfig(c, "code"); }),
            "code: regulator.hidden_units: 0 is out of range: integer in [1, 64]");

  c = WalkConfig{};
  c.footstep.velocity_source = static_cast<control::VelocitySource>(7);
  EXPECT_NE(ErrorOf([&] {
              ValidateWalkConfig(c, "code");
            }).find("code: footstep.velocity_source: invalid value 7"),
            std::string::npos);
}

TEST(ApplyOverride, SetsOneKey) {
  WalkConfig c;
  ApplyOverride(c, "gait.step_time_s=0.35", "--set");
  ApplyOverride(c, "pd.hip_roll.kp=450", "--set");
  ApplyOverride(c, "pd.arm={kp: 50, kd: 5}", "--set");
  ApplyOverride(c, "command=[{t_s: 0, vx_mps: 0.3}]", "--set");
  ApplyOverride(c, "sim.model=models/other.xml", "--set");
  WalkConfig expected;
  expected.gait.step_time_s = 0.35;
  expected.pd.hip_roll.kp_Nm_per_rad = 450.0;
  expected.pd.arm = {50.0, 5.0};
  expected.command = {{0.0, 0.3, 0.0, 0.0}};
  expected.sim.model = "models/other.xml";
  EXPECT_EQ(c, expected);
}

TEST(ApplyOverride, TheStepTimeMustLieInTheTimingWindowWhenTimingIsUsed) {
  WalkConfig c;
  ApplyOverride(c, "gait.timing.adapt=false", "--set");
  ApplyOverride(c, "gait.timing.shortening_s_per_mps=0", "--set");
  ApplyOverride(c, "gait.timing.backward_shortening_s_per_mps=0", "--set");
  ApplyOverride(c, "gait.step_time_s=0.5", "--set");  // timing off: any step time
  ApplyOverride(c, "gait.step_time_s=0.3", "--set");
  ApplyOverride(c, "gait.timing.adapt=true", "--set");
  const WalkConfig before = c;
  EXPECT_EQ(ErrorOf([&] { ApplyOverride(c, "gait.step_time_s=0.5", "--set"); }),
            "--set: gait.step_time_s: must lie in [timing.min_step_time_s, timing.max_step_time_s] "
            "when timing.adapt or timing.shortening_s_per_mps or backward_shortening_s_per_mps "
            "is set (got 0.5)");
  EXPECT_EQ(c, before);
  EXPECT_EQ(ErrorOf([&] { ApplyOverride(c, "gait.timing.max_step_time_s=0.2", "--set"); }),
            "--set: gait.timing.max_step_time_s: must be larger than min_step_time_s (got 0.2)");
}

TEST(ApplyOverride, RejectsBadAssignmentsAndLeavesTheConfigUnchanged) {
  WalkConfig c;
  c.gait.stand_s = 2.0;
  const WalkConfig before = c;
  const auto error = [&](const std::string& assignment) {
    return ErrorOf([&] { ApplyOverride(c, assignment, "--set"); });
  };
  EXPECT_EQ(
      error("gait.step_tme_s=0.3"),
      "--set: gait.step_tme_s: unknown key (did you mean step_time_s?); the keys of gait "
      "are: step_time_s, step_width_m, com_height_m, min_narrow_step_width_m, swing_clearance_m, "
      "landing_depth_m, landing_depth_m_per_mps, "
      "touchdown_min_phase, late_touchdown_phase, planned_touchdown_phase, "
      "swing_target_freeze_phase, "
      "swing_horizontal_finish_phase, stand_s, "
      "step_in_place_s, turn_lookahead_steps, arm_swing_rad_per_m, timing");
  EXPECT_EQ(error("sim.duration_s=abc"), "--set: sim.duration_s: expected a number, got \"abc\"");
  EXPECT_EQ(error("sim.duration_s=0"), "--set: sim.duration_s: 0 is out of range (0, 3600]");
  EXPECT_EQ(error("gait"), "--set: expected key.path=value, got \"gait\"");
  EXPECT_EQ(error("gait..stand_s=1"),
            "--set: expected key.path=value, got an empty key in gait..stand_s");
  EXPECT_NE(error("sim.duration_s=[1").find("--set: sim.duration_s: malformed YAML value"),
            std::string::npos);
  EXPECT_EQ(error("gait.stand_s.x=1"), "--set: gait.stand_s: expected a number, got a mapping");
  EXPECT_EQ(error("command=[{t_s: 0, yaw_rate_radps: 1.1}]"),
            "--set: command[0].yaw_rate_radps: 1.1 is out of range [-1, 1]");
  EXPECT_EQ(c, before);
}

// ---- The schedule ----

TEST(CommandAt, IsPiecewiseConstant) {
  const std::vector<CommandSegment> schedule = {{2.0, 0.1, 0.0, 0.0}, {5.0, 0.2, -0.1, 0.0}};
  EXPECT_EQ(CommandAt(schedule, 0.0), CommandSegment{});  // before the first segment: zero
  EXPECT_EQ(CommandAt(schedule, 1.999), CommandSegment{});
  EXPECT_EQ(CommandAt(schedule, 2.0), schedule[0]);
  EXPECT_EQ(CommandAt(schedule, 4.999), schedule[0]);
  EXPECT_EQ(CommandAt(schedule, 5.0), schedule[1]);
  EXPECT_EQ(CommandAt(schedule, 1e9), schedule[1]);
  EXPECT_EQ(CommandAt({}, 3.0), CommandSegment{});
}

TEST(Names, AreTheYamlSpellings) {
  EXPECT_EQ(ToString(control::VelocitySource::kAngularMomentum), "angular_momentum");
  EXPECT_EQ(ToString(control::VelocitySource::kComVelocity), "com_velocity");
  EXPECT_EQ(ToString(control::ReferenceIntegration::kPreviousReference), "previous_reference");
  EXPECT_EQ(ToString(control::ReferenceIntegration::kMeasured), "measured");
}

}  // namespace
}  // namespace lipwalk::config
