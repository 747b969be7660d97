// Robustness and fail-safe properties, short (a few simulated seconds each): pushes, the world /
// controller model split, seeded noise, NaN injection, actuation latency, the command envelope,
// terrain and the parallel runner. The full sweeps are `lipwalk experiment robustness`.

#include "sim/robustness.h"
#include "sim_testing.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

#include "common/data_dir.h"
#include "common/error.h"
#include "sim/mujoco_robot.h"
#include "sim/walk_judge.h"
#include "sim/walk_runner.h"
#include "sim/world.h"

namespace lipwalk::sim {
namespace {

using testing::ReadFile;
using testing::TempDir;

// As the push experiment walks: the command from the start (the controller stands 1 s, steps in
// place 2 s, then ramps to it at 0.5 m/s^2).
WalkConfig Walk(double vx_mps, double duration_s) {
  WalkConfig scenario;
  scenario.sim.duration_s = duration_s;
  scenario.command = {CommandSegment{0.0, vx_mps, 0.0, 0.0}};
  return scenario;
}

TEST(RobustnessTest, SmallSagittalPushIsSurvived) {
  PushSweep sweep;
  const PushTrial trial{"+x", 5.0, 0, 6.13};
  const WalkSummary summary = RunWalk(PushScenario(Walk(0.3, 0.0), sweep, trial), {}, {});
  EXPECT_FALSE(summary.fell) << "fell at " << summary.fall_time_s;
  EXPECT_NEAR(summary.duration_s, 6.13 + 0.1 + 4.0, 2e-3);
}

TEST(RobustnessTest, HugeLateralPushFallsAndIsDetected) {
  PushSweep sweep;
  sweep.survive_s = 3.0;
  const PushTrial trial{"+y", 80.0, 0, 6.0};
  const WalkSummary summary = RunWalk(PushScenario(Walk(0.3, 0.0), sweep, trial), {}, {});
  ASSERT_TRUE(summary.fell);
  EXPECT_GT(summary.fall_time_s, 6.0);
  // Damping mode, then the run stops 0.5 s after the fall.
  EXPECT_EQ(summary.counters.mode, control::GaitMode::kDamping);
  EXPECT_NEAR(summary.duration_s, summary.fall_time_s + 0.5, 2e-3);
  EXPECT_NE(SummaryJson(summary).find("\"fall_time_s\": "), std::string::npos);
}

TEST(RobustnessTest, PayloadChangesTheWorldOnly) {
  const std::string path = robot::RobotModel::DefaultScenePath();
  robot::RobotModel world = robot::RobotModel::Load(path);
  const robot::RobotModel controller = robot::RobotModel::Load(path);
  WalkConfig scenario;
  scenario.world.payload.mass_kg = 10.0;
  scenario.world.payload.com_offset_m = {0.03, 0.0, 0.0};
  scenario.world.friction = 0.5;
  ApplyWorld(scenario, &world);
  const int torso = world.torso_body();
  EXPECT_NEAR(world.mj().body_mass[torso], controller.mj().body_mass[torso] + 10.0, 1e-12);
  EXPECT_NEAR(world.mj().body_ipos[3 * torso], controller.mj().body_ipos[3 * torso] + 0.03, 1e-12);
  // The derived constants follow: the whole robot is 10 kg heavier in the world.
  EXPECT_NEAR(world.mj().body_subtreemass[torso], controller.mj().body_subtreemass[torso] + 10.0,
              1e-9);
  EXPECT_EQ(world.mj().geom_friction[3 * world.floor_geom()], 0.5);
  EXPECT_EQ(controller.mj().geom_friction[3 * controller.floor_geom()], 1.0);
}

TEST(RobustnessTest, SensorNoiseIsSeeded) {
  WalkConfig scenario = Walk(0.1, 2.5);
  scenario.world.sensors.encoder_noise_rad = 1e-3;
  scenario.world.sensors.joint_velocity_noise_radps = 1e-2;
  scenario.world.sensors.imu_tilt_noise_rad = 5e-3;
  scenario.world.sensors.gyro_noise_radps = 1e-2;
  const std::filesystem::path a = TempDir("noise_a"), b = TempDir("noise_b"),
                              c = TempDir("noise_c");
  RunOptions options;
  options.out_dir = a.string();
  RunWalk(scenario, {}, options);
  options.out_dir = b.string();
  RunWalk(scenario, {}, options);
  scenario.sim.seed = 2;
  options.out_dir = c.string();
  RunWalk(scenario, {}, options);
  const std::string log_a = ReadFile(a / "log.csv");
  ASSERT_GT(log_a.size(), 1000u);
  EXPECT_EQ(log_a, ReadFile(b / "log.csv"));  // same seed, same log
  EXPECT_NE(log_a, ReadFile(c / "log.csv"));  // another seed, other noise
  for (const auto& dir : {a, b, c}) std::filesystem::remove_all(dir);
}

TEST(RobustnessTest, ShortInvalidMeasurementBurstIsHeldAndCounted) {
  WalkConfig scenario = Walk(0.1, 5.0);
  scenario.world.measurement_fault =
      MeasurementFault{4.0, control::kMaxConsecutiveInvalidMeasurements - 1};
  const WalkSummary summary = RunWalk(scenario, {}, {});
  EXPECT_EQ(summary.counters.invalid_measurements, control::kMaxConsecutiveInvalidMeasurements - 1);
  EXPECT_FALSE(summary.fault_stop);
  EXPECT_FALSE(summary.fell);
  EXPECT_NEAR(summary.duration_s, 5.0, 2e-3);
}

TEST(RobustnessTest, PersistentInvalidMeasurementsEndInDampingWithoutCrash) {
  WalkConfig scenario = Walk(0.1, 6.0);
  scenario.world.measurement_fault = MeasurementFault{4.0, 200};
  const WalkSummary summary = RunWalk(scenario, {}, {});
  EXPECT_TRUE(summary.fault_stop);
  EXPECT_TRUE(summary.counters.invalid_measurement_fault);
  EXPECT_EQ(summary.counters.mode, control::GaitMode::kDamping);
  // N invalid ticks in a row, then damping; the run stops 0.5 s later (every tick counted).
  EXPECT_NEAR(summary.fault_time_s, 4.0 + 1e-3 * control::kMaxConsecutiveInvalidMeasurements,
              2.5e-3);
  EXPECT_NEAR(summary.duration_s, summary.fault_time_s + 0.5, 2e-3);
  EXPECT_GE(summary.counters.invalid_measurements, 200);
  EXPECT_NE(SummaryJson(summary).find("\"fault_stop\": true"), std::string::npos);
}

TEST(RobustnessTest, ActuationLatencyDelaysTorquesByExactlyNTicks) {
  const robot::RobotModel model = robot::RobotModel::Load(robot::RobotModel::DefaultScenePath());
  for (int delay : {0, 2, 3}) {
    MujocoRobot robot(model, control::WalkingSettings{}.control_period_s);
    robot.SetActuationDelay(delay);
    for (int k = 0; k < 10; ++k) {
      control::TorqueCommand command;
      command.torque_Nm.setConstant(1.0 + k);
      robot.Read();  // one Read() then one Write() per period
      robot.Write(command);
      const double expected = k < delay ? 0.0 : 1.0 + (k - delay);
      for (int a = 0; a < control::kActuatorCount; ++a) {
        ASSERT_EQ(robot.data().mj().ctrl[a], expected) << "delay " << delay << " tick " << k;
      }
    }
  }
}

// The drives' damping acts on the rate of the physics step it drives, not on the one the command
// was computed from: with the latency the command arrives late, its damping still meets the
// current rate. One physics step a period, so that ctrl after Write() is that step's.
TEST(RobustnessTest, TheDrivesDampingActsOnTheCurrentRateBeyondTheLatency) {
  const robot::RobotModel model = robot::RobotModel::Load(robot::RobotModel::DefaultScenePath());
  const double timestep_s = model.mj().opt.timestep;
  for (int delay : {0, 2}) {
    MujocoRobot robot(model, timestep_s);
    robot.SetActuationDelay(delay);
    std::vector<control::TorqueCommand> sent;
    for (int k = 0; k < 40; ++k) {
      const control::Measurement& m = robot.Read();
      control::TorqueCommand command;
      command.damping_commanded = true;
      for (int a = 0; a < control::kActuatorCount; ++a) {
        command.torque_Nm(a) = 0.5 * (a % 3) + 0.01 * k;
        command.velocity_target_radps(a) = 0.1 * (a % 4) - 0.01 * k;
        command.damping_Nms_per_rad(a) = 2.0 + a + 0.1 * k;
      }
      sent.push_back(command);
      const control::JointVector rate_now = m.joint_velocity_radps;  // exact readings
      robot.Write(command);
      for (int a = 0; a < control::kActuatorCount; ++a) {
        const double expected =
            k < delay ? 0.0
                      : sent[k - delay].DriveTorqueNm(a, rate_now(a)) / model.actuated(a).gear;
        ASSERT_NEAR(robot.data().mj().ctrl[a], expected, 1e-12)
            << "delay " << delay << " tick " << k << " actuator " << a;
      }
    }
  }
}

// Two physics steps a period: the drives act again on the second step's own rates. Oracle: a copy
// of the simulator's state stepped by hand, the drive law set before each step.
TEST(RobustnessTest, TheDrivesDampingActsAgainOnEveryPhysicsStepOfAPeriod) {
  const robot::RobotModel model = robot::RobotModel::Load(robot::RobotModel::DefaultScenePath());
  const mjModel& m = model.mj();
  MujocoRobot robot(model, 2 * m.opt.timestep);
  ASSERT_EQ(robot.substeps(), 2);
  control::TorqueCommand command;
  command.damping_commanded = true;
  command.damping_Nms_per_rad.setConstant(50.0);  // strong enough to change the rates in a step
  command.velocity_target_radps.setConstant(0.5);
  mjData* by_hand = mj_makeData(&m);
  auto apply_law = [&](mjData* d) {
    for (int a = 0; a < model.nu(); ++a) {
      const double qdot = d->qvel[model.actuated(a).dof_address];
      d->ctrl[a] = command.DriveTorqueNm(a, qdot) / model.actuated(a).gear;
    }
  };
  for (int k = 0; k < 20; ++k) {
    robot.Read();  // mj_step1 of the period's first step
    mj_copyData(by_hand, &m, &robot.data().mj());
    robot.Write(command);
    apply_law(by_hand);
    mj_step2(&m, by_hand);
    apply_law(by_hand);  // the second step's own rates
    mj_step(&m, by_hand);
    for (int i = 0; i < m.nv; ++i) ASSERT_EQ(robot.data().mj().qvel[i], by_hand->qvel[i]) << k;
  }
  // Holding the first step's ctrl through the second step (one law a period) differs.
  mj_copyData(by_hand, &m, &robot.data().mj());
  mjData* held = mj_makeData(&m);
  mj_copyData(held, &m, by_hand);
  mj_step1(&m, by_hand);
  mj_step1(&m, held);
  apply_law(by_hand);
  apply_law(held);
  mj_step2(&m, by_hand);
  mj_step2(&m, held);
  apply_law(by_hand);
  mj_step(&m, by_hand);
  mj_step(&m, held);
  double difference = 0.0;
  for (int i = 0; i < m.nv; ++i) difference += std::abs(by_hand->qvel[i] - held->qvel[i]);
  EXPECT_GT(difference, 0.0);
  mj_deleteData(held);
  mj_deleteData(by_hand);
}

TEST(RobustnessTest, CommandOutsideTheEnvelopeIsClampedAndCounted) {
  const control::CommandEnvelope envelope;
  WalkConfig scenario = Walk(envelope.max_forward_mps + 0.5, 4.5);
  scenario.command.front().vy_mps = -(envelope.max_lateral_mps + 0.3);
  const WalkSummary summary = RunWalk(scenario, {}, {});
  EXPECT_FALSE(summary.fell);
  EXPECT_EQ(summary.counters.command_clamps, 4500);  // every tick asked for too much
  EXPECT_LE(summary.counters.command_applied.vx_mps, envelope.max_forward_mps + 1e-12);
  EXPECT_GE(summary.counters.command_applied.vy_mps, -envelope.max_lateral_mps - 1e-12);
  const std::string json = SummaryJson(summary);
  EXPECT_NE(json.find("\"command_clamps\": 4500"), std::string::npos);
  EXPECT_NE(json.find("\"tick_overruns\""), std::string::npos);
}

// The world height of the terrain scene's height field at its sample nearest (x, y).
double FieldHeightAt(const robot::RobotModel& model, double x, double y) {
  const mjModel& m = model.mj();
  const int geom = mj_name2id(&m, mjOBJ_GEOM, "terrain");
  const int f = m.geom_dataid[geom];
  const int cols = m.hfield_ncol[f], rows = m.hfield_nrow[f];
  const double* size = m.hfield_size + 4 * f;
  const int c = static_cast<int>(
      std::lround((x - m.geom_pos[3 * geom] + size[0]) / (2 * size[0]) * (cols - 1)));
  const int r = static_cast<int>(
      std::lround((y - m.geom_pos[3 * geom + 1] + size[1]) / (2 * size[1]) * (rows - 1)));
  return m.geom_pos[3 * geom + 2] + size[2] * m.hfield_data[m.hfield_adr[f] + r * cols + c];
}

robot::RobotModel TerrainWorld(const WalkConfig& config) {
  robot::RobotModel world =
      robot::RobotModel::Load((DataDir() / "models" / "scene_terrain.xml").string());
  ApplyWorld(config, &world);
  return world;
}

// Where a ray cast straight down at (x, y) first meets the world (MuJoCo's own geometry: the
// oracle of the placed boxes), and whether what it meets collides.
struct RayHit {
  double z = 0.0;
  bool collides = false;
};
RayHit GroundUnder(const robot::RobotModel& world, double x, double y) {
  robot::RobotData data(world);
  mj_kinematics(&world.mj(), &data.mj());
  const mjtNum from[3] = {x, y, 10.0};
  const mjtNum down[3] = {0.0, 0.0, -1.0};
  int geom = -1;
  // The robot's bodies are excluded by looking away from it (|x| or |y| beyond its feet).
  const double distance = mj_ray(&world.mj(), &data.mj(), from, down, nullptr, 1, -1, &geom);
  RayHit hit;
  hit.z = 10.0 - distance;
  hit.collides = geom >= 0 && world.mj().geom_contype[geom] != 0;
  return hit;
}

// Level ground, slopes, cross slopes and steps are the scene's boxes, placed so that their top
// faces are the terrain's shape (ShapeGroundHeight_m, which the fall criterion uses too), and
// the height field no longer collides.
TEST(RobustnessTest, TerrainShapesAreThePlacedBoxesTopFaces) {
  std::vector<Terrain> terrains;
  Terrain terrain;
  terrain.start_x_m = 1.5;
  terrain.kind = TerrainKind::kFlat;
  terrains.push_back(terrain);
  for (double slope_deg : {10.0, -20.0}) {
    terrain.kind = TerrainKind::kSlope;
    terrain.slope_deg = slope_deg;
    terrains.push_back(terrain);
  }
  terrain.kind = TerrainKind::kCrossSlope;
  terrain.slope_deg = 10.0;
  terrains.push_back(terrain);
  for (double step_m : {0.05, -0.05}) {
    terrain.kind = TerrainKind::kStep;
    terrain.height_m = step_m;
    terrains.push_back(terrain);
  }
  for (const Terrain& t : terrains) {
    WalkConfig config;
    config.world.terrain = t;
    const robot::RobotModel world = TerrainWorld(config);
    const int field = mj_name2id(&world.mj(), mjOBJ_GEOM, "terrain");
    EXPECT_EQ(world.mj().geom_contype[field], 0) << ToString(t.kind);
    for (double x : {0.6, 1.4, 1.6, 3.0, 6.0, 9.5}) {
      for (double y : {-1.5, -0.6, 0.6, 1.5}) {
        const RayHit hit = GroundUnder(world, x, y);
        EXPECT_NEAR(hit.z, ShapeGroundHeight_m(t, x, y), 1e-9)
            << ToString(t.kind) << " " << t.slope_deg << " deg, " << t.height_m << " m at (" << x
            << ", " << y << ")";
        EXPECT_TRUE(hit.collides) << ToString(t.kind) << " at (" << x << ", " << y << ")";
      }
    }
  }
}

// The fall criterion measures the torso from the ground under it: walking down a slope is not a
// fall, lying on it is.
TEST(RobustnessTest, TheTorsoHeightOfAFallIsAboveTheGroundUnderIt) {
  Terrain downhill;
  downhill.kind = TerrainKind::kSlope;
  downhill.slope_deg = -10.0;
  downhill.start_x_m = 1.0;
  BaseState base;
  base.orientation_W = Eigen::Quaterniond::Identity();
  base.position_W = Eigen::Vector3d(6.0, 0.0, 0.95 - 5.0 * std::tan(10.0 * M_PI / 180.0));
  EXPECT_FALSE(TorsoFallen(base, downhill)) << "0.95 m above the slope";
  EXPECT_TRUE(TorsoFallen(base)) << "0.07 m above a level floor";
  base.position_W.z() -= 0.5;
  EXPECT_TRUE(TorsoFallen(base, downhill)) << "0.45 m above the slope";
}

TEST(RobustnessTest, BumpsAreSeededBySimSeed) {
  WalkConfig config;
  config.world.terrain.kind = TerrainKind::kBumps;
  config.world.terrain.height_m = 0.01;
  config.world.terrain.cell_m = 0.2;
  const robot::RobotModel a = TerrainWorld(config);
  const robot::RobotModel again = TerrainWorld(config);
  config.sim.seed = 5;
  const robot::RobotModel other = TerrainWorld(config);
  bool differ = false;
  double max_height = 0.0;
  for (double x = 1.05; x < 5.0; x += 0.2) {
    const double h = FieldHeightAt(a, x, 0.05);
    EXPECT_EQ(h, FieldHeightAt(again, x, 0.05));
    // One height per cell: the sample 5 cm further along x, in the same cell, has the same one.
    EXPECT_EQ(h, FieldHeightAt(a, x + 0.05, 0.05));
    EXPECT_GE(h, -1e-6);
    EXPECT_LE(h, 0.01 + 1e-6);
    max_height = std::max(max_height, h);
    differ = differ || std::abs(h - FieldHeightAt(other, x, 0.05)) > 1e-4;
  }
  EXPECT_GT(max_height, 0.005);
  EXPECT_TRUE(differ);
  EXPECT_NEAR(FieldHeightAt(a, 0.9, 0.05), 0.0, 1e-6);  // before start_x_m
}

// A configuration file with a world section runs as it is: the simulation reads the world from
// the configuration (here a terrain scene, a step down, a payload, noise and latency at once).
TEST(RobustnessTest, AConfigWithAWorldSectionWalks) {
  const std::string yaml = "sim: {duration_s: 3.0, model: '" +
                           (DataDir() / "models" / "scene_terrain.xml").string() +
                           "'}\n"
                           "command: [{t_s: 0, vx_mps: 0.1}]\n"
                           "world:\n"
                           "  friction: 0.8\n"
                           "  terrain: {kind: step, height_m: -0.01, start_x_m: 0.5}\n"
                           "  payload: {mass_kg: 2.0, com_offset_m: [0.01, 0, 0]}\n"
                           "  sensors: {encoder_noise_rad: 1e-4, joint_velocity_noise_radps: 1e-3, "
                           "imu_tilt_noise_rad: 1e-4, gyro_noise_radps: 1e-3, latency_ticks: 2}\n"
                           "  actuation_delay_ticks: 1\n";
  const WalkConfig config = config::ParseWalkConfig(yaml, "world.yaml");
  EXPECT_EQ(config.world.terrain.kind, TerrainKind::kStep);
  EXPECT_EQ(config.world.payload.com_offset_m[0], 0.01);
  const WalkSummary summary = RunWalk(config, config, {});
  EXPECT_FALSE(summary.fell);
  EXPECT_NEAR(summary.duration_s, 3.0, 2e-3);
  // The world applied: the world model differs from the controller's.
  const WalkModels models = LoadWalkModels(config);
  const int torso = models.world.torso_body();
  EXPECT_NEAR(models.world.mj().body_mass[torso] - models.controller.mj().body_mass[torso], 2.0,
              1e-9);
  EXPECT_EQ(models.world.mj().geom_friction[3 * models.world.floor_geom()], 0.8);
}

// Early contact on the onboard estimate (the default): the leg-load contact blips during the
// swing, so a contact ends a step early only once it has lasted early_contact_confirm_s. On
// level ground no step may end early then; counting every blip, steps end early and it falls.
TEST(RobustnessTest, AnEarlyContactMustLastToEndAStep) {
  WalkConfig config = Walk(0.3, 6.0);
  config.sim.model = (DataDir() / "models" / "scene_terrain.xml").string();
  config.ground.adapt = true;
  config.ground.early_contact_height_m = 0.035;
  ASSERT_EQ(config.estimator, estimation::EstimatorKind::kOnboard);
  ASSERT_GT(config.ground.early_contact_confirm_s, 0.0);
  const WalkSummary confirmed = RunWalk(config, config, {});
  EXPECT_FALSE(confirmed.fell) << "fell at " << confirmed.fall_time_s;
  EXPECT_EQ(confirmed.counters.early_touchdowns, 0);
  config.ground.early_contact_confirm_s = 0.0;
  const WalkSummary blips = RunWalk(config, config, {});
  EXPECT_GT(blips.counters.early_touchdowns, 0);
}

// The plain scene has neither the height field nor the boxes: a terrain there is an input error.
TEST(RobustnessTest, ATerrainOnThePlainSceneIsAnInputError) {
  for (TerrainKind kind : {TerrainKind::kSlope, TerrainKind::kStep, TerrainKind::kBumps}) {
    WalkConfig scenario;
    scenario.world.terrain.kind = kind;
    robot::RobotModel flat = robot::RobotModel::Load(robot::RobotModel::DefaultScenePath());
    EXPECT_THROW(ApplyWorld(scenario, &flat), InputError) << ToString(kind);
  }
}

TEST(RobustnessTest, PushTrialsAreSeededAndRunsDoNotDependOnThreads) {
  PushSweep sweep;
  sweep.directions = {"+x", "+y"};
  sweep.impulses_Ns = {10.0};
  sweep.trials = 1;
  sweep.settle_s = 2.0;  // a short run: pushed while stepping in place
  sweep.survive_s = 1.0;
  std::mt19937_64 rng_a(3), rng_b(3), rng_c(4);
  const std::vector<PushTrial> trials = MakePushTrials(sweep, rng_a);
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[1].push_time_s, MakePushTrials(sweep, rng_b)[1].push_time_s);
  EXPECT_NE(trials[1].push_time_s, MakePushTrials(sweep, rng_c)[1].push_time_s);
  std::vector<WalkJob> jobs;
  for (const PushTrial& trial : trials) {
    jobs.push_back(WalkJob{PushScenario(Walk(0.3, 0.0), sweep, trial), {}});
  }
  const std::vector<WalkOutcome> one = RunWalks(jobs, 1);
  const std::vector<WalkOutcome> two = RunWalks(jobs, 2);
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(one[i].summary.end_xy_m, two[i].summary.end_xy_m);
    EXPECT_EQ(one[i].summary.steps, two[i].summary.steps);
    EXPECT_EQ(one[i].push_phase, two[i].push_phase);
    EXPECT_GE(one[i].push_phase, 0.0);
  }
}

}  // namespace
}  // namespace lipwalk::sim
