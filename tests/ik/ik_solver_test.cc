// Tests of the generic IkSolver: the QP it stacks is the objective and constraints its tasks
// and constraints define; built from the generic pieces the way a controller would, it
// reproduces the walking facade (QpInverseKinematics) bit for bit; misuse is reported.

#include "ik/ik_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "ik/com_task.h"
#include "ik/damping_task.h"
#include "ik/frame_contact_constraint.h"
#include "ik/frame_orientation_task.h"
#include "ik/frame_position_task.h"
#include "ik/joint_limit_constraint.h"
#include "ik/passive_joint_constraint.h"
#include "ik/posture_task.h"
#include "ik/qp_ik.h"
#include "ik/term_registry.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace lipwalk::ik {
namespace {

using robot::Kinematics;
using robot::RobotModel;
using robot::Side;

constexpr double kDt = 0.001;

const RobotModel& Model() {
  static const RobotModel model = RobotModel::Load(RobotModel::DefaultScenePath());
  return model;
}

// A walking-like state: the stand pose with every hinge perturbed, a random velocity.
void PerturbedState(std::mt19937_64& rng, Eigen::VectorXd* qpos, Eigen::VectorXd* qvel) {
  const RobotModel& model = Model();
  std::normal_distribution<double> normal(0.0, 1.0);
  *qpos = StandQpos(model);
  *qvel = Eigen::VectorXd::Zero(model.nv());
  for (int a = 0; a < model.nu(); ++a) {
    const robot::JointIndex& joint = model.actuated(a);
    (*qpos)(joint.qpos_address) = std::clamp((*qpos)(joint.qpos_address) + 0.1 * normal(rng),
                                             joint.position_min_rad, joint.position_max_rad);
    (*qvel)(joint.dof_address) = 0.2 * normal(rng);
  }
}

TEST(IkSolverTest, StacksTheObjectiveAndConstraintsItsPiecesDefine) {
  const RobotModel& model = Model();
  const int nv = model.nv();
  IkTermCatalog catalog = EveryTaskAndConstraintType(model, kDt);
  // A task row of zero weight is left out of the stacked rows.
  ComPositionTask* com = dynamic_cast<ComPositionTask*>(catalog.tasks.front().get());
  ASSERT_NE(com, nullptr);
  com->set_weight(0, 0.0);
  IkSolver solver(nv);
  int dense_rows = 0;
  int equality_rows = 0;
  for (const auto& task : catalog.tasks) {
    solver.AddTask(task.get());
    if (!task->is_coordinate_task()) dense_rows += task->rows();
  }
  for (const auto& constraint : catalog.constraints) {
    solver.AddConstraint(constraint.get());
    equality_rows += constraint->equality_rows();
  }
  solver.Finalize();
  ASSERT_EQ(solver.problem().num_equalities(), equality_rows);

  Kinematics kinematics(model);
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd qpos;
    Eigen::VectorXd qvel;
    PerturbedState(rng, &qpos, &qvel);
    Eigen::VectorXd qpos_reference = qpos;
    qpos_reference(model.actuated(trial).qpos_address) += 0.01;
    kinematics.Update(qpos, qvel);
    solver.Build(kinematics, qpos_reference);
    const qp::DenseQpProblem& problem = solver.problem();
    EXPECT_EQ(solver.task_row_count(), dense_rows - 1);

    // The objective, summed task by task from each task's own J, v and weights.
    Eigen::MatrixXd hessian = Eigen::MatrixXd::Zero(nv, nv);
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(nv);
    for (const auto& task : catalog.tasks) {
      RowMajorMatrix jacobian(task->rows(), nv);
      Eigen::VectorXd target(task->rows());
      task->Compute(kinematics, jacobian, target);
      for (int row = 0; row < task->rows(); ++row) {
        const double weight = task->weight(row);
        hessian += weight * jacobian.row(row).transpose() * jacobian.row(row);
        gradient -= weight * target(row) * jacobian.row(row).transpose();
      }
    }
    const double scale = 1.0 + hessian.cwiseAbs().maxCoeff();
    EXPECT_LT((problem.hessian - hessian).cwiseAbs().maxCoeff(), 1e-12 * scale);
    EXPECT_LT((problem.gradient - gradient).cwiseAbs().maxCoeff(),
              1e-12 * (1.0 + gradient.cwiseAbs().maxCoeff()) * scale);

    // The equality rows, constraint after constraint; the bounds of the limits with the
    // passive joints (pinned) left unbounded.
    int row = 0;
    std::vector<char> pinned(nv, 0);
    for (const auto& constraint : catalog.constraints) {
      const int rows = constraint->equality_rows();
      Eigen::MatrixXd matrix(rows, nv);
      Eigen::VectorXd rhs(rows);
      constraint->ComputeEqualities(kinematics, matrix, rhs);
      EXPECT_EQ(Eigen::MatrixXd(problem.eq_matrix.middleRows(row, rows)), matrix)
          << constraint->name();
      EXPECT_EQ(Eigen::VectorXd(problem.eq_rhs.segment(row, rows)), rhs) << constraint->name();
      row += rows;
      for (int k = 0; k < constraint->pinned_dof_count(); ++k)
        pinned[constraint->pinned_dof(k)] = 1;
    }
    Eigen::VectorXd lower = Eigen::VectorXd::Constant(nv, -std::numeric_limits<double>::infinity());
    Eigen::VectorXd upper = Eigen::VectorXd::Constant(nv, std::numeric_limits<double>::infinity());
    for (const auto& constraint : catalog.constraints) {
      constraint->ComputeBounds(kinematics, qpos_reference, pinned.data(), lower, upper);
    }
    EXPECT_EQ(problem.lower, lower);
    EXPECT_EQ(problem.upper, upper);
    int unbounded_hinges = 0;
    for (int a = 0; a < model.nu(); ++a) {
      unbounded_hinges += std::isinf(problem.lower(model.actuated(a).dof_address));
    }
    EXPECT_EQ(unbounded_hinges, 2) << "the two passive joints, and only they";

    // And it solves: the equalities hold at the solution.
    const qp::QpResult result = solver.Solve(kinematics, qpos_reference);
    ASSERT_EQ(result.status, qp::QpStatus::kSolved);
    EXPECT_LT((problem.eq_matrix * solver.solution() - problem.eq_rhs).cwiseAbs().maxCoeff(), 1e-9);
  }
}

