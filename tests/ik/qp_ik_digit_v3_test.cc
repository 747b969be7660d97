// The walking IK on Digit v3's closed chains, kinematically: qdot_d integrated tick after tick
// (the ideal joint tracking the IK assumes). The loops must stay closed to first order, the
// springs and the limp stance toe motors must not move, and the tasks must be reached through
// the chains.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ik/com_task.h"
#include "ik/damping_task.h"
#include "ik/frame_contact_constraint.h"
#include "ik/frame_orientation_task.h"
#include "ik/frame_position_task.h"
#include "ik/ik_solver.h"
#include "ik/joint_limit_constraint.h"
#include "ik/passive_joint_constraint.h"
#include "ik/point_coincidence_constraint.h"
#include "ik/posture_task.h"
#include "ik/qp_ik.h"
#include "robot/kinematics.h"
#include "robot/loop_closure.h"
#include "robot/robot_model.h"

namespace lipwalk::ik {
namespace {

using robot::Kinematics;
using robot::RobotKind;
using robot::RobotModel;
using robot::Side;

constexpr double kDt = 0.001;

const RobotModel& Model() {
  static const RobotModel model =
      RobotModel::Load(RobotModel::DefaultScenePath(RobotKind::kDigitV3), RobotKind::kDigitV3);
  return model;
}

double ClosureResidual_m(const Eigen::VectorXd& qpos) {
  robot::RobotData data(Model());
  Eigen::Map<Eigen::VectorXd>(data.mj().qpos, Model().nq()) = qpos;
  return robot::MaxConnectResidual_m(&Model().mj(), &data.mj());
}

struct Outcome {
  double max_closure_residual_m = 0;
  double swing_error_m = 0;
  double com_error_m = 0;
  double stance_drift_m = 0;
  double max_spring_motion_rad = 0;
  double max_stance_toe_motion_rad = 0;
  int failed_solves = 0;
};

Outcome RunSingleSupport(Side stance, const Eigen::Vector3d& com_shift_W,
                         const Eigen::Vector3d& swing_shift_W, int ticks) {
  const RobotModel& model = Model();
  IkSettings settings;
  settings.dt_s = kDt;
  QpInverseKinematics ik(model, settings);
  Kinematics kinematics(model);
  Eigen::VectorXd qpos = ik.nominal_qpos();
  const Eigen::VectorXd qpos_start = qpos;
  Eigen::VectorXd qvel = Eigen::VectorXd::Zero(model.nv());
  kinematics.Update(qpos, qvel);
  const Side swing = robot::Other(stance);
  IkTargets targets;
  targets.stance = stance;
  targets.com_position_W = kinematics.com_position_W() + com_shift_W;
  targets.torso_orientation_W = kinematics.site_pose(model.torso_site()).orientation_W();
  const robot::FramePose swing_start = kinematics.site_pose(model.sole_site(swing));
  targets.swing_position_W = swing_start.position_W + swing_shift_W;
  targets.swing_orientation_W = swing_start.orientation_W();
  const Eigen::Vector3d stance_start = kinematics.site_pose(model.sole_site(stance)).position_W;
  Outcome out;
  for (int tick = 0; tick < ticks; ++tick) {
    const IkResult& result = ik.Solve(kinematics, targets, qpos);
    if (result.status != qp::QpStatus::kSolved) ++out.failed_solves;
    mj_integratePos(&model.mj(), qpos.data(), result.qvel_desired.data(), kDt);
    kinematics.Update(qpos, qvel);
    out.max_closure_residual_m = std::max(out.max_closure_residual_m, ClosureResidual_m(qpos));
  }
  out.swing_error_m =
      (kinematics.site_pose(model.sole_site(swing)).position_W - targets.swing_position_W).norm();
  out.com_error_m = (kinematics.com_position_W() - targets.com_position_W).norm();
  out.stance_drift_m =
      (kinematics.site_pose(model.sole_site(stance)).position_W - stance_start).norm();
  for (const robot::JointIndex& spring : model.springs()) {
    out.max_spring_motion_rad =
        std::max(out.max_spring_motion_rad,
                 std::abs(qpos(spring.qpos_address) - qpos_start(spring.qpos_address)));
  }
  for (robot::LegJoint j : {robot::kFootMotorA, robot::kFootMotorB}) {
    const int address = model.leg(stance, j).qpos_address;
    out.max_stance_toe_motion_rad =
        std::max(out.max_stance_toe_motion_rad, std::abs(qpos(address) - qpos_start(address)));
  }
  return out;
}

TEST(DigitV3Closures, JacobianRowsMatchFiniteDifferencesOnTheManifold) {
  // Each closure row J = J_body1(p1) - J_body2(p2) against the central difference of p1 - p2
  // along random velocities (mj_integratePos: the rods' balls on SO(3)), at poses around the stand.
  const RobotModel& model = Model();
  Kinematics kinematics(model);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double h = 1e-6;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd qpos = Eigen::Map<const Eigen::VectorXd>(
        model.mj().key_qpos + model.stand_key() * model.nq(), model.nq());
    Eigen::VectorXd offset(model.nv());
    for (int v = 0; v < model.nv(); ++v) offset(v) = 0.1 * normal(rng);
    mj_integratePos(&model.mj(), qpos.data(), offset.data(), 1.0);
    Eigen::VectorXd direction(model.nv());
    for (int v = 0; v < model.nv(); ++v) direction(v) = normal(rng);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv());
    for (const robot::LoopClosure& c : model.closures()) {
      PointCoincidenceConstraint closure(model, c);
      kinematics.Update(qpos, zero);
      Eigen::MatrixXd jacobian(3, model.nv());
      Eigen::VectorXd rhs(3);
      closure.ComputeEqualities(kinematics, jacobian, rhs);
      Eigen::VectorXd plus = qpos, minus = qpos;
      mj_integratePos(&model.mj(), plus.data(), direction.data(), h);
      mj_integratePos(&model.mj(), minus.data(), direction.data(), -h);
      Eigen::VectorXd value_plus(3), value_minus(3);
      kinematics.Update(plus, zero);
      closure.Value(kinematics, value_plus);
      kinematics.Update(minus, zero);
      closure.Value(kinematics, value_minus);
      const Eigen::Vector3d numeric = (value_plus - value_minus) / (2.0 * h);
      const Eigen::Vector3d analytic = jacobian * direction;
      EXPECT_LT((numeric - analytic).norm(), 1e-7 * (1.0 + analytic.norm()))
          << "closure " << c.equality_id << " trial " << trial;
      EXPECT_EQ(rhs.norm(), 0.0);
    }
  }
}

