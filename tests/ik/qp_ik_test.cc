// Tests of the QP inverse kinematics in closed loop on the KINEMATIC model: every tick the IK is
// solved at the current state, the configuration is integrated q <- q (+) dt qdot_d with
// mj_integratePos, the "measured" velocity is set to qdot_d, and the kinematics are updated. No
// dynamics: what is checked is the IK's own behaviour (convergence, limits, passive joints, the
// fixed stance foot, failure handling, allocation, and the optimality of the QP it solves).

#include "ik/qp_ik.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ik/com_task.h"
#include "ik/frame_position_task.h"
#include "ik/ik_solver.h"
#include "ik/term_registry.h"
#include "qp/dense_qp.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"

// The heap-allocation counter: operator new, MuJoCo's mju_malloc and (outside the sanitizers)
// malloc itself, where Eigen's dynamic matrices allocate. Defined once for this executable here.
#include "../common/heap_counter.h"
#include "../common/mujoco_heap_hook.h"

namespace lipwalk::ik {
namespace {

using test_support::HeapAllocations;

using robot::FramePose;
using robot::Kinematics;
using robot::RobotModel;
using robot::Side;

constexpr double kDt = 0.001;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const RobotModel& Model() {
  static const RobotModel model = RobotModel::Load(RobotModel::DefaultScenePath());
  return model;
}

Eigen::VectorXd StandQpos() {
  const RobotModel& model = Model();
  return Eigen::Map<const Eigen::VectorXd>(model.mj().key_qpos + model.stand_key() * model.nq(),
                                           model.nq());
}

IkSettings Settings() {
  IkSettings settings;
  settings.dt_s = kDt;
  return settings;
}

// Angle (rad) between two orientations.
double AngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle();
}

// Rotation vector of R_b R_a^T (the world-frame rotation from pose a to pose b).
double PoseChange(const FramePose& a, const FramePose& b) {
  return std::max((a.position_W - b.position_W).norm(), AngleBetween(a.rotation_W, b.rotation_W));
}

// Every hinge of the model, for the limit checks: (qpos address, dof address, min, max, vmax).
std::vector<robot::JointIndex> Hinges() {
  std::vector<robot::JointIndex> hinges;
  for (int a = 0; a < Model().nu(); ++a) hinges.push_back(Model().actuated(a));
  return hinges;
}

IkTargets TargetsAtCurrentPose(Kinematics& kinematics, Side stance, bool double_support) {
  const RobotModel& model = Model();
  IkTargets targets;
  targets.double_support = double_support;
  targets.stance = stance;
  targets.com_position_W = kinematics.com_position_W();
  targets.torso_orientation_W = kinematics.site_pose(model.torso_site()).orientation_W();
  const FramePose swing = kinematics.site_pose(model.sole_site(robot::Other(stance)));
  targets.swing_position_W = swing.position_W;
  targets.swing_orientation_W = swing.orientation_W();
  return targets;
}

// What a closed-loop run observed.
struct RunStats {
  int ticks = 0;
  int failed_solves = 0;
  bool finite = true;
  double worst_position_limit_violation = 0.0;  // rad beyond [min, max] (0 when inside)
  double worst_velocity_ratio = 0.0;            // max |qdot_i| / vmax_i over actuated joints
  double worst_stance_step = 0.0;               // max per-tick change of a fixed sole (m or rad)
  double worst_stance_velocity = 0.0;           // max |J_fixed qdot_d| (first order: zero)
  double max_joint_speed = 0.0;                 // max |qdot_i| over hinges (rad/s)
  double stance_drift = 0.0;                    // change over the run (m or rad)
  double max_base_speed = 0.0;
  double min_swing_distance = std::numeric_limits<double>::infinity();
  // At the end of the run:
  double com_error = 0.0;
  double swing_position_error = 0.0;
  double swing_orientation_error = 0.0;
  double torso_orientation_error = 0.0;
  Eigen::VectorXd qpos;
};

// Runs the IK in closed loop on the kinematic model for `ticks` ticks from `qpos`, with fixed
// targets, and checks the per-tick invariants as it goes.
RunStats RunClosedLoop(const IkTargets& targets, Eigen::VectorXd qpos, int ticks,
                       const IkSettings& settings = Settings(),
                       Eigen::VectorXd qvel = Eigen::VectorXd()) {
  const RobotModel& model = Model();
  const mjModel& m = model.mj();
  Kinematics kinematics(model);
  QpInverseKinematics ik(model, settings);
  if (qvel.size() == 0) qvel = Eigen::VectorXd::Zero(model.nv());
  const std::vector<robot::JointIndex> hinges = Hinges();
  std::vector<int> fixed_sites = {model.sole_site(targets.stance)};
  if (targets.double_support) fixed_sites.push_back(model.sole_site(robot::Other(targets.stance)));
  const int swing_site = model.sole_site(robot::Other(targets.stance));

  kinematics.Update(qpos, qvel);
  std::vector<FramePose> initial_fixed;
  for (int site : fixed_sites) initial_fixed.push_back(kinematics.site_pose(site));
  std::vector<FramePose> previous_fixed = initial_fixed;

  RunStats stats;
  for (int tick = 0; tick < ticks; ++tick) {
    const IkResult& result = ik.Solve(kinematics, targets, qpos);
    ++stats.ticks;
    if (result.status != qp::QpStatus::kSolved) ++stats.failed_solves;
    const Eigen::VectorXd qdot = result.qvel_desired;
    if (!qdot.allFinite()) {
      stats.finite = false;
      break;
    }
    for (const robot::JointIndex& joint : hinges) {
      stats.worst_velocity_ratio =
          std::max(stats.worst_velocity_ratio,
                   std::abs(qdot(joint.dof_address)) / joint.velocity_limit_radps);
    }
    stats.max_base_speed = std::max(stats.max_base_speed, qdot.head<6>().norm());
    stats.max_joint_speed =
        std::max(stats.max_joint_speed, qdot.tail(model.nv() - 6).cwiseAbs().maxCoeff());
    for (int site : fixed_sites) {
      stats.worst_stance_velocity =
          std::max(stats.worst_stance_velocity,
                   (kinematics.site_jacobian_W(site) * qdot).cwiseAbs().maxCoeff());
    }
    mj_integratePos(&m, qpos.data(), qdot.data(), kDt);
    qvel = qdot;
    kinematics.Update(qpos, qvel);
    for (const robot::JointIndex& joint : hinges) {
      const double q = qpos(joint.qpos_address);
      stats.worst_position_limit_violation =
          std::max({stats.worst_position_limit_violation, joint.position_min_rad - q,
                    q - joint.position_max_rad});
    }
    for (std::size_t k = 0; k < fixed_sites.size(); ++k) {
      const FramePose pose = kinematics.site_pose(fixed_sites[k]);
      stats.worst_stance_step =
          std::max(stats.worst_stance_step, PoseChange(pose, previous_fixed[k]));
      stats.stance_drift = std::max(stats.stance_drift, PoseChange(pose, initial_fixed[k]));
      previous_fixed[k] = pose;
    }
    stats.min_swing_distance =
        std::min(stats.min_swing_distance,
                 (kinematics.site_pose(swing_site).position_W - targets.swing_position_W).norm());
  }
  stats.com_error = (kinematics.com_position_W() - targets.com_position_W).norm();
  const FramePose swing = kinematics.site_pose(swing_site);
  stats.swing_position_error = (swing.position_W - targets.swing_position_W).norm();
  stats.swing_orientation_error =
      AngleBetween(swing.rotation_W, targets.swing_orientation_W.toRotationMatrix());
  stats.torso_orientation_error = AngleBetween(kinematics.site_pose(model.torso_site()).rotation_W,
                                               targets.torso_orientation_W.toRotationMatrix());
  stats.qpos = qpos;
  return stats;
}

std::string Describe(const RunStats& s) {
  char text[768];
  std::snprintf(text, sizeof(text),
                "ticks %d, failed %d, com err %.3g m, swing err %.3g m / %.3g rad, torso err "
                "%.3g rad, limit violation %.3g rad, velocity ratio %.6f, max joint speed %.3g, "
                "stance step %.3g, |J_stance qdot| %.3g, stance drift %.3g, min swing distance "
                "%.4g m",
                s.ticks, s.failed_solves, s.com_error, s.swing_position_error,
                s.swing_orientation_error, s.torso_orientation_error,
                s.worst_position_limit_violation, s.worst_velocity_ratio, s.max_joint_speed,
                s.worst_stance_step, s.worst_stance_velocity, s.stance_drift, s.min_swing_distance);
  return text;
}

// The invariants every run must keep, reachable target or not. The per-tick stance step is
// first order zero (J_stance qdot_d = 0) plus the second-order term of the integration,
// ~ dt^2 |qdot|^2 / 2 times the chain's curvature: 1e-6 per tick holds up to about 1.4 rad/s of
// stance-leg joint speed, so runs that saturate the velocity limits check a bound scaled by
// the speed instead.
void ExpectInvariants(const RunStats& s, double max_stance_step = 1e-6,
                      double max_stance_drift = 1e-3) {
  EXPECT_TRUE(s.finite) << Describe(s);
  EXPECT_EQ(s.failed_solves, 0) << Describe(s);
  EXPECT_LE(s.worst_position_limit_violation, 1e-9) << Describe(s);
  EXPECT_LE(s.worst_velocity_ratio, 1.0 + 1e-6) << Describe(s);
  EXPECT_LT(s.worst_stance_velocity, 1e-8) << Describe(s);
  EXPECT_LT(s.worst_stance_step, max_stance_step) << Describe(s);
  EXPECT_LT(s.stance_drift, max_stance_drift) << Describe(s);
}

// Puts the floating base so that the sole `site` has the pose `pose` (hinges unchanged).
void PlaceBaseUnderSole(Eigen::VectorXd& qpos, int site, const FramePose& pose) {
  const RobotModel& model = Model();
  Kinematics kinematics(model);
  kinematics.Update(qpos, Eigen::VectorXd::Zero(model.nv()));
  const FramePose now = kinematics.site_pose(site);
  const Eigen::Matrix3d correction = pose.rotation_W * now.rotation_W.transpose();
  const Eigen::Vector3d base_position = qpos.head<3>();
  const Eigen::Quaterniond base_orientation(qpos(3), qpos(4), qpos(5), qpos(6));
  qpos.head<3>() = pose.position_W + correction * (base_position - now.position_W);
  const Eigen::Quaterniond corrected =
      (Eigen::Quaterniond(correction) * base_orientation).normalized();
  qpos.segment<4>(3) << corrected.w(), corrected.x(), corrected.y(), corrected.z();
}

// A target that is exactly reachable in single support with the passive stance ankle held (the
// measured ankle velocity is zero on the kinematic model, so the ankle cannot move): the stand
// pose with the stance hip and knee and the swing leg moved, the base re-placed so that the
// stance sole has not moved. Targets are the CoM, torso and swing-sole pose of that
// configuration: CoM about 3 cm lower and 2 cm sideways, swing sole about 15 cm ahead and up.
IkTargets ReachableSingleSupportTargets(Side stance) {
  const RobotModel& model = Model();
  const Side swing = robot::Other(stance);
  Kinematics kinematics(model);
  const Eigen::VectorXd stand = StandQpos();
  kinematics.Update(stand, Eigen::VectorXd::Zero(model.nv()));
  const FramePose stance_sole = kinematics.site_pose(model.sole_site(stance));

  Eigen::VectorXd q = stand;
  const double toward_stance = stance == Side::kLeft ? 1.0 : -1.0;
  auto add = [&](Side side, robot::LegJoint joint, double delta) {
    q(model.leg(side, joint).qpos_address) += delta;
  };
  add(stance, robot::kKnee, 0.40);
  add(stance, robot::kHipPitch, 0.30);
  add(stance, robot::kHipRoll, 0.25 * toward_stance);
  add(swing, robot::kHipPitch, 0.45);
  add(swing, robot::kKnee, 0.30);
  add(swing, robot::kFootMotorA, -0.20);
  add(swing, robot::kHipYaw, 0.05);
  PlaceBaseUnderSole(q, model.sole_site(stance), stance_sole);
  kinematics.Update(q, Eigen::VectorXd::Zero(model.nv()));
  return TargetsAtCurrentPose(kinematics, stance, false);
}

// The targets taken literally for single support: CoM 3 cm lower and 2 cm toward the
// stance foot, swing foot 15 cm forward and 5 cm up and slightly turned, torso held. With the
// stance ankle passive (and not moving on the kinematic model) the CoM cannot be placed in 3D
// with the torso held, so these are NOT all reachable in single support.
IkTargets LiteralTargets(Side stance, bool double_support) {
  const RobotModel& model = Model();
  Kinematics kinematics(model);
  kinematics.Update(StandQpos(), Eigen::VectorXd::Zero(model.nv()));
  IkTargets targets = TargetsAtCurrentPose(kinematics, stance, double_support);
  const double toward_stance = stance == Side::kLeft ? 1.0 : -1.0;
  targets.com_position_W += Eigen::Vector3d(0.0, 0.02 * toward_stance, -0.03);
  targets.swing_position_W += Eigen::Vector3d(0.15, 0.0, 0.05);
  targets.swing_orientation_W = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) *
                                targets.swing_orientation_W;
  return targets;
}

