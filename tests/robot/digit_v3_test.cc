// models/digit_v3.xml against the facts sheet (/work/shared/notes/digit-v3-model-facts.md) and
// the stand keyframe's properties (mostly with the plain MuJoCo API), and what RobotModel and
// Kinematics make of it.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "common/data_dir.h"
#include "common/error.h"
#include "robot/digit_v3.h"
#include "robot/kinematics.h"
#include "robot/loop_closure.h"
#include "robot/robot_model.h"

namespace lipwalk::robot {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string ScenePath() { return (DataDir() / "models" / "scene_digit_v3.xml").string(); }

class DigitV3 : public ::testing::Test {
 protected:
  void SetUp() override {
    char error[1000] = "";
    m_ = mj_loadXML(ScenePath().c_str(), nullptr, error, sizeof(error));
    ASSERT_NE(m_, nullptr) << error;
    d_ = mj_makeData(m_);
  }
  void TearDown() override {
    if (d_) mj_deleteData(d_);
    if (m_) mj_deleteModel(m_);
  }
  int Joint(const std::string& name) const { return mj_name2id(m_, mjOBJ_JOINT, name.c_str()); }
  int Body(const std::string& name) const { return mj_name2id(m_, mjOBJ_BODY, name.c_str()); }
  void LoadStand() {
    const int key = mj_name2id(m_, mjOBJ_KEY, "stand");
    ASSERT_GE(key, 0);
    mju_copy(d_->qpos, m_->key_qpos + key * m_->nq, m_->nq);
    mj_forward(m_, d_);
  }
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

// The low-level API's motor order, with the facts sheet's gear, motor-side ctrl limit and motor
// no-load speed (rpm) per joint.
struct MotorFacts {
  const char* joint;
  double gear;
  double ctrl_max;
  double rpm;
};
std::vector<MotorFacts> LlapiMotors() {
  const MotorFacts leg[] = {{"hip-roll", 80, 1.4125, 3500},
                            {"hip-yaw", 50, 1.5835307242068533, 3500},
                            {"hip-pitch", 16, 13.557993638726353, 1300},
                            {"knee", 16, 14.457309387714753, 1300},
                            {"toe-a", 50, 0.8395188473154137, 5500},
                            {"toe-b", 50, 0.8395188473154137, 5500}};
  const MotorFacts arm[] = {{"shoulder-roll", 80, 1.4125, 3500},
                            {"shoulder-pitch", 80, 1.4125, 3500},
                            {"shoulder-yaw", 50, 1.5835307242068533, 3500},
                            {"elbow", 80, 1.4125, 3500}};
  static std::vector<std::string> names;  // keeps the c_str()s alive
  names.clear();
  names.reserve(20);
  std::vector<MotorFacts> out;
  for (const char* side : {"left", "right"})
    for (const MotorFacts& f : leg) {
      names.push_back(std::string(side) + "-leg/" + f.joint);
      out.push_back({nullptr, f.gear, f.ctrl_max, f.rpm});
    }
  for (const char* side : {"left", "right"})
    for (const MotorFacts& f : arm) {
      names.push_back(std::string(side) + "-arm/" + f.joint);
      out.push_back({nullptr, f.gear, f.ctrl_max, f.rpm});
    }
  for (size_t i = 0; i < out.size(); ++i) out[i].joint = names[i].c_str();
  return out;
}

TEST_F(DigitV3, SizesMatchThePublicModel) {
  // The public model's base is 3 slides + a ball (nq 61, nv 54, 40 joints); ours is one free
  // joint with the same qpos/qvel layout, so 37 joints.
  EXPECT_EQ(m_->nq, 61);
  EXPECT_EQ(m_->nv, 54);
  EXPECT_EQ(m_->nbody, 38);
  EXPECT_EQ(m_->njnt, 37);
  EXPECT_EQ(m_->neq, 6);
  EXPECT_EQ(m_->nu, 20);
  EXPECT_DOUBLE_EQ(m_->opt.timestep, 0.0005);
}

TEST_F(DigitV3, RobotModelFindsTheMotorsPassiveJointsSpringsAndClosures) {
  const RobotModel model = RobotModel::Load(ScenePath());
  EXPECT_EQ(model.kind(), RobotKind::kDigitV3);
  EXPECT_THROW(RobotModel::Load(ScenePath(), RobotKind::kDigitLike), InputError);
  // The low-level API's motor order is the model's actuator order (llapi facts, section 4).
  EXPECT_EQ(model.leg(Side::kLeft, kHipRoll).actuator_id, 0);
  EXPECT_EQ(model.leg(Side::kLeft, kFootMotorB).actuator_id, 5);
  EXPECT_EQ(model.leg(Side::kRight, kHipRoll).actuator_id, 6);
  EXPECT_EQ(model.arm(Side::kLeft, kShoulderRoll).actuator_id, 12);
  EXPECT_EQ(model.arm(Side::kRight, kElbow).actuator_id, 19);
  // Joint-side torque limit = gear x motor-side control range.
  const JointIndex& knee = model.leg(Side::kLeft, kKnee);
  EXPECT_DOUBLE_EQ(knee.gear, 16.0);
  EXPECT_NEAR(knee.torque_limit_Nm, 16.0 * 14.457309387714753, 1e-9);
  ASSERT_EQ(model.passive_joint_count(), 10);
  const char* const passive_names[10] = {
      "left-leg/shin",        "left-leg/tarsus",      "left-leg/toe-pitch", "left-leg/toe-roll",
      "left-leg/heel-spring", "right-leg/shin",       "right-leg/tarsus",   "right-leg/toe-pitch",
      "right-leg/toe-roll",   "right-leg/heel-spring"};
  for (int p = 0; p < 10; ++p) {
    EXPECT_STREQ(mj_id2name(&model.mj(), mjOBJ_JOINT, model.passive(p).joint_id), passive_names[p]);
  }
  ASSERT_EQ(model.springs().size(), 4u);  // shin and heel spring per leg
  for (const JointIndex& spring : model.springs()) EXPECT_GT(spring.stiffness_Nm_per_rad, 4000.0);
  EXPECT_EQ(model.closures().size(), 6u);
  EXPECT_EQ(model.rods().size(), 6u);
}

TEST_F(DigitV3, TotalMassMatchesTheSheet) {
  // 37 bodies given to 6 decimals: rounding adds up to at most 37 x 5e-7 = 2e-5 kg.
  double total_kg = 0;
  for (int b = 1; b < m_->nbody; ++b) total_kg += m_->body_mass[b];
  EXPECT_NEAR(total_kg, 47.925414, 2e-5);
  EXPECT_NEAR(m_->body_subtreemass[Body("left-leg/hip-roll")], 12.856789, 1e-5);
  EXPECT_NEAR(m_->body_subtreemass[Body("left-arm/shoulder-roll")], 3.591722, 1e-5);
}

TEST_F(DigitV3, RightSideIsTheMirrorOfTheLeft) {
  for (int b = 1; b < m_->nbody; ++b) {
    const std::string name = mj_id2name(m_, mjOBJ_BODY, b);
    if (name.rfind("left-", 0) != 0) continue;
    const int r = Body("right-" + name.substr(5));
    ASSERT_GE(r, 0) << name;
    EXPECT_DOUBLE_EQ(m_->body_mass[r], m_->body_mass[b]) << name;
    for (int k = 0; k < 3; ++k) {
      const double sign = k == 1 ? -1 : 1;
      EXPECT_NEAR(m_->body_pos[3 * r + k], sign * m_->body_pos[3 * b + k], 1e-12) << name;
      EXPECT_NEAR(m_->body_ipos[3 * r + k], sign * m_->body_ipos[3 * b + k], 1e-12) << name;
      EXPECT_NEAR(m_->body_inertia[3 * r + k], m_->body_inertia[3 * b + k], 1e-12) << name;
    }
  }
}

TEST_F(DigitV3, MotorsInLowLevelApiOrderWithTheSheetsGearsAndLimits) {
  const std::vector<MotorFacts> motors = LlapiMotors();
  ASSERT_EQ(m_->nu, static_cast<int>(motors.size()));
  for (int a = 0; a < m_->nu; ++a) {
    const MotorFacts& f = motors[a];
    EXPECT_STREQ(mj_id2name(m_, mjOBJ_ACTUATOR, a), f.joint) << a;
    EXPECT_EQ(m_->actuator_trnid[2 * a], Joint(f.joint)) << f.joint;
    EXPECT_DOUBLE_EQ(m_->actuator_gear[6 * a], f.gear) << f.joint;
    EXPECT_DOUBLE_EQ(m_->actuator_ctrlrange[2 * a], -f.ctrl_max) << f.joint;
    EXPECT_DOUBLE_EQ(m_->actuator_ctrlrange[2 * a + 1], f.ctrl_max) << f.joint;
    EXPECT_TRUE(m_->actuator_ctrllimited[a]) << f.joint;
    // Joint-side no-load speed in the custom numeric, as digit_like's velocity_limit:<joint>.
    const std::string key = std::string("velocity_limit:") + f.joint;
    const int n = mj_name2id(m_, mjOBJ_NUMERIC, key.c_str());
    ASSERT_GE(n, 0) << key;
    EXPECT_NEAR(m_->numeric_data[m_->numeric_adr[n]], f.rpm * 2 * kPi / 60 / f.gear, 1e-5) << key;
  }
}

TEST_F(DigitV3, SpringsAndPassiveJointsAsTheSheet) {
  for (const char* side : {"left", "right"}) {
    const std::string leg = std::string(side) + "-leg/";
    EXPECT_DOUBLE_EQ(m_->jnt_stiffness[Joint(leg + "shin")], 6000);
    EXPECT_FALSE(m_->jnt_limited[Joint(leg + "shin")]);
    EXPECT_DOUBLE_EQ(m_->jnt_stiffness[Joint(leg + "heel-spring")], 4375);
    EXPECT_NEAR(m_->jnt_range[2 * Joint(leg + "heel-spring") + 1], 6 * kPi / 180, 1e-12);
    EXPECT_DOUBLE_EQ(m_->dof_armature[m_->jnt_dofadr[Joint(leg + "knee")]], 0.1204731904);
    EXPECT_DOUBLE_EQ(m_->dof_frictionloss[m_->jnt_dofadr[Joint(leg + "hip-roll")]], 1);
    for (const char* ball : {"achilles-rod", "toe-a-rod", "toe-b-rod"})
      EXPECT_EQ(m_->jnt_type[Joint(leg + ball)], mjJNT_BALL) << ball;
  }
}

TEST_F(DigitV3, EveryClosureIsAConnectWithTheSheetsRodLength) {
  // Rod length = |body2's anchor| in the rod frame (the rod's ball joint is its body origin).
  const std::pair<const char*, double> rods[] = {
      {"achilles-rod", 0.501194}, {"toe-a-rod", 0.340095}, {"toe-b-rod", 0.288098}};
  for (const char* side : {"left", "right"})
    for (const auto& [rod, length_m] : rods) {
      const std::string name = std::string(side) + "-leg/" + rod;
      const int eq = mj_name2id(m_, mjOBJ_EQUALITY, name.c_str());
      ASSERT_GE(eq, 0) << name;
      EXPECT_EQ(m_->eq_type[eq], mjEQ_CONNECT);
      EXPECT_EQ(m_->eq_obj2id[eq], Body(name));
      const mjtNum* p2 = m_->eq_data + mjNEQDATA * eq + 3;
      EXPECT_NEAR(std::sqrt(p2[0] * p2[0] + p2[1] * p2[1] + p2[2] * p2[2]), length_m, 2e-6) << name;
    }
}

TEST_F(DigitV3, StandKeyframeClosesEveryLoopAndStandsOnTheFloor) {
  LoadStand();
  const std::vector<double> r = ConnectResiduals_m(m_, d_);
  ASSERT_EQ(r.size(), 18u);
  for (size_t i = 0; i < r.size(); i += 3)
    EXPECT_LT(std::hypot(r[i], r[i + 1], r[i + 2]), 1e-4) << "closure " << i / 3;
  // Feet on the floor: no corner below it, the soles within 1 mm of it.
  EXPECT_NEAR(LowestBoxCorner_m(m_, d_, DigitV3FootGeoms(m_)), 0.0, 1e-6);
  for (const char* site : {"left-foot-sole", "right-foot-sole"}) {
    const int s = mj_name2id(m_, mjOBJ_SITE, site);
    ASSERT_GE(s, 0) << site;
    EXPECT_NEAR(d_->site_xpos[3 * s + 2], 0.0, 1e-3) << site;
  }
  // Feet level (the foot box's z axis vertical), so the whole sole is down.
  for (int g : DigitV3FootGeoms(m_)) EXPECT_NEAR(d_->geom_xmat[9 * g + 8], 1.0, 1e-9);
  // The motors sit at the public nominal pose but the toe motors, which level the feet (the
  // nominal has them pitched 1.5 deg); the springs are at their nominal angles.
  const std::vector<double> nominal = DigitV3NominalQpos(m_);
  for (int a = 0; a < m_->nu; ++a) {
    const std::string name = mj_id2name(m_, mjOBJ_ACTUATOR, a);
    const int adr = m_->jnt_qposadr[m_->actuator_trnid[2 * a]];
    const bool toe = name.find("toe-") != std::string::npos;
    EXPECT_NEAR(d_->qpos[adr], nominal[adr], toe ? 0.05 : 1e-8) << name;
  }
  for (const char* spring :
       {"left-leg/shin", "left-leg/heel-spring", "right-leg/shin", "right-leg/heel-spring"}) {
    const int adr = m_->jnt_qposadr[Joint(spring)];
    EXPECT_NEAR(d_->qpos[adr], nominal[adr], 1e-8) << spring;
  }
}

TEST_F(DigitV3, StandSolveReproducesTheKeyframe) {
  // The keyframe in the scene is the solve's output (written with 9 significant digits).
  const StandSolve solve = SolveDigitV3Stand(m_);
  EXPECT_TRUE(solve.closure.converged);
  LoadStand();
  for (int i = 0; i < m_->nq; ++i) EXPECT_NEAR(d_->qpos[i], solve.qpos[i], 1e-8) << i;
  // Without levelling, only the passive joints move and the residual still closes.
  const StandSolve nominal_toes = SolveDigitV3Stand(m_, false);
  EXPECT_TRUE(nominal_toes.closure.converged);
  EXPECT_DOUBLE_EQ(nominal_toes.max_toe_motor_change_rad, 0.0);
}

TEST_F(DigitV3, ClosureSolveRecoversFromPerturbedPassiveJoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.05, 0.05);
  const std::vector<double> nominal = DigitV3NominalQpos(m_);
  mju_copy(d_->qpos, nominal.data(), m_->nq);
  const std::vector<int> passive = PassiveDofs(m_);
  std::vector<mjtNum> qvel(m_->nv, 0.0);
  for (int v : passive) qvel[v] = noise(rng);
  mj_integratePos(m_, d_->qpos, qvel.data(), 1.0);
  const double before = MaxConnectResidual_m(m_, d_);
  const ClosureSolveResult result = SolveConnectClosures(m_, d_, passive);
  EXPECT_GT(before, 1e-3);
  EXPECT_TRUE(result.converged);
  EXPECT_LT(result.final_residual_m, 1e-9);
  EXPECT_LT(MaxConnectResidual_m(m_, d_), 1e-9);
  for (int a = 0; a < m_->nu; ++a) {
    const int adr = m_->jnt_qposadr[m_->actuator_trnid[2 * a]];
    EXPECT_DOUBLE_EQ(d_->qpos[adr], nominal[adr]);
  }
}

TEST_F(DigitV3, AchillesLoopMakesTheTarsusFollowTheKnee) {
  // Sheet: with shin and heel spring held, d tarsus / d knee = -1.000 at the nominal pose.
  // Finite difference through the closure solve over the remaining passive dofs.
  std::vector<int> dofs;
  const int shin = m_->jnt_dofadr[Joint("left-leg/shin")];
  const int heel = m_->jnt_dofadr[Joint("left-leg/heel-spring")];
  for (int v : PassiveDofs(m_))
    if (v != shin && v != heel) dofs.push_back(v);
  const int knee = m_->jnt_qposadr[Joint("left-leg/knee")];
  const int tarsus = m_->jnt_qposadr[Joint("left-leg/tarsus")];
  const std::vector<double> nominal = DigitV3NominalQpos(m_);
  double tarsus_at[2];
  const double h = 1e-3;
  for (int i = 0; i < 2; ++i) {
    mju_copy(d_->qpos, nominal.data(), m_->nq);
    d_->qpos[knee] += (i == 0 ? -h : h);
    ASSERT_TRUE(SolveConnectClosures(m_, d_, dofs).converged);
    tarsus_at[i] = d_->qpos[tarsus];
  }
  EXPECT_NEAR((tarsus_at[1] - tarsus_at[0]) / (2 * h), -1.000, 0.005);
}

TEST_F(DigitV3, PdHoldOfTheStandSettlesForOneSecond) {
  LoadStand();
  std::vector<double> kp, kd;
  DigitV3HoldGains(m_, &kp, &kd);
  const HoldReport hold = SimulatePdHold(m_, d_, kp, kd, 1.0, DigitV3FootGeoms(m_));
  std::printf(
      "PD hold 1 s: base drop %.4f m, closures max %.3f mm final %.3f mm, foot slip %.2f mm,"
      " peak torque %.0f %% of limit\n",
      hold.base_drop_m, 1e3 * hold.max_closure_residual_m, 1e3 * hold.final_closure_residual_m,
      1e3 * hold.max_foot_slip_m, 100 * hold.max_torque_fraction);
  EXPECT_FALSE(hold.fell);
  // The springs take the load (the public model settles 27 mm lower); rows are soft (~0.2 mm).
  EXPECT_LT(hold.base_drop_m, 0.05);
  EXPECT_LT(hold.max_closure_residual_m, 1e-3);
  EXPECT_LT(hold.max_foot_slip_m, 5e-3);
}

TEST_F(DigitV3, StepTimeIsMeasured) {
  LoadStand();
  std::vector<double> us;
  us.reserve(2000);
  for (int i = 0; i < 2000; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    mj_step(m_, d_);
    us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(us.begin(), us.begin() + 1000, us.end());
  const double median_us = us[1000];
  std::printf("mj_step median %.1f us over 2000 steps (public model: 73-97 us)\n", median_us);
  RecordProperty("mj_step_median_us", std::to_string(median_us));
  EXPECT_GT(median_us, 0.0);
  EXPECT_LT(median_us, 5000.0);  // only a sanity bound: the machine is shared
}

// models/scene_terrain_digit_v3.xml carries a copy of the stand keyframe: the same numbers, and
// the same robot (so that a re-solved keyframe is copied there too).
TEST_F(DigitV3, TheTerrainSceneStandsTheSameKeyframe) {
  char error[1000] = "";
  const std::string terrain_path = (DataDir() / "models" / "scene_terrain_digit_v3.xml").string();
  mjModel* terrain = mj_loadXML(terrain_path.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(terrain, nullptr) << error;
  EXPECT_EQ(terrain->nq, m_->nq);
  EXPECT_EQ(terrain->nu, m_->nu);
  EXPECT_EQ(terrain->neq, m_->neq);
  EXPECT_EQ(terrain->opt.timestep, m_->opt.timestep);
  const int key = mj_name2id(m_, mjOBJ_KEY, "stand");
  const int terrain_key = mj_name2id(terrain, mjOBJ_KEY, "stand");
  ASSERT_GE(key, 0);
  ASSERT_GE(terrain_key, 0);
  for (int i = 0; i < m_->nq; ++i) {
    EXPECT_EQ(terrain->key_qpos[terrain_key * terrain->nq + i], m_->key_qpos[key * m_->nq + i])
        << "qpos[" << i << "]";
  }
  EXPECT_GE(mj_name2id(terrain, mjOBJ_GEOM, "terrain"), 0);
  EXPECT_GE(mj_name2id(terrain, mjOBJ_GEOM, "terrain_level"), 0);
  EXPECT_GE(mj_name2id(terrain, mjOBJ_GEOM, "terrain_shape"), 0);
  mj_deleteModel(terrain);
}

TEST(DigitV3Keyframe, WriteNeedsTheMarkersAndRoundTrips) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("lipwalk_digit_v3_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "scene.xml").string();
  std::ofstream(path) << "<a>\n  <!-- stand:begin -->\n  <!-- stand:end -->\n</a>\n";
  WriteStandKeyframe(path, {0.5, 1.25});
  WriteStandKeyframe(path, {0.5, 1.25});  // idempotent: the old key is replaced
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text,
            "<a>\n  <!-- stand:begin -->\n  <key name=\"stand\" qpos=\"0.5 1.25\"/>\n  <!-- "
            "stand:end -->\n</a>\n");
  std::ofstream(path) << "<a/>\n";
  EXPECT_THROW(WriteStandKeyframe(path, {0.0}), InputError);
  std::filesystem::remove_all(dir);
}

TEST_F(DigitV3, RodsPlacedFromTheClosuresCloseEveryLoop) {
  // Loop-consistent poses away from the stand (knees and toe motors moved, closures solved over
  // the passive dofs), then the rods forgotten (identity balls, as an unmeasured robot has them):
  // placing them must close every loop again.
  const RobotModel model = RobotModel::Load(ScenePath());
  Kinematics kinematics(model);
  RobotData data(model);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> offset(-0.15, 0.15);
  std::vector<int> dofs = PassiveDofs(&model.mj());
  // The springs stay at their value: the solve moves tarsus, toe pitch/roll and the rods.
  dofs.erase(std::remove_if(dofs.begin(), dofs.end(),
                            [&](int v) {
                              for (const JointIndex& s : model.springs())
                                if (s.dof_address == v) return true;
                              return false;
                            }),
             dofs.end());
  for (int trial = 0; trial < 5; ++trial) {
    data.ResetToStand(model);
    mjData& d = data.mj();
    for (Side side : {Side::kLeft, Side::kRight}) {
      for (LegJoint j : {kKnee, kFootMotorA, kFootMotorB}) {
        d.qpos[model.leg(side, j).qpos_address] += offset(rng);
      }
    }
    const ClosureSolveResult solve = SolveConnectClosures(&model.mj(), &d, dofs);
    ASSERT_TRUE(solve.converged) << "trial " << trial;
    Eigen::VectorXd qpos = Eigen::Map<const Eigen::VectorXd>(d.qpos, model.nq());
    const Eigen::VectorXd qvel = Eigen::VectorXd::Zero(model.nv());
    for (const Rod& rod : model.rods()) {
      qpos.segment<4>(rod.qpos_address) << 1, 0, 0, 0;
    }
    kinematics.Update(qpos, qvel);
    RobotData check(model);
    Eigen::Map<Eigen::VectorXd>(check.mj().qpos, model.nq()) = qpos;
    EXPECT_GT(MaxConnectResidual_m(&model.mj(), &check.mj()), 0.01) << "trial " << trial;
    kinematics.UpdatePlacingRods(qpos, qvel);
    Eigen::Map<Eigen::VectorXd>(check.mj().qpos, model.nq()) = kinematics.qpos();
    EXPECT_LT(MaxConnectResidual_m(&model.mj(), &check.mj()), 1e-9) << "trial " << trial;
    // The whole-body CoM is that of the solved pose to within the rods' spin: a rod's CoM off its
    // axis (the sheet's toe rods: 0.4-0.7 mm at the far end) moves by at most twice its distance.
    Eigen::Map<Eigen::VectorXd>(check.mj().qpos, model.nq()) =
        Eigen::Map<const Eigen::VectorXd>(d.qpos, model.nq());
    mj_forward(&model.mj(), &check.mj());
    const Eigen::Vector3d com_solved(check.mj().subtree_com[3], check.mj().subtree_com[4],
                                     check.mj().subtree_com[5]);
    double spin_bound_m = 1e-12;
    for (const Rod& rod : model.rods()) {
      const LoopClosure& c = model.closures()[rod.closure];
      const Eigen::Vector3d axis = Eigen::Vector3d(c.anchor2_B[0], c.anchor2_B[1], c.anchor2_B[2]);
      const Eigen::Vector3d com(model.mj().body_ipos + 3 * rod.body_id);
      const double off_axis_m = (com - com.dot(axis.normalized()) * axis.normalized()).norm();
      spin_bound_m += 2.0 * off_axis_m * model.mj().body_mass[rod.body_id] / model.total_mass_kg();
    }
    EXPECT_LT((kinematics.com_position_W() - com_solved).norm(), spin_bound_m) << "trial " << trial;
  }
}

}  // namespace
}  // namespace lipwalk::robot