class DigitV3SingleSupport : public ::testing::TestWithParam<Side> {};

TEST_P(DigitV3SingleSupport, ReachesTheSwingTargetThroughTheChainsKeepingThemClosed) {
  // The CoM toward the stance foot and up a little; the swing foot 6 cm up and 8 cm forward.
  const Side stance = GetParam();
  const double toward_stance = stance == Side::kLeft ? 0.03 : -0.03;
  const Outcome out = RunSingleSupport(stance, Eigen::Vector3d(0.0, toward_stance, 0.005),
                                       Eigen::Vector3d(0.08, 0.0, 0.06), 1500);
  EXPECT_EQ(out.failed_solves, 0);
  // First order: the closures' rows keep p1 - p2 constant; 1.5 s of 1 ms Euler steps leave
  // second-order residue only (the stand starts at < 1e-15 m).
  EXPECT_LT(out.max_closure_residual_m, 1e-4);
  EXPECT_LT(out.swing_error_m, 0.005);
  EXPECT_LT(out.stance_drift_m, 1e-4);
  EXPECT_LT(out.max_spring_motion_rad, 1e-12);      // held still: zero rate (to rounding)
  EXPECT_LT(out.max_stance_toe_motion_rad, 1e-12);  // limp: the measured rate, zero here
}

// The walking single-support set on Digit v3, its equalities (stance contact, pinned stance toe
// motors and springs, the six closures) either kept as QP rows or eliminated for dependent joints.
struct SingleSupportSet {
  explicit SingleSupportSet(bool eliminate)
      : com(1.0, 1.0),
        torso(Model().torso_site(), 100.0, 20.0),
        swing_position(Model().sole_site(Side::kRight), 100.0, 30.0),
        swing_orientation(Model().sole_site(Side::kRight), 30.0, 20.0),
        damping(Model(), 1e-3),
        posture(Model(), 0.01, 5.0),
        stance_contact(Model(), Model().sole_site(Side::kLeft)),
        passive_ankle({Model().leg(Side::kLeft, robot::kFootMotorA),
                       Model().leg(Side::kLeft, robot::kFootMotorB)}),
        springs(Model().springs(), PassiveJointConstraint::Rate::kHeldStill),
        limits(Model(), kDt),
        solver(Model().nv()) {
    com.set_weight(2, 100.0);
    com.set_gain(2, 10.0);
    for (const robot::LoopClosure& c : Model().closures()) {
      closures.push_back(std::make_unique<PointCoincidenceConstraint>(Model(), c));
    }
    for (Task* task : std::vector<Task*>{&com, &torso, &swing_position, &swing_orientation,
                                         &damping, &posture}) {
      solver.AddTask(task);
    }
    solver.AddConstraint(&stance_contact);
    solver.AddConstraint(&passive_ankle);
    solver.AddConstraint(&springs);
    for (auto& closure : closures) solver.AddConstraint(closure.get());
    solver.AddConstraint(&limits);
    solver.set_eliminate_base(true);
    solver.set_eliminate_equalities(eliminate);
    solver.Finalize();
  }
  void Set(Side stance, const Kinematics& kinematics, const Eigen::Vector3d& com_W,
           const Eigen::Vector3d& swing_shift_W) {
    const Side swing = robot::Other(stance);
    stance_contact.set_site(Model().sole_site(stance));
    passive_ankle.set_joint(0, Model().leg(stance, robot::kFootMotorA));
    passive_ankle.set_joint(1, Model().leg(stance, robot::kFootMotorB));
    com.set_target(com_W, Eigen::Vector3d::Zero());
    torso.set_target(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero());
    const robot::FramePose sole = kinematics.site_pose(Model().sole_site(swing));
    swing_position.set_site(Model().sole_site(swing));
    swing_position.set_target(sole.position_W + swing_shift_W, Eigen::Vector3d(0.2, 0.0, 0.1));
    swing_orientation.set_site(Model().sole_site(swing));
    swing_orientation.set_target(sole.orientation_W(), Eigen::Vector3d::Zero());
  }