std::string SideLabel(const ::testing::TestParamInfo<Side>& info) {
  return std::string(info.param == Side::kLeft ? "Left" : "Right") + "Stance";
}

class SingleSupportTest : public ::testing::TestWithParam<Side> {};

TEST_P(SingleSupportTest, ReachesReachableCoMAndSwingFootTargets) {
  const IkTargets targets = ReachableSingleSupportTargets(GetParam());
  {
    // The target is what the test says it is.
    Kinematics kinematics(Model());
    kinematics.Update(StandQpos(), Eigen::VectorXd::Zero(Model().nv()));
    const Eigen::Vector3d com_shift = targets.com_position_W - kinematics.com_position_W();
    const Eigen::Vector3d swing_shift =
        targets.swing_position_W -
        kinematics.site_pose(Model().sole_site(robot::Other(GetParam()))).position_W;
    EXPECT_LT(com_shift.z(), -0.02) << com_shift.transpose();
    EXPECT_GT(std::abs(com_shift.y()), 0.01) << com_shift.transpose();
    EXPECT_GT(swing_shift.x(), 0.10) << swing_shift.transpose();
    EXPECT_GT(swing_shift.z(), 0.03) << swing_shift.transpose();
  }
  const RunStats s = RunClosedLoop(targets, StandQpos(), 5000);
  ExpectInvariants(s, 1e-6 * std::max(1.0, s.max_joint_speed * s.max_joint_speed / 2.0));
  EXPECT_LT(s.com_error, 1e-3) << Describe(s);
  EXPECT_LT(s.swing_position_error, 1e-3) << Describe(s);
  EXPECT_LT(s.swing_orientation_error, 0.01) << Describe(s);
  EXPECT_LT(s.torso_orientation_error, 0.01) << Describe(s);
}

