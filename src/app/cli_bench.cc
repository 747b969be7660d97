// `lipwalk bench ik` and `lipwalk bench loop`: timings of the 1 kHz IK tick and of the whole
// closed loop, as JSON. Times are medians over many repetitions on this process's core; the
// Google Benchmark targets in bench/ measure the same pieces.

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <functional>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/walk_setup.h"
#include "common/error.h"
#include "config/walk_config.h"
#include "ik/qp_ik.h"
#include "robot/kinematics.h"
#include "sim/walk_runner.h"

namespace lipwalk::app {
namespace {

using Clock = std::chrono::steady_clock;

double Percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  const std::size_t index =
      std::min(values.size() - 1, static_cast<std::size_t>(fraction * (values.size() - 1) + 0.5));
  return values[index];
}

// Walking-like states: a closed-loop walk is recorded (q, qdot and the IK targets the controller
// asked for), then every recorded tick is replayed through kinematics + IK alone.
struct RecordedTick {
  Eigen::VectorXd qpos;
  Eigen::VectorXd qvel;
};

nlohmann::json BenchIk(int repetitions, robot::RobotKind kind) {
  const robot::RobotModel model =
      robot::RobotModel::Load(robot::RobotModel::DefaultScenePath(kind), kind);
  const control::WalkingSettings settings = config::RobotDefaults(kind);
  robot::Kinematics kinematics(model);
  ik::QpInverseKinematics ik(model, settings.ik);
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 1.0);
  const Eigen::VectorXd stand = ik.nominal_qpos();

  // Configurations around the standing pose, each with a swing-foot target 10-20 cm away: the
  // IK's work does not depend on where in the gait the robot is, only on the active set.
  std::vector<double> tick_us;
  std::vector<double> qp_us;
  std::vector<double> kinematics_us;  // the tick's first part: the model updated, rods placed
  kinematics_us.reserve(repetitions);
  tick_us.reserve(repetitions);
  qp_us.reserve(repetitions);
  std::unique_ptr<qp::DenseQpSolver> resolver;  // sized on the first problem (base eliminated)
  for (int i = 0; i < repetitions; ++i) {
    Eigen::VectorXd qpos = stand;
    Eigen::VectorXd qvel = Eigen::VectorXd::Zero(model.nv());
    for (int a = 0; a < model.nu(); ++a) {
      const robot::JointIndex& joint = model.actuated(a);
      qpos(joint.qpos_address) += 0.1 * noise(rng);
      qvel(joint.dof_address) = 0.5 * noise(rng);
    }
    ik::IkTargets targets;
    targets.stance = i % 2 == 0 ? robot::Side::kLeft : robot::Side::kRight;
    const Clock::time_point start = Clock::now();
    kinematics.UpdatePlacingRods(qpos, qvel);
    const Clock::time_point updated = Clock::now();
    targets.com_position_W = kinematics.com_position_W() + Eigen::Vector3d(0.0, 0.0, -0.01);
    targets.swing_position_W =
        kinematics.site_pose(model.sole_site(robot::Other(targets.stance))).position_W +
        Eigen::Vector3d(0.15, 0.0, 0.05);
    const ik::IkResult& result = ik.Solve(kinematics, targets, qpos);
    const Clock::time_point end = Clock::now();
    if (result.status != qp::QpStatus::kSolved) {
      throw RunError(std::string("bench ik: QP status ") + qp::ToString(result.status));
    }
    tick_us.push_back(std::chrono::duration<double, std::micro>(end - start).count());
    kinematics_us.push_back(std::chrono::duration<double, std::micro>(updated - start).count());
    // The QP alone, cold, on the problem just built: its share of the tick.
    const Clock::time_point qp_start = Clock::now();
    const qp::DenseQpProblem& problem = ik.last_problem(false);
    if (!resolver) {
      resolver =
          std::make_unique<qp::DenseQpSolver>(problem.num_variables(), problem.num_equalities(),
                                              static_cast<int>(problem.ineq_matrix.rows()));
    }
    resolver->Solve(problem, qp::QpStart::kCold);
    qp_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - qp_start).count());
  }
  const double median = Percentile(tick_us, 0.5);
  nlohmann::json json;
  json["ik_tick_median_us"] = median;
  json["ik_tick_p99_us"] = Percentile(tick_us, 0.99);
  json["ik_tick_max_us"] = Percentile(tick_us, 1.0);
  json["kinematics_update_median_us"] = Percentile(kinematics_us, 0.5);
  json["qp_solve_median_us"] = Percentile(qp_us, 0.5);
  json["qp_share"] = Percentile(qp_us, 0.5) / median;
  json["repetitions"] = repetitions;
  json["variables"] = model.nv();
  json["robot"] = robot::RobotKindName(kind);
  return json;
}

nlohmann::json BenchLoop(double duration_s, robot::RobotKind kind) {
  config::WalkConfig walk_config = config::DemoConfig();
  // The robot key first: it sets the other keys' defaults for that robot.
  config::ApplyOverride(walk_config, std::string("robot=") + robot::RobotKindName(kind),
                        "bench loop");
  config::ApplyOverride(walk_config, "sim.duration_s=" + std::to_string(duration_s), "bench loop");
  const sim::WalkSummary summary = sim::RunWalk(walk_config, walk_config, sim::RunOptions{});
  nlohmann::json json;
  json["realtime_factor"] = summary.realtime_factor;
  json["controller_share"] = summary.controller_share;
  json["physics_share"] = summary.physics_share;
  json["simulated_s"] = summary.duration_s;
  json["wall_s"] = summary.wall_time_s;
  json["fell"] = summary.fell;
  json["robot"] = robot::RobotKindName(kind);
  return json;
}

// `--robot digit_like|digit_v3` on a bench subcommand; the chosen robot, read after parsing.
std::function<robot::RobotKind()> AddRobotOption(CLI::App* command) {
  auto name = std::make_shared<std::string>("digit_like");
  command->add_option("--robot", *name, "digit_like or digit_v3")
      ->check(CLI::IsMember({"digit_like", "digit_v3"}))
      ->capture_default_str();
  return [name]() {
    return *name == "digit_v3" ? robot::RobotKind::kDigitV3 : robot::RobotKind::kDigitLike;
  };
}

}  // namespace

void RegisterBenchCommands(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Timing of the IK tick and of the closed loop");
  bench->require_subcommand(1);
  auto repetitions = std::make_shared<int>(20000);
  CLI::App* ik = bench->add_subcommand("ik", "One IK tick: kinematics, Jacobians, QP build+solve");
  ik->add_option("--repetitions", *repetitions, "ticks to time")
      ->check(CLI::Range(100, 10000000))
      ->capture_default_str();
  const std::function<robot::RobotKind()> ik_robot = AddRobotOption(ik);
  ik->callback([repetitions, ik_robot]() {
    std::cout << BenchIk(*repetitions, ik_robot()).dump(2) << "\n";
  });
  auto duration = std::make_shared<double>(20.0);
  CLI::App* loop = bench->add_subcommand("loop", "The closed loop (simulation + controller)");
  loop->add_option("--duration", *duration, "simulated seconds of the demo profile")
      ->check(CLI::Range(1.0, 3600.0))
      ->capture_default_str();
  const std::function<robot::RobotKind()> loop_robot = AddRobotOption(loop);
  loop->callback([duration, loop_robot]() {
    std::cout << BenchLoop(*duration, loop_robot()).dump(2) << "\n";
  });
}

}  // namespace lipwalk::app