  ComPositionTask com;
  FrameOrientationTask torso;
  FramePositionTask swing_position;
  FrameOrientationTask swing_orientation;
  DampingTask damping;
  JointPostureTask posture;
  FrameContactConstraint stance_contact;
  PassiveJointConstraint passive_ankle;
  PassiveJointConstraint springs;
  std::vector<std::unique_ptr<PointCoincidenceConstraint>> closures;
  JointLimitConstraint limits;
  IkSolver solver;
};

// Eliminating the chains' equalities is a change of coordinates, not of the problem: the same
// qdot_d, to rounding, every tick of a closed loop through both stances (a stance switch moves
// the pinned toe motors to the other leg) with measured toe rates, far targets (joint velocity
// bounds active) and near ones; the expanded solution keeps every equality row.
TEST(DigitV3Closures, EliminatedEqualitiesGiveTheSameQdotAsTheQpRows) {
  const RobotModel& model = Model();
  SingleSupportSet kept(false);
  SingleSupportSet eliminated(true);
  ASSERT_EQ(eliminated.solver.problem().num_equalities(), 0);
  ASSERT_EQ(eliminated.solver.problem().num_variables(),
            kept.solver.problem().num_variables() - kept.solver.problem().num_equalities());
  Kinematics kinematics(model);
  Eigen::VectorXd qpos = StandQpos(model);
  Eigen::VectorXd qvel = Eigen::VectorXd::Zero(model.nv());
  std::mt19937_64 rng(21);
  std::normal_distribution<double> normal(0.0, 1.0);
  kinematics.UpdatePlacingRods(qpos, qvel);
  const Eigen::Vector3d com0 = kinematics.com_position_W();
  double largest_error = 0.0;
  int active_bounds = 0;
  for (int tick = 0; tick < 400; ++tick) {
    const Side stance = (tick / 100) % 2 == 0 ? Side::kLeft : Side::kRight;
    const double reach = tick % 100 < 40 ? 0.3 : 0.0;
    const Eigen::Vector3d com_W = com0 + Eigen::Vector3d(0.01 + reach, 0.0, -0.01 - reach);
    const Eigen::Vector3d swing_shift_W(0.05 + reach, 0.0, 0.03);
    // The stance toe motors move as measured: give them a rate of their own.
    for (robot::LegJoint j : {robot::kFootMotorA, robot::kFootMotorB}) {
      qvel(model.leg(stance, j).dof_address) = 0.3 * normal(rng);
    }
    kinematics.UpdatePlacingRods(qpos, qvel);
    kept.Set(stance, kinematics, com_W, swing_shift_W);
    eliminated.Set(stance, kinematics, com_W, swing_shift_W);
    ASSERT_EQ(kept.solver.Solve(kinematics, qpos).status, qp::QpStatus::kSolved) << tick;
    ASSERT_EQ(eliminated.solver.Solve(kinematics, qpos).status, qp::QpStatus::kSolved) << tick;
    const Eigen::VectorXd& x = kept.solver.solution();
    const Eigen::VectorXd& y = eliminated.solver.solution();
    const double error = (x - y).cwiseAbs().maxCoeff() / (1.0 + x.cwiseAbs().maxCoeff());
    largest_error = std::max(largest_error, error);
    EXPECT_LT(error, 1e-8) << "tick " << tick;
    const qp::DenseQpProblem& rows = kept.solver.problem();
    const Eigen::VectorXd y_joints = y.tail(model.nv() - 6);
    EXPECT_LT((rows.eq_matrix * y_joints - rows.eq_rhs).cwiseAbs().maxCoeff(), 1e-9) << tick;
    for (int i = 0; i < rows.num_variables(); ++i) {
      if (std::isfinite(rows.lower(i)) && (std::abs(x(6 + i) - rows.lower(i)) < 1e-9 ||
                                           std::abs(x(6 + i) - rows.upper(i)) < 1e-9)) {
        ++active_bounds;
      }
    }
    Eigen::VectorXd step = x;
    mj_integratePos(&model.mj(), qpos.data(), step.data(), kDt);
  }
  EXPECT_GT(active_bounds, 20);
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", largest_error);
  RecordProperty("largest_relative_error", text);
}

INSTANTIATE_TEST_SUITE_P(BothStances, DigitV3SingleSupport,
                         ::testing::Values(Side::kLeft, Side::kRight),
                         [](const ::testing::TestParamInfo<Side>& info) {
                           return std::string(robot::SideName(info.param));
                         });

}  // namespace
}  // namespace lipwalk::ik