// Documents the limitation above: the swing foot and the CoM height still converge, the CoM's
// horizontal position (weight 1 against the torso's 100) is what gives.
TEST_P(SingleSupportTest, LiteralTargetsReachSwingFootAndDegradeTheHorizontalCoM) {
  const IkTargets targets = LiteralTargets(GetParam(), false);
  const RunStats s = RunClosedLoop(targets, StandQpos(), 3000);
  ExpectInvariants(s, 1e-6 * std::max(1.0, s.max_joint_speed * s.max_joint_speed / 2.0));
  EXPECT_LT(s.swing_position_error, 1e-3) << Describe(s);
  EXPECT_LT(s.swing_orientation_error, 0.01) << Describe(s);
  EXPECT_LT(s.torso_orientation_error, 0.01) << Describe(s);
  EXPECT_LT(s.com_error, 0.2) << Describe(s);
}

TEST_P(SingleSupportTest, UnreachableSwingTargetDegradesGracefullyWithinLimits) {
  IkTargets targets = ReachableSingleSupportTargets(GetParam());
  targets.swing_position_W += Eigen::Vector3d(2.0, 0.0, 1.0);
  const RunStats s = RunClosedLoop(targets, StandQpos(), 3000);
  // At the joints' velocity limits (~11 rad/s) the integration's second-order term moves the
  // stance sole ~5e-5 per tick and nothing in the IK corrects accumulated drift (the stance
  // equality is J qdot = 0, with no position feedback): allow 5 mm over this violent run.
  ExpectInvariants(s, 1e-6 * std::max(1.0, s.max_joint_speed * s.max_joint_speed / 2.0), 5e-3);
  EXPECT_LT(s.max_base_speed, 20.0) << Describe(s);
  EXPECT_LT(s.swing_position_error, s.min_swing_distance + 1e-3) << Describe(s);
  EXPECT_GT(s.swing_position_error, 0.5) << Describe(s);  // it is unreachable indeed
  // Some joint was driven onto a limit: the bound was exercised, not just never approached.
  double closest_to_limit = std::numeric_limits<double>::infinity();
  for (const robot::JointIndex& joint : Hinges()) {
    const double q = s.qpos(joint.qpos_address);
    closest_to_limit =
        std::min({closest_to_limit, q - joint.position_min_rad, joint.position_max_rad - q});
  }
  EXPECT_LT(closest_to_limit, 1e-6) << Describe(s);
}