// What a controller writes to use the generic API directly: the facade's single- and double-
// support sets, made of the same pieces (the order of registration is the order of the rows).
struct DirectWalkingIk {
  // eliminate_base: as the facade does (the base solved from the stance contact).
  DirectWalkingIk(const IkSettings& s, bool eliminate_base)
      : com_walking(s.com_horizontal.weight, s.com_horizontal.gain_per_s),
        com_standing(s.com_horizontal_standing.weight, s.com_horizontal_standing.gain_per_s),
        torso(Model().torso_site(), s.torso_orientation.weight, s.torso_orientation.gain_per_s),
        swing_position(Model().sole_site(Side::kRight), s.swing_position.weight,
                       s.swing_position.gain_per_s),
        swing_orientation(Model().sole_site(Side::kRight), s.swing_orientation.weight,
                          s.swing_orientation.gain_per_s),
        damping(Model(), s.damping),
        posture(Model(), s.posture.weight, s.posture.gain_per_s),
        stance_contact(Model(), Model().sole_site(Side::kLeft)),
        swing_contact(Model(), Model().sole_site(Side::kRight)),
        passive_ankle({Model().leg(Side::kLeft, robot::kFootMotorA),
                       Model().leg(Side::kLeft, robot::kFootMotorB)}),
        limits(Model(), s.dt_s) {
    qp::QpOptions options;
    options.max_iterations = s.max_qp_iterations;
    single_support = std::make_unique<IkSolver>(Model().nv(), options);
    double_support = std::make_unique<IkSolver>(Model().nv(), options);
    for (ComPositionTask* com : {&com_walking, &com_standing}) {
      com->set_weight(2, s.com_height.weight);
      com->set_gain(2, s.com_height.gain_per_s);
    }
    posture.set_arm_weight(s.arm_posture.weight, s.arm_posture.gain_per_s);
    for (Task* task : {static_cast<Task*>(&com_walking), static_cast<Task*>(&torso),
                       static_cast<Task*>(&swing_position), static_cast<Task*>(&swing_orientation),
                       static_cast<Task*>(&damping), static_cast<Task*>(&posture)}) {
      single_support->AddTask(task);
    }
    single_support->AddConstraint(&stance_contact);
    single_support->AddConstraint(&passive_ankle);
    single_support->AddConstraint(&limits);
    single_support->set_eliminate_base(eliminate_base);
    single_support->Finalize();
    for (Task* task : {static_cast<Task*>(&com_standing), static_cast<Task*>(&torso),
                       static_cast<Task*>(&damping), static_cast<Task*>(&posture)}) {
      double_support->AddTask(task);
    }
    double_support->AddConstraint(&stance_contact);
    double_support->AddConstraint(&swing_contact);
    double_support->AddConstraint(&limits);
    double_support->set_eliminate_base(eliminate_base);
    double_support->Finalize();
  }

