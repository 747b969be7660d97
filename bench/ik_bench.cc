// Timing of one full IK tick at walking-like configurations, and of the QP alone.
//
//   IkTick/...     Kinematics::Update + QpInverseKinematics::Solve (Jacobians, QP build and solve)
//                  cycling through 32 configurations: the stand pose with every hinge perturbed
//                  by N(0, 0.1 rad) (seeded), a measured velocity N(0, 0.1), single support
//                  (alternating stance), CoM 1 cm lower and the swing sole target 15 cm ahead
//                  and 5 cm up. The solver is warm started from the previous configuration's
//                  solve, as in the controller. Arg 1: double support instead.
//   QpCold/...     DenseQpSolver::Solve of the IK's last_problem() at each configuration, cold.
//   QpWarm/...     the same problems, each re-solved warm from its own previous solve (the
//                  active set unchanged: the controller's steady state, best case).
//   IkBuild/...    Kinematics::Update + building the QP alone (IkSolver::Build of the facade's
//                  sets, rebuilt here from the same pieces): the cost of the task and
//                  constraint stacking.
//   EveryTermTick  Kinematics::Update + IkSolver::Solve with one of every task and constraint
//                  type (ik/term_registry.h: the loop closure included), same configurations.
//
// Run: build-ik/bench/ik_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// (repetitions are also set per benchmark) and read the *_median rows.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ik/com_task.h"
#include "ik/damping_task.h"
#include "ik/frame_contact_constraint.h"
#include "ik/frame_orientation_task.h"
#include "ik/frame_position_task.h"
#include "ik/ik_solver.h"
#include "ik/joint_limit_constraint.h"
#include "ik/passive_joint_constraint.h"
#include "ik/posture_task.h"
#include "ik/qp_ik.h"
#include "ik/term_registry.h"
#include "qp/dense_qp.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace lipwalk::ik {
namespace {

using robot::Side;

constexpr int kConfigurations = 32;

const robot::RobotModel& Model() {
  static const robot::RobotModel model =
      robot::RobotModel::Load(robot::RobotModel::DefaultScenePath());
  return model;
}

struct Tick {
  Eigen::VectorXd qpos;
  Eigen::VectorXd qvel;
  IkTargets targets;
};

std::vector<Tick> WalkingLikeTicks(bool double_support) {
  const robot::RobotModel& model = Model();
  const Eigen::VectorXd stand = Eigen::Map<const Eigen::VectorXd>(
      model.mj().key_qpos + model.stand_key() * model.nq(), model.nq());
  robot::Kinematics kinematics(model);
  std::mt19937_64 rng(20240613);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Tick> ticks;
  for (int k = 0; k < kConfigurations; ++k) {
    Tick tick{stand, Eigen::VectorXd::Zero(model.nv()), IkTargets()};
    for (int a = 0; a < model.nu(); ++a) {
      const robot::JointIndex& joint = model.actuated(a);
      double& q = tick.qpos(joint.qpos_address);
      q = std::clamp(q + 0.1 * normal(rng), joint.position_min_rad, joint.position_max_rad);
      tick.qvel(joint.dof_address) = 0.1 * normal(rng);
    }
    kinematics.Update(stand, Eigen::VectorXd::Zero(model.nv()));
    const Side stance = k % 2 == 0 ? Side::kLeft : Side::kRight;
    IkTargets& targets = tick.targets;
    targets.double_support = double_support;
    targets.stance = stance;
    targets.com_position_W = kinematics.com_position_W() + Eigen::Vector3d(0.0, 0.0, -0.01);
    targets.torso_orientation_W = kinematics.site_pose(model.torso_site()).orientation_W();
    const robot::FramePose swing = kinematics.site_pose(model.sole_site(robot::Other(stance)));
    targets.swing_position_W = swing.position_W + Eigen::Vector3d(0.15, 0.0, 0.05);
    targets.swing_velocity_W = Eigen::Vector3d(0.5, 0.0, 0.0);
    targets.swing_orientation_W = swing.orientation_W();
    ticks.push_back(tick);
  }
  return ticks;
}

// Every benchmark here: single (0) and double (1) support, 5 repetitions, aggregates only.
void PerSupportMode(benchmark::internal::Benchmark* registration) {
  registration->Arg(0)
      ->Arg(1)
      ->ArgName("double_support")
      ->Unit(benchmark::kMicrosecond)
      ->Repetitions(5)
      ->ReportAggregatesOnly(true);
}

void IkTick(benchmark::State& state) {
  const robot::RobotModel& model = Model();
  const std::vector<Tick> ticks = WalkingLikeTicks(state.range(0) != 0);
  robot::Kinematics kinematics(model);
  QpInverseKinematics ik(model, IkSettings());
  std::size_t k = 0;
  long failures = 0;
  long qp_iterations = 0;
  for (auto _ : state) {
    const Tick& tick = ticks[k];
    kinematics.Update(tick.qpos, tick.qvel);
    const IkResult& result = ik.Solve(kinematics, tick.targets, tick.qpos);
    benchmark::DoNotOptimize(result.qvel_desired.data());
    failures += result.status != qp::QpStatus::kSolved;
    qp_iterations += result.qp_iterations;
    k = (k + 1) % ticks.size();
  }
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["qp_iterations"] =
      benchmark::Counter(static_cast<double>(qp_iterations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(IkTick)->Apply(PerSupportMode);

// The last problem of the IK at each configuration, copied out.
std::vector<qp::DenseQpProblem> LastProblems(bool double_support) {
  const robot::RobotModel& model = Model();
  const std::vector<Tick> ticks = WalkingLikeTicks(double_support);
  robot::Kinematics kinematics(model);
  QpInverseKinematics ik(model, IkSettings());
  std::vector<qp::DenseQpProblem> problems;
  for (const Tick& tick : ticks) {
    kinematics.Update(tick.qpos, tick.qvel);
    ik.Solve(kinematics, tick.targets, tick.qpos);
    problems.push_back(ik.last_problem(double_support));
  }
  return problems;
}

void QpSolve(benchmark::State& state, qp::QpStart start) {
  const std::vector<qp::DenseQpProblem> problems = LastProblems(state.range(0) != 0);
  const qp::DenseQpProblem& first = problems.front();
  // One solver per problem, so that a warm solve starts from that problem's own working set.
  std::vector<qp::DenseQpSolver> solvers;
  qp::QpOptions options;
  options.max_iterations = IkSettings().max_qp_iterations;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    solvers.emplace_back(first.num_variables(), first.num_equalities(), first.num_inequalities(),
                         options);
    solvers.back().Solve(problems[k], qp::QpStart::kCold);
  }
  std::size_t k = 0;
  long failures = 0;
  for (auto _ : state) {
    const qp::QpResult result = solvers[k].Solve(problems[k], start);
    benchmark::DoNotOptimize(result);
    failures += result.status != qp::QpStatus::kSolved;
    k = (k + 1) % problems.size();
  }
  state.counters["failures"] = static_cast<double>(failures);
}
void QpCold(benchmark::State& state) { QpSolve(state, qp::QpStart::kCold); }
void QpWarm(benchmark::State& state) { QpSolve(state, qp::QpStart::kWarm); }
BENCHMARK(QpCold)->Apply(PerSupportMode);
BENCHMARK(QpWarm)->Apply(PerSupportMode);

void IkBuild(benchmark::State& state) {
  const robot::RobotModel& model = Model();
  const bool double_support = state.range(0) != 0;
  const std::vector<Tick> ticks = WalkingLikeTicks(double_support);
  const IkSettings s;
  robot::Kinematics kinematics(model);
  // The facade's sets (ik/qp_ik.cc), without its IkTargets plumbing.
  ComPositionTask com(
      double_support ? s.com_horizontal_standing.weight : s.com_horizontal.weight,
      double_support ? s.com_horizontal_standing.gain_per_s : s.com_horizontal.gain_per_s);
  com.set_weight(2, s.com_height.weight);
  com.set_gain(2, s.com_height.gain_per_s);
  FrameOrientationTask torso(model.torso_site(), s.torso_orientation.weight,
                             s.torso_orientation.gain_per_s);
  FramePositionTask swing_position(model.sole_site(Side::kRight), s.swing_position.weight,
                                   s.swing_position.gain_per_s);
  FrameOrientationTask swing_orientation(model.sole_site(Side::kRight), s.swing_orientation.weight,
                                         s.swing_orientation.gain_per_s);
  DampingTask damping(model, s.damping);
  JointPostureTask posture(model, s.posture.weight, s.posture.gain_per_s);
  posture.set_arm_weight(s.arm_posture.weight, s.arm_posture.gain_per_s);
  FrameContactConstraint stance(model, model.sole_site(Side::kLeft));
  FrameContactConstraint other(model, model.sole_site(Side::kRight));
  PassiveJointConstraint ankle(
      {model.leg(Side::kLeft, robot::kFootMotorA), model.leg(Side::kLeft, robot::kFootMotorB)});
  JointLimitConstraint limits(model, s.dt_s);
  IkSolver solver(model.nv());
  solver.AddTask(&com);
  solver.AddTask(&torso);
  if (!double_support) {
    solver.AddTask(&swing_position);
    solver.AddTask(&swing_orientation);
  }
  solver.AddTask(&damping);
  solver.AddTask(&posture);
  solver.AddConstraint(&stance);
  solver.AddConstraint(double_support ? static_cast<Constraint*>(&other)
                                      : static_cast<Constraint*>(&ankle));
  solver.AddConstraint(&limits);
  solver.Finalize();
  std::size_t k = 0;
  for (auto _ : state) {
    const Tick& tick = ticks[k];
    kinematics.Update(tick.qpos, tick.qvel);
    com.set_target(tick.targets.com_position_W, tick.targets.com_velocity_W);
    torso.set_target(tick.targets.torso_orientation_W, tick.targets.torso_angular_velocity_W);
    swing_position.set_target(tick.targets.swing_position_W, tick.targets.swing_velocity_W);
    swing_orientation.set_target(tick.targets.swing_orientation_W, Eigen::Vector3d::Zero());
    solver.Build(kinematics, tick.qpos);
    benchmark::DoNotOptimize(solver.problem().gradient.data());
    k = (k + 1) % ticks.size();
  }
}
BENCHMARK(IkBuild)->Apply(PerSupportMode);

void EveryTermTick(benchmark::State& state) {
  const robot::RobotModel& model = Model();
  const std::vector<Tick> ticks = WalkingLikeTicks(false);
  robot::Kinematics kinematics(model);
  IkTermCatalog catalog = EveryTaskAndConstraintType(model, IkSettings().dt_s);
  IkSolver solver(model.nv());
  for (const auto& task : catalog.tasks) solver.AddTask(task.get());
  for (const auto& constraint : catalog.constraints) solver.AddConstraint(constraint.get());
  solver.Finalize();
  std::size_t k = 0;
  long failures = 0;
  for (auto _ : state) {
    const Tick& tick = ticks[k];
    kinematics.Update(tick.qpos, tick.qvel);
    const qp::QpResult result = solver.Solve(kinematics, tick.qpos);
    benchmark::DoNotOptimize(solver.solution().data());
    failures += result.status != qp::QpStatus::kSolved;
    k = (k + 1) % ticks.size();
  }
  state.counters["failures"] = static_cast<double>(failures);
}
BENCHMARK(EveryTermTick)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace lipwalk::ik