// Passive joints: with a nonzero measured velocity of the stance ankle, qdot_d of the ankle is
// exactly that velocity (an equality of the QP), tick after tick.
TEST_P(SingleSupportTest, PassiveStanceAnkleKeepsItsMeasuredVelocity) {
  const RobotModel& model = Model();
  const Side stance = GetParam();
  const int pitch = model.leg(stance, robot::kFootMotorA).dof_address;
  const int roll = model.leg(stance, robot::kFootMotorB).dof_address;
  Kinematics kinematics(model);
  QpInverseKinematics ik(model, Settings());
  const IkTargets targets = LiteralTargets(stance, false);
  Eigen::VectorXd qpos = StandQpos();
  Eigen::VectorXd qvel = Eigen::VectorXd::Zero(model.nv());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int tick = 0; tick < 200; ++tick) {
    qvel(pitch) = 0.3 * unit(rng);
    qvel(roll) = 0.2 * unit(rng);
    kinematics.Update(qpos, qvel);
    const IkResult& result = ik.Solve(kinematics, targets, qpos);
    ASSERT_EQ(result.status, qp::QpStatus::kSolved) << "tick " << tick;
    EXPECT_NEAR(result.qvel_desired(pitch), qvel(pitch), 1e-12) << "tick " << tick;
    EXPECT_NEAR(result.qvel_desired(roll), qvel(roll), 1e-12) << "tick " << tick;
    // The stance sole still does not move to first order.
    const Eigen::VectorXd sole_velocity =
        kinematics.site_jacobian_W(model.sole_site(stance)) * result.qvel_desired;
    EXPECT_LT(sole_velocity.cwiseAbs().maxCoeff(), 1e-8) << "tick " << tick;
    qvel = result.qvel_desired;
    mj_integratePos(&model.mj(), qpos.data(), qvel.data(), kDt);
  }
  // In double support the ankles are actuated: no such equality.
  IkTargets standing = targets;
  standing.double_support = true;
  qvel.setZero();
  qvel(pitch) = 0.3;
  kinematics.Update(StandQpos(), qvel);
  const IkResult& result = ik.Solve(kinematics, standing, StandQpos());
  ASSERT_EQ(result.status, qp::QpStatus::kSolved);
  EXPECT_GT(std::abs(result.qvel_desired(pitch) - 0.3), 1e-3);
}