  IkSolver& Set(const IkTargets& t) {
    const Side swing = robot::Other(t.stance);
    torso.set_target(t.torso_orientation_W, t.torso_angular_velocity_W);
    stance_contact.set_site(Model().sole_site(t.stance));
    if (t.double_support) {
      com_standing.set_target(t.com_position_W, t.com_velocity_W);
      swing_contact.set_site(Model().sole_site(swing));
      return *double_support;
    }
    com_walking.set_target(t.com_position_W, t.com_velocity_W);
    swing_position.set_site(Model().sole_site(swing));
    swing_position.set_target(t.swing_position_W, t.swing_velocity_W);
    swing_orientation.set_site(Model().sole_site(swing));
    swing_orientation.set_target(t.swing_orientation_W, Eigen::Vector3d::Zero());
    passive_ankle.set_joint(0, Model().leg(t.stance, robot::kFootMotorA));
    passive_ankle.set_joint(1, Model().leg(t.stance, robot::kFootMotorB));
    return *single_support;
  }

  ComPositionTask com_walking;
  ComPositionTask com_standing;
  FrameOrientationTask torso;
  FramePositionTask swing_position;
  FrameOrientationTask swing_orientation;
  DampingTask damping;
  JointPostureTask posture;
  FrameContactConstraint stance_contact;
  FrameContactConstraint swing_contact;
  PassiveJointConstraint passive_ankle;
  JointLimitConstraint limits;
  std::unique_ptr<IkSolver> single_support;
  std::unique_ptr<IkSolver> double_support;
};

