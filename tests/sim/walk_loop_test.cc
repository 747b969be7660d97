// The closed loop over the robot interface: it talks to its backend through Read() / Write()
// only, calls its parts around the controller's step in order, and a walk's ticks allocate no
// heap memory once it runs (log included).

#include "sim/walk_loop.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "../common/heap_counter.h"
#include "../common/mujoco_heap_hook.h"
#include "common/error.h"
#include "config/walk_config.h"
#include "sim/mujoco_robot.h"
#include "sim/walk_session.h"
#include "sim_testing.h"

namespace lipwalk::sim {
namespace {

using test_support::HeapCounter;

// A backend that is not the simulator to the loop: it forwards to a MujocoRobot and records
// every call, as a hardware backend's driver would see them.
class RecordingBackend final : public WalkBackend {
 public:
  RecordingBackend(MujocoRobot* robot, std::vector<std::string>* calls)
      : robot_(robot), calls_(calls) {}
  const control::Measurement& Read() override {
    calls_->push_back("read");
    return robot_->Read();
  }
  void Write(const control::TorqueCommand& command) override {
    calls_->push_back("write");
    written_ = command.torque_Nm;
    robot_->Write(command);
  }
  BaseState base_state() const override { return robot_->base_state(); }
  control::JointVector written_ = control::JointVector::Zero();

 private:
  MujocoRobot* robot_;
  std::vector<std::string>* calls_;
};

class RecordingPart final : public LoopPart {
 public:
  RecordingPart(std::string name, std::vector<std::string>* calls, double vx_mps)
      : name_(std::move(name)), calls_(calls), vx_mps_(vx_mps) {}
  void BeforeStep(TickContext& tick) override {
    calls_->push_back(name_ + ".before");
    if (vx_mps_ != 0.0) tick.command.vx_mps = vx_mps_;
  }
  void AfterTick(const TickContext& tick) override {
    calls_->push_back(name_ + ".after");
    last_torque_ = tick.torque->torque_Nm;
    last_requested_vx_mps_ = tick.controller->telemetry().command_requested.vx_mps;
  }
  control::JointVector last_torque_ = control::JointVector::Zero();
  double last_requested_vx_mps_ = 0.0;

 private:
  std::string name_;
  std::vector<std::string>* calls_;
  double vx_mps_;
};

TEST(WalkLoopTest, ReadsStepsWritesAndCallsItsPartsInOrder) {
  const robot::RobotModel model = robot::RobotModel::Load(robot::RobotModel::DefaultScenePath());
  control::WalkingSettings settings;
  settings.estimator = estimation::EstimatorKind::kOnboard;  // no truth source here
  MujocoRobot robot(model, settings.control_period_s);
  std::vector<std::string> calls;
  RecordingBackend backend(&robot, &calls);
  std::mt19937_64 rng(7);
  control::WalkingController controller(model, settings, rng);
  WalkLoop loop(backend, controller, settings.control_period_s);
  RecordingPart first("a", &calls, 0.0);
  RecordingPart second("b", &calls, 0.25);  // its command reaches the controller
  loop.Add(&first);
  loop.Add(&second);
  for (int tick = 0; tick < 3; ++tick) {
    calls.clear();
    loop.Tick();
    EXPECT_EQ(calls, (std::vector<std::string>{"read", "a.before", "b.before", "write", "a.after",
                                               "b.after"}));
    EXPECT_EQ(second.last_torque_, backend.written_);
    EXPECT_EQ(second.last_requested_vx_mps_, 0.25);
  }
  EXPECT_EQ(loop.ticks(), 3);
  // The loop's time is the measurement's, and the backend's period is the settings'.
  EXPECT_NEAR(loop.last_tick().t_s, 2 * settings.control_period_s, 1e-12);
  EXPECT_NEAR(loop.last_tick().base.time_s, 3 * settings.control_period_s, 1e-12);
}

TEST(WalkLoopTest, TheBackendsPeriodIsTheControllers) {
  const robot::RobotModel model = robot::RobotModel::Load(robot::RobotModel::DefaultScenePath());
  const double timestep_s = model.mj().opt.timestep;
  for (int substeps : {1, 2, 4}) {
    MujocoRobot robot(model, substeps * timestep_s);
    EXPECT_EQ(robot.substeps(), substeps);
    robot.Read();
    robot.Write(control::TorqueCommand{});
    EXPECT_NEAR(robot.time_s(), substeps * timestep_s, 1e-12);
    EXPECT_GT(robot.physics_seconds(), 0.0);
  }
  EXPECT_THROW(MujocoRobot(model, 1.5 * timestep_s), InputError);
}

// Runs `scenario` 1.5 s (stepping by then), then to its end counting heap allocations: none.
void ExpectTicksAllocateNothing(const WalkConfig& scenario) {
  const std::filesystem::path dir = testing::TempDir("session_heap");
  RunOptions options;
  options.out_dir = dir.string();
  WalkSession session(scenario, scenario, options);        // the controller on the same settings
  for (int tick = 0; tick < 1500; ++tick) session.Tick();  // stepping by then
  HeapCounter::Start();
  while (!session.done()) session.Tick();
  const long allocations = HeapCounter::Stop();
  EXPECT_EQ(allocations, 0);
  const WalkSummary summary = session.Finish();
  EXPECT_FALSE(summary.fell);
  // The controller's and the physics' wall times are disjoint parts of the loop's.
  EXPECT_GT(summary.physics_share, 0.0);
  EXPECT_GT(summary.controller_share, 0.0);
  EXPECT_LE(summary.controller_share + summary.physics_share, 1.0);
  std::filesystem::remove_all(dir);
}

TEST(WalkSessionTest, TicksAllocateNothingOnceWalking) {
  if (!HeapCounter::Available()) GTEST_SKIP() << "malloc is not counted under a sanitizer";
  WalkConfig scenario;
  scenario.sim.duration_s = 6.0;
  scenario.command = {CommandSegment{0.0, 0.0, 0.0, 0.0}, CommandSegment{3.0, 0.2, 0.0, 0.0}};
  scenario.disturbances = {Disturbance{4.0, {50.0, 0.0, 0.0}, 0.1}};
  ExpectTicksAllocateNothing(scenario);
}

// Digit v3's closed chains, its Kd in the drives and a delay line of whole commands.
TEST(WalkSessionTest, TicksAllocateNothingOnDigitV3WithTheDrivesDampingAndLatency) {
  if (!HeapCounter::Available()) GTEST_SKIP() << "malloc is not counted under a sanitizer";
  WalkConfig scenario = config::RobotDefaults(robot::RobotKind::kDigitV3);
  ASSERT_TRUE(scenario.pd.damping_in_drive);
  scenario.world.actuation_delay_ticks = 2;
  scenario.sim.duration_s = 3.0;
  scenario.command = {CommandSegment{0.0, 0.0, 0.0, 0.0}, CommandSegment{1.5, 0.2, 0.0, 0.0}};
  ExpectTicksAllocateNothing(scenario);
}

}  // namespace
}  // namespace lipwalk::sim