// Arm swing moves the shoulder pitch posture targets: from the stand pose (where the posture
// task is at rest) the left shoulder's qdot_d takes the sign of arm_swing_rad, the right one's
// the opposite, at the posture gain times the offset when nothing else competes for the arms.
TEST_P(SingleSupportTest, ArmSwingMovesTheShouldersApart) {
  const RobotModel& model = Model();
  const Side stance = GetParam();
  const int left = model.arm(Side::kLeft, robot::kShoulderPitch).dof_address;
  const int right = model.arm(Side::kRight, robot::kShoulderPitch).dof_address;
  Kinematics kinematics(model);
  QpInverseKinematics ik(model, Settings());
  kinematics.Update(StandQpos(), Eigen::VectorXd::Zero(model.nv()));
  IkTargets targets = TargetsAtCurrentPose(kinematics, stance, false);
  const Eigen::VectorXd held = ik.Solve(kinematics, targets, StandQpos()).qvel_desired;
  EXPECT_NEAR(held(left), 0.0, 1e-6);
  EXPECT_NEAR(held(right), 0.0, 1e-6);
  for (double swing_rad : {0.2, -0.3}) {
    targets.arm_swing_rad = swing_rad;
    const IkResult& result = ik.Solve(kinematics, targets, StandQpos());
    ASSERT_EQ(result.status, qp::QpStatus::kSolved);
    const double expected = Settings().arm_posture.gain_per_s * swing_rad;
    EXPECT_NEAR(result.qvel_desired(left), expected, 0.05 * std::abs(expected)) << swing_rad;
    EXPECT_NEAR(result.qvel_desired(right), -expected, 0.05 * std::abs(expected)) << swing_rad;
  }
}

INSTANTIATE_TEST_SUITE_P(BothStances, SingleSupportTest,
                         ::testing::Values(Side::kLeft, Side::kRight), SideLabel);

TEST(DoubleSupportTest, ReachesCoMTargetWithBothFeetFixed) {
  for (Side stance : {Side::kLeft, Side::kRight}) {
    IkTargets targets = LiteralTargets(stance, true);
    const RunStats s = RunClosedLoop(targets, StandQpos(), 3000);
    ExpectInvariants(s);
    EXPECT_LT(s.com_error, 1e-3) << Describe(s);
    EXPECT_LT(s.torso_orientation_error, 0.01) << Describe(s);
  }
}