// Closed loop on the kinematic model through single support on either foot and double
// support, with moving targets: the same QP and the same solution, bit for bit, every tick.
TEST(IkSolverTest, GenericSolverWithTheWalkingSetsReproducesTheFacadeBitForBit) {
  const RobotModel& model = Model();
  IkSettings settings;
  settings.dt_s = kDt;
  QpInverseKinematics facade(model, settings);
  DirectWalkingIk direct(settings, true);
  Kinematics kinematics(model);
  std::mt19937_64 rng(99);
  Eigen::VectorXd qpos;
  Eigen::VectorXd qvel;
  PerturbedState(rng, &qpos, &qvel);
  kinematics.Update(qpos, qvel);
  const Eigen::Vector3d com0 = kinematics.com_position_W();
  const Eigen::Quaterniond torso0 = kinematics.site_pose(model.torso_site()).orientation_W();
  int single = 0;
  int doubles = 0;
  for (int tick = 0; tick < 600; ++tick) {
    const int phase = (tick / 100) % 3;
    IkTargets targets;
    targets.double_support = phase == 2;
    targets.stance = phase == 1 ? Side::kRight : Side::kLeft;
    const double t = tick * kDt;
    targets.com_position_W = com0 + Eigen::Vector3d(0.02 * t, 0.01 * std::sin(5 * t), -0.01);
    targets.com_velocity_W = Eigen::Vector3d(0.02, 0.05 * std::cos(5 * t), 0.0);
    targets.torso_orientation_W = torso0;
    targets.torso_angular_velocity_W = Eigen::Vector3d(0.0, 0.0, 0.1);
    const robot::FramePose swing =
        kinematics.site_pose(model.sole_site(robot::Other(targets.stance)));
    targets.swing_position_W = swing.position_W + Eigen::Vector3d(0.01, 0.0, 0.005);
    targets.swing_velocity_W = Eigen::Vector3d(0.3, 0.0, 0.1);
    targets.swing_orientation_W =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitZ())) *
        swing.orientation_W();

    const IkResult& expected = facade.Solve(kinematics, targets, qpos);
    IkSolver& solver = direct.Set(targets);
    const qp::QpResult result = solver.Solve(kinematics, qpos);
    ASSERT_EQ(result.status, expected.status) << "tick " << tick;
    ASSERT_EQ(result.status, qp::QpStatus::kSolved) << "tick " << tick;
    EXPECT_EQ(result.iterations, expected.qp_iterations) << "tick " << tick;
    const qp::DenseQpProblem& a = solver.problem();
    const qp::DenseQpProblem& b = facade.last_problem(targets.double_support);
    ASSERT_TRUE(a.hessian == b.hessian && a.gradient == b.gradient && a.eq_matrix == b.eq_matrix &&
                a.eq_rhs == b.eq_rhs && a.lower == b.lower && a.upper == b.upper)
        << "tick " << tick;
    ASSERT_TRUE(solver.solution() == expected.qvel_desired) << "tick " << tick;
    (targets.double_support ? doubles : single) += 1;

    qvel = expected.qvel_desired;
    mj_integratePos(&model.mj(), qpos.data(), qvel.data(), kDt);
    kinematics.Update(qpos, qvel);
  }
  EXPECT_EQ(single, 400);
  EXPECT_EQ(doubles, 200);
}