TEST(DoubleSupportTest, UnreachableCoMTargetDegradesGracefullyWithinLimits) {
  IkTargets targets = LiteralTargets(Side::kLeft, true);
  targets.com_position_W += Eigen::Vector3d(0.5, 0.5, -0.8);
  const RunStats s = RunClosedLoop(targets, StandQpos(), 3000);
  // Velocity-limited run: second-order drift of the fixed soles, as in the swing case above.
  ExpectInvariants(s, 1e-6 * std::max(1.0, s.max_joint_speed * s.max_joint_speed / 2.0), 5e-3);
  EXPECT_LT(s.max_base_speed, 20.0) << Describe(s);
}

// NaN anywhere in the targets: the QP sees NaN data and reports kInvalidInput; the IK returns
// the measured velocity (a safe hold), never NaN, and the next valid tick solves again.
TEST(QpIkFailureTest, NaNTargetGivesFailedStatusAndTheMeasuredVelocity) {
  const RobotModel& model = Model();
  Kinematics kinematics(model);
  QpInverseKinematics ik(model, Settings());
  Eigen::VectorXd qvel = Eigen::VectorXd::Zero(model.nv());
  for (int i = 0; i < model.nv(); ++i) qvel(i) = 0.01 * (i % 7 - 3);
  kinematics.Update(StandQpos(), qvel);
  for (bool double_support : {false, true}) {
    const IkTargets valid = LiteralTargets(Side::kLeft, double_support);
    std::vector<IkTargets> broken(5, valid);
    broken[0].com_position_W.x() = kNaN;
    broken[1].com_velocity_W.z() = kNaN;
    broken[2].torso_orientation_W.coeffs()(1) = kNaN;
    broken[3].torso_angular_velocity_W.y() = kNaN;
    broken[4].com_position_W.y() = std::numeric_limits<double>::infinity();
    if (!double_support) {
      broken.push_back(valid);
      broken.back().swing_position_W.z() = kNaN;
      broken.push_back(valid);
      broken.back().swing_orientation_W.coeffs()(3) = kNaN;
      broken.push_back(valid);
      broken.back().swing_velocity_W.x() = kNaN;
    }
    for (std::size_t k = 0; k < broken.size(); ++k) {
      const IkResult& result = ik.Solve(kinematics, broken[k], StandQpos());
      EXPECT_NE(result.status, qp::QpStatus::kSolved) << "case " << k;
      EXPECT_EQ(result.status, qp::QpStatus::kInvalidInput) << "case " << k;
      ASSERT_TRUE(result.qvel_desired.allFinite()) << "case " << k;
      EXPECT_EQ(result.qvel_desired, qvel) << "case " << k;
      const IkResult& recovered = ik.Solve(kinematics, valid, StandQpos());
      EXPECT_EQ(recovered.status, qp::QpStatus::kSolved) << "case " << k;
      EXPECT_TRUE(recovered.qvel_desired.allFinite()) << "case " << k;
    }
  }
}

TEST(QpIkAllocationTest, TheCounterSeesEveryAllocator) {
  const long before = HeapAllocations();
  ::operator delete(::operator new(16));
  EXPECT_GE(HeapAllocations() - before, 1);
  const long start = HeapAllocations();
  mjData* data = mj_makeData(&Model().mj());
  EXPECT_GE(HeapAllocations() - start, 1) << "MuJoCo's allocations are not counted";
  mj_deleteData(data);
#if LIPWALK_HEAP_COUNTER_SEES_MALLOC
  const long eigen_start = HeapAllocations();
  Eigen::VectorXd vector = Eigen::VectorXd::Zero(100);
  double* volatile published = vector.data();
  EXPECT_EQ(published[0], 0.0);
  EXPECT_GE(HeapAllocations() - eigen_start, 1) << "Eigen's allocations are not counted";
#endif
}

// After the first call (of each support mode), Solve() does not touch the heap: valid and
// failed solves, both supports, both stances, a raw Map as the reference configuration.
TEST(QpIkAllocationTest, SolveDoesNotAllocateAfterTheFirstCall) {
  const RobotModel& model = Model();
  Kinematics kinematics(model);
  QpInverseKinematics ik(model, Settings());
  const Eigen::VectorXd stand = StandQpos();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv());
  std::vector<IkTargets> targets = {LiteralTargets(Side::kLeft, false),
                                    LiteralTargets(Side::kRight, false),
                                    LiteralTargets(Side::kLeft, true)};
  IkTargets broken = targets[0];
  broken.com_position_W.x() = kNaN;
  targets.push_back(broken);
  std::vector<double> raw(stand.data(), stand.data() + model.nq());
  const Eigen::Map<const Eigen::VectorXd> mapped(raw.data(), model.nq());
  kinematics.Update(stand, zero);
  for (const IkTargets& t : targets) ik.Solve(kinematics, t, stand);  // the first calls

  Eigen::VectorXd qpos = stand;
  Eigen::VectorXd qvel = zero;
  double sink = 0.0;
  std::vector<long> in_update(targets.size(), 0);
  std::vector<long> in_solve(targets.size(), 0);
  for (int tick = 0; tick < 400; ++tick) {
    const std::size_t which = (tick / 50) % targets.size();
    const long start = HeapAllocations();
    kinematics.Update(qpos, qvel);
    const long updated = HeapAllocations();
    const IkResult& result = ik.Solve(kinematics, targets[which], qpos);
    in_solve[which] += HeapAllocations() - updated;
    in_update[which] += updated - start;
    sink += result.qvel_desired(7) + result.qp_iterations;
    if (result.status == qp::QpStatus::kSolved) qvel = result.qvel_desired;
    mj_integratePos(&model.mj(), qpos.data(), qvel.data(), kDt);
  }
  const long before = HeapAllocations();
  kinematics.Update(mapped, zero);
  sink += ik.Solve(kinematics, targets[0], mapped).qvel_desired(0);
  const long mapped_allocations = HeapAllocations() - before;
  const char* names[] = {"single support left", "single support right", "double support",
                         "NaN target"};
  for (std::size_t k = 0; k < targets.size(); ++k) {
    EXPECT_EQ(in_update[k], 0) << names[k] << ": allocations in Kinematics::Update, 100 ticks";
    EXPECT_EQ(in_solve[k], 0) << names[k] << ": allocations in Solve(), 100 ticks";
  }
  EXPECT_EQ(mapped_allocations, 0) << "with a Map as the reference configuration";
  EXPECT_TRUE(std::isfinite(sink));
}