// The base eliminated with the stance contact (the facade's formulation) and the full QP in
// all nv coordinates are the same problem: the same minimizer, to rounding, every tick of a
// closed loop through single support on either foot and double support (12 contact rows, 6
// of them eliminated), with velocity bounds active part of the time.
TEST(IkSolverTest, EliminatedBaseGivesTheFullQpsSolution) {
  const RobotModel& model = Model();
  IkSettings settings;
  settings.dt_s = kDt;
  DirectWalkingIk full(settings, false);
  DirectWalkingIk reduced(settings, true);
  Kinematics kinematics(model);
  std::mt19937_64 rng(7);
  Eigen::VectorXd qpos;
  Eigen::VectorXd qvel;
  PerturbedState(rng, &qpos, &qvel);
  kinematics.Update(qpos, qvel);
  const Eigen::Vector3d com0 = kinematics.com_position_W();
  const Eigen::Quaterniond torso0 = kinematics.site_pose(model.torso_site()).orientation_W();
  double largest_error = 0.0;
  int active_bounds = 0;
  for (int tick = 0; tick < 600; ++tick) {
    const int phase = (tick / 100) % 3;
    IkTargets targets;
    targets.double_support = phase == 2;
    targets.stance = phase == 1 ? Side::kRight : Side::kLeft;
    const double t = tick * kDt;
    // Far targets in the first half of each phase: joint velocity limits become active.
    const double reach = tick % 100 < 50 ? 0.3 : 0.0;
    targets.com_position_W =
        com0 + Eigen::Vector3d(0.02 * t + 0.5 * reach, 0.01 * std::sin(5 * t), -0.01 - reach);
    targets.com_velocity_W = Eigen::Vector3d(0.02, 0.05 * std::cos(5 * t), 0.0);
    targets.torso_orientation_W = torso0;
    targets.torso_angular_velocity_W = Eigen::Vector3d(0.0, 0.0, 0.1);
    const robot::FramePose swing =
        kinematics.site_pose(model.sole_site(robot::Other(targets.stance)));
    targets.swing_position_W = swing.position_W + Eigen::Vector3d(0.01 + reach, 0.0, 0.005);
    targets.swing_velocity_W = Eigen::Vector3d(0.3, 0.0, 0.1);
    targets.swing_orientation_W =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitZ())) *
        swing.orientation_W();

    IkSolver& a = full.Set(targets);
    IkSolver& b = reduced.Set(targets);
    ASSERT_EQ(a.Solve(kinematics, qpos).status, qp::QpStatus::kSolved) << "tick " << tick;
    ASSERT_EQ(b.Solve(kinematics, qpos).status, qp::QpStatus::kSolved) << "tick " << tick;
    ASSERT_EQ(b.problem().num_variables(), model.nv() - 6);
    ASSERT_EQ(b.problem().num_equalities(), a.problem().num_equalities() - 6);
    const Eigen::VectorXd& x = a.solution();
    const Eigen::VectorXd& y = b.solution();
    ASSERT_EQ(y.size(), model.nv());
    const double error = (x - y).cwiseAbs().maxCoeff() / (1.0 + x.cwiseAbs().maxCoeff());
    largest_error = std::max(largest_error, error);
    EXPECT_LT(error, 1e-9) << "tick " << tick;
    // The expanded solution keeps every contact row of the full problem.
    const qp::DenseQpProblem& problem = a.problem();
    EXPECT_LT((problem.eq_matrix * y - problem.eq_rhs).cwiseAbs().maxCoeff(), 1e-9)
        << "tick " << tick;
    for (int i = 0; i < model.nv(); ++i) {
      EXPECT_GE(y(i), problem.lower(i) - 1e-9) << "tick " << tick;
      EXPECT_LE(y(i), problem.upper(i) + 1e-9) << "tick " << tick;
      if (std::isfinite(problem.lower(i)) &&
          (std::abs(x(i) - problem.lower(i)) < 1e-9 || std::abs(x(i) - problem.upper(i)) < 1e-9)) {
        ++active_bounds;
      }
    }

    qvel = x;
    mj_integratePos(&model.mj(), qpos.data(), qvel.data(), kDt);
    kinematics.Update(qpos, qvel);
  }
  EXPECT_GT(active_bounds, 100);
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", largest_error);
  RecordProperty("largest_relative_error", text);
}

TEST(IkSolverTest, MisuseIsReported) {
  const RobotModel& model = Model();
  DampingTask damping(model, 1e-3);
  IkSolver solver(model.nv());
  EXPECT_THROW(solver.AddTask(nullptr), std::invalid_argument);
  EXPECT_THROW(solver.AddConstraint(nullptr), std::invalid_argument);
  Kinematics kinematics(model);
  EXPECT_THROW(solver.Solve(kinematics, StandQpos(model)), std::logic_error);
  solver.AddTask(&damping);
  solver.Finalize();
  EXPECT_THROW(solver.AddTask(&damping), std::logic_error);
  EXPECT_THROW(solver.Finalize(), std::logic_error);
  // Damping alone: qdot = 0.
  kinematics.Update(StandQpos(model), Eigen::VectorXd::Zero(model.nv()));
  ASSERT_EQ(solver.Solve(kinematics, StandQpos(model)).status, qp::QpStatus::kSolved);
  EXPECT_EQ(solver.solution().cwiseAbs().maxCoeff(), 0.0);
  // A dense task has no v without J.
  ComPositionTask com(1.0, 1.0);
  Eigen::VectorXd v(3);
  EXPECT_THROW(com.ComputeTargetVelocity(kinematics, v), std::logic_error);
}

}  // namespace
}  // namespace lipwalk::ik