// The generic solver with one of every task and constraint type (the loop closure included):
// after Finalize() and a first solve, neither solves nor target changes touch the heap.
TEST(QpIkAllocationTest, GenericSolverWithEveryTermTypeDoesNotAllocate) {
  const RobotModel& model = Model();
  IkTermCatalog catalog = EveryTaskAndConstraintType(model, kDt);
  IkSolver solver(model.nv());
  ComPositionTask* com = nullptr;
  FramePositionTask* sole = nullptr;
  for (const auto& task : catalog.tasks) {
    solver.AddTask(task.get());
    if (auto* c = dynamic_cast<ComPositionTask*>(task.get())) com = c;
    if (auto* p = dynamic_cast<FramePositionTask*>(task.get())) sole = p;
  }
  ASSERT_NE(com, nullptr);
  ASSERT_NE(sole, nullptr);
  for (const auto& constraint : catalog.constraints) solver.AddConstraint(constraint.get());
  solver.Finalize();
  Kinematics kinematics(model);
  Eigen::VectorXd qpos = StandQpos();
  Eigen::VectorXd qvel = Eigen::VectorXd::Zero(model.nv());
  kinematics.Update(qpos, qvel);
  const Eigen::Vector3d com0 = kinematics.com_position_W();
  const Eigen::Vector3d sole0 = kinematics.site_pose(sole->site()).position_W;
  solver.Solve(kinematics, qpos);  // the first call
  long allocations = 0;
  int solved = 0;
  for (int tick = 0; tick < 100; ++tick) {
    kinematics.Update(qpos, qvel);
    const long start = HeapAllocations();
    com->set_target(com0 + Eigen::Vector3d(0.0, 0.0, -1e-4 * tick), Eigen::Vector3d::Zero());
    sole->set_target(sole0 + Eigen::Vector3d(1e-3 * tick, 0.0, 0.0), Eigen::Vector3d::Zero());
    const qp::QpResult result = solver.Solve(kinematics, qpos);
    allocations += HeapAllocations() - start;
    if (result.status == qp::QpStatus::kSolved) {
      ++solved;
      qvel = solver.solution();
    }
    mj_integratePos(&model.mj(), qpos.data(), qvel.data(), kDt);
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(solved, 90);
}

// The returned qdot_d is the optimum of the QP that was built: it satisfies the KKT conditions
// (with the multipliers of a cold re-solve of last_problem()) and equals the cold re-solve.
TEST(QpIkOptimalityTest, SolutionSatisfiesKktAndMatchesAColdResolve) {
  const RobotModel& model = Model();
  const int nv = model.nv();
  Kinematics kinematics(model);
  QpInverseKinematics ik(model, Settings());
  std::mt19937_64 rng(2024);
  std::normal_distribution<double> normal(0.0, 1.0);
  int active_bounds_seen = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const bool double_support = trial % 3 == 2;
    const Side stance = trial % 2 == 0 ? Side::kLeft : Side::kRight;
    IkTargets targets = LiteralTargets(stance, double_support);
    Eigen::VectorXd qpos = StandQpos();
    for (int a = 0; a < model.nu(); ++a) {
      const robot::JointIndex& joint = model.actuated(a);
      qpos(joint.qpos_address) = std::clamp(qpos(joint.qpos_address) + 0.1 * normal(rng),
                                            joint.position_min_rad, joint.position_max_rad);
    }
    // Half the trials far from the target: velocity bounds become active.
    if (trial % 4 < 2) targets.swing_position_W += Eigen::Vector3d(0.4, 0.1, 0.3);
    if (trial % 4 == 1) targets.com_position_W.z() -= 0.2;
    Eigen::VectorXd qvel = 0.1 * Eigen::VectorXd::NullaryExpr(nv, [&] { return normal(rng); });
    kinematics.Update(qpos, qvel);
    const IkResult& result = ik.Solve(kinematics, targets, qpos);
    ASSERT_EQ(result.status, qp::QpStatus::kSolved) << "trial " << trial;
    const qp::DenseQpProblem& problem = ik.last_problem(double_support);
    // The QP is in the joint velocities (the base eliminated with the stance contact).
    const int n = problem.num_variables();
    ASSERT_EQ(n, nv - 6);
    const Eigen::VectorXd x = result.qvel_desired.tail(n);

    qp::DenseQpSolver cold(problem.num_variables(), problem.num_equalities(),
                           problem.num_inequalities());
    const qp::QpResult cold_result = cold.Solve(problem, qp::QpStart::kCold);
    ASSERT_EQ(cold_result.status, qp::QpStatus::kSolved) << "trial " << trial;
    EXPECT_LT((cold.solution() - x).cwiseAbs().maxCoeff(), 1e-7 * (1.0 + x.cwiseAbs().maxCoeff()))
        << "trial " << trial;

    // KKT at x with the cold solve's multipliers. H is symmetric from its lower triangle.
    const Eigen::MatrixXd hessian = problem.hessian.selfadjointView<Eigen::Lower>();
    const Eigen::VectorXd stationarity = hessian * x + problem.gradient +
                                         problem.eq_matrix.transpose() * cold.eq_multipliers() +
                                         cold.bound_multipliers();
    const double scale = 1.0 + problem.gradient.cwiseAbs().maxCoeff();
    EXPECT_LT(stationarity.cwiseAbs().maxCoeff(), 1e-6 * scale) << "trial " << trial;
    EXPECT_LT((problem.eq_matrix * x - problem.eq_rhs).cwiseAbs().maxCoeff(), 1e-9)
        << "trial " << trial;
    for (int i = 0; i < n; ++i) {
      const double y = cold.bound_multipliers()(i);
      const double width = 1e-7 * (1.0 + std::abs(x(i)));
      EXPECT_GE(x(i), problem.lower(i) - width) << "trial " << trial << " var " << i;
      EXPECT_LE(x(i), problem.upper(i) + width) << "trial " << trial << " var " << i;
      // Complementarity and sign: an upper side active >= 0, a lower side <= 0, else zero.
      if (y > 1e-9) {
        EXPECT_NEAR(x(i), problem.upper(i), width) << "trial " << trial << " var " << i;
        ++active_bounds_seen;
      } else if (y < -1e-9) {
        EXPECT_NEAR(x(i), problem.lower(i), width) << "trial " << trial << " var " << i;
        ++active_bounds_seen;
      }
    }
  }
  EXPECT_GT(active_bounds_seen, 0) << "no bound was active: the KKT check of bounds is vacuous";
}

}  // namespace
}  // namespace lipwalk::ik
