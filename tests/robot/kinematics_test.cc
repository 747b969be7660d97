#include "robot/kinematics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "robot/robot_model.h"

// The heap-allocation counter: operator new, MuJoCo's mju_malloc and (outside the sanitizers)
// malloc itself, where Eigen's dynamic matrices allocate. Defined once for this executable here.
#include "../common/heap_counter.h"
#include "../common/mujoco_heap_hook.h"

namespace lipwalk::robot {
namespace {

using test_support::HeapAllocations;

using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

const RobotModel& Model() {
  static const RobotModel model = RobotModel::Load(RobotModel::DefaultScenePath());
  return model;
}

// A random state: base anywhere near the origin with a uniformly random orientation, every hinge
// uniformly inside its range, every velocity in [-2, 2] (rad/s or m/s).
struct State {
  Eigen::VectorXd qpos;
  Eigen::VectorXd qvel;
};

State RandomState(const mjModel& m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  State state{Eigen::VectorXd::Zero(m.nq), Eigen::VectorXd::Zero(m.nv)};
  for (int j = 0; j < m.njnt; ++j) {
    const int adr = m.jnt_qposadr[j];
    if (m.jnt_type[j] == mjJNT_FREE) {
      state.qpos.segment<3>(adr) = Eigen::Vector3d(unit(rng), unit(rng), 1.0 + 0.5 * unit(rng));
      Eigen::Vector4d quaternion(normal(rng), normal(rng), normal(rng), normal(rng));
      state.qpos.segment<4>(adr + 3) = quaternion.normalized();
    } else {
      const double low = m.jnt_range[2 * j];
      const double high = m.jnt_range[2 * j + 1];
      state.qpos[adr] = low + (high - low) * 0.5 * (unit(rng) + 1.0);
    }
  }
  for (int i = 0; i < m.nv; ++i) state.qvel[i] = 2.0 * unit(rng);
  return state;
}

State StandState(const RobotModel& model) {
  const mjModel& m = model.mj();
  State state{Eigen::Map<const Eigen::VectorXd>(m.key_qpos + m.nq * model.stand_key(), m.nq),
              Eigen::VectorXd::Zero(m.nv)};
  return state;
}

// The test configurations: the standing key and random ones (seeded: failures reproduce).
std::vector<State> TestStates(int random_count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<State> states = {StandState(Model())};
  for (int k = 0; k < random_count; ++k) states.push_back(RandomState(Model().mj(), rng));
  return states;
}

// q (+) dq: MuJoCo's integration on the configuration manifold (quaternion exponential for the
// free joint's orientation, with dq's angular part in the body frame, as in qvel).
Eigen::VectorXd Integrate(const mjModel& m, const Eigen::VectorXd& qpos,
                          const Eigen::VectorXd& direction, double step) {
  Eigen::VectorXd result = qpos;
  mj_integratePos(&m, result.data(), direction.data(), step);
  return result;
}

Eigen::Vector3d RotationVector(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd angle_axis(rotation);
  return angle_axis.angle() * angle_axis.axis();
}

struct Snapshot {
  Eigen::Vector3d com_W;
  std::vector<FramePose> sites;
};

Snapshot Take(Kinematics& kinematics, const std::vector<int>& sites, const Eigen::VectorXd& qpos,
              const Eigen::VectorXd& qvel) {
  kinematics.Update(qpos, qvel);
  Snapshot snapshot{kinematics.com_position_W(), {}};
  for (int site : sites) snapshot.sites.push_back(kinematics.site_pose(site));
  return snapshot;
}

// The frames whose Jacobians the IK uses.
std::vector<int> IkSites() {
  return {Model().sole_site(Side::kLeft), Model().sole_site(Side::kRight), Model().torso_site()};
}

TEST(KinematicsTest, JacobiansMatchFiniteDifferencesOnTheConfigurationManifold) {
  const RobotModel& model = Model();
  const mjModel& m = model.mj();
  Kinematics kinematics(model);
  const std::vector<int> sites = IkSites();
  const double h = 1e-6;
  // Central differences: truncation O(h^2) ~ 1e-12, rounding ~ 1e-16 / h ~ 1e-10.
  const double tolerance = 1e-7;
  for (const State& state : TestStates(8, 20240601)) {
    kinematics.Update(state.qpos, state.qvel);
    const Jacobian3 com_jacobian = kinematics.com_jacobian_W();
    std::vector<Jacobian6> site_jacobians;
    for (int site : sites) site_jacobians.push_back(kinematics.site_jacobian_W(site));

    for (int i = 0; i < m.nv; ++i) {
      const Eigen::VectorXd direction = Eigen::VectorXd::Unit(m.nv, i);
      const Snapshot plus =
          Take(kinematics, sites, Integrate(m, state.qpos, direction, h), state.qvel);
      const Snapshot minus =
          Take(kinematics, sites, Integrate(m, state.qpos, direction, -h), state.qvel);
      const Eigen::Vector3d com_fd = (plus.com_W - minus.com_W) / (2 * h);
      EXPECT_LT((com_jacobian.col(i) - com_fd).cwiseAbs().maxCoeff(), tolerance) << "dof " << i;
      for (std::size_t k = 0; k < sites.size(); ++k) {
        const std::string label =
            std::string(mj_id2name(&m, mjOBJ_SITE, sites[k])) + ", dof " + std::to_string(i);
        const Eigen::Vector3d linear_fd =
            (plus.sites[k].position_W - minus.sites[k].position_W) / (2 * h);
        // R(q+) R(q-)^T = exp(2h [w]) for the world-frame angular velocity w of the frame.
        const Eigen::Vector3d angular_fd =
            RotationVector(plus.sites[k].rotation_W * minus.sites[k].rotation_W.transpose()) /
            (2 * h);
        const Jacobian6& jacobian = site_jacobians[k];
        EXPECT_LT((jacobian.col(i).head<3>() - linear_fd).cwiseAbs().maxCoeff(), tolerance)
            << label;
        EXPECT_LT((jacobian.col(i).tail<3>() - angular_fd).cwiseAbs().maxCoeff(), tolerance)
            << label;
      }
    }
  }
}

TEST(KinematicsTest, VelocitiesMatchFiniteDifferencesAlongQvel) {
  const RobotModel& model = Model();
  const mjModel& m = model.mj();
  Kinematics kinematics(model);
  const std::vector<int> sites = IkSites();
  const double h = 1e-6;
  for (const State& state : TestStates(5, 77)) {
    kinematics.Update(state.qpos, state.qvel);
    const Eigen::Vector3d com_velocity = kinematics.com_velocity_W();
    std::vector<Eigen::Vector3d> site_velocities;
    for (int site : sites) site_velocities.push_back(kinematics.site_linear_velocity_W(site));
    const Snapshot plus =
        Take(kinematics, sites, Integrate(m, state.qpos, state.qvel, h), state.qvel);
    const Snapshot minus =
        Take(kinematics, sites, Integrate(m, state.qpos, state.qvel, -h), state.qvel);
    EXPECT_LT((com_velocity - (plus.com_W - minus.com_W) / (2 * h)).norm(), 1e-6);
    for (std::size_t k = 0; k < sites.size(); ++k) {
      const Eigen::Vector3d fd = (plus.sites[k].position_W - minus.sites[k].position_W) / (2 * h);
      EXPECT_LT((site_velocities[k] - fd).norm(), 1e-6) << "site " << sites[k];
    }
  }
}

TEST(KinematicsTest, AngularMomentumAboutAPointIsTheSumOverBodies) {
  const RobotModel& model = Model();
  const mjModel& m = model.mj();
  Kinematics kinematics(model);
  RobotData reference(model);
  mjData& d = reference.mj();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Jacobian3 jacp(3, m.nv);
  Jacobian3 jacr(3, m.nv);
  for (const State& state : TestStates(6, 99)) {
    kinematics.Update(state.qpos, state.qvel);
    Eigen::Map<Eigen::VectorXd>(d.qpos, m.nq) = state.qpos;
    Eigen::Map<Eigen::VectorXd>(d.qvel, m.nv) = state.qvel;
    mj_forward(&m, &d);
    const Eigen::Vector3d random_point(unit(rng), unit(rng), unit(rng));
    for (const Eigen::Vector3d& point_W :
         {Eigen::Vector3d::Zero().eval(), kinematics.com_position_W(), random_point}) {
      // Brute force: every body's linear momentum moment about the point plus its spin,
      // m_b (c_b - p) x v_b + I_b w_b, with v_b, w_b from the body's CoM Jacobian.
      Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
      Eigen::Vector3d linear = Eigen::Vector3d::Zero();
      for (int b = 1; b < m.nbody; ++b) {
        mj_jacBodyCom(&m, &d, jacp.data(), jacr.data(), b);
        const Eigen::Vector3d v_W = jacp * state.qvel;
        const Eigen::Vector3d w_W = jacr * state.qvel;
        const Eigen::Map<const Eigen::Vector3d> c_W(d.xipos + 3 * b);
        const Eigen::Map<const RowMajor3> principal_W(d.ximat + 9 * b);
        const Eigen::Map<const Eigen::Vector3d> inertia(m.body_inertia + 3 * b);
        const Eigen::Matrix3d inertia_W =
            principal_W * inertia.asDiagonal() * principal_W.transpose();
        momentum += m.body_mass[b] * (c_W - point_W).cross(v_W) + inertia_W * w_W;
        linear += m.body_mass[b] * v_W;
      }
      const Eigen::Vector3d computed = kinematics.angular_momentum_about_W(point_W);
      EXPECT_LT((computed - momentum).norm(), 1e-9 * std::max(1.0, momentum.norm()))
          << "computed " << computed.transpose() << ", brute force " << momentum.transpose();
      EXPECT_LT((kinematics.com_velocity_W() - linear / model.total_mass_kg()).norm(), 1e-10);
    }
  }
}

// The oracle: MuJoCo's own inverse dynamics on a separate mjData brought to the same state by
// mj_forward, and the equation of motion M(q) qacc + qfrc_bias(q, qvel) from that mjData's mass
// matrix (armature included) and bias force.
TEST(KinematicsTest, InverseDynamicsMatchesMujocoAndTheEquationOfMotion) {
  const RobotModel& model = Model();
  const mjModel& m = model.mj();
  Kinematics kinematics(model);
  RobotData reference(model);
  mjData& d = reference.mj();
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd mass_times_qacc(m.nv);
  Eigen::VectorXd rne(m.nv);
  for (const State& state : TestStates(8, 4321)) {
    Eigen::VectorXd qacc(m.nv);
    for (int i = 0; i < m.nv; ++i) qacc[i] = 20.0 * unit(rng);
    kinematics.Update(state.qpos, state.qvel);
    const Eigen::VectorXd computed = kinematics.InverseDynamics(qacc);
    const Eigen::VectorXd with_armature =
        kinematics.InverseDynamics(qacc, Kinematics::Armature::kWithArmature);

    Eigen::Map<Eigen::VectorXd>(d.qpos, m.nq) = state.qpos;
    Eigen::Map<Eigen::VectorXd>(d.qvel, m.nv) = state.qvel;
    mj_forward(&m, &d);
    Eigen::Map<Eigen::VectorXd>(d.qacc, m.nv) = qacc;
    mj_rne(&m, &d, 1, rne.data());
    mj_mulM(&m, &d, mass_times_qacc.data(), qacc.data());
    const Eigen::VectorXd equation_of_motion =
        mass_times_qacc + Eigen::Map<const Eigen::VectorXd>(d.qfrc_bias, m.nv);

    const double scale = std::max(1.0, rne.cwiseAbs().maxCoeff());
    EXPECT_LT((computed - rne).cwiseAbs().maxCoeff(), 1e-12 * scale);
    EXPECT_LT((with_armature - equation_of_motion).cwiseAbs().maxCoeff(), 1e-10 * scale)
        << "computed " << with_armature.transpose() << "\nM qacc + bias "
        << equation_of_motion.transpose();
    // The rigid-body force lacks exactly the rotor inertia on the diagonal.
    const Eigen::VectorXd armature_force =
        Eigen::Map<const Eigen::VectorXd>(m.dof_armature, m.nv).cwiseProduct(qacc);
    EXPECT_LT((with_armature - computed - armature_force).cwiseAbs().maxCoeff(), 1e-12 * scale);
    // Linear in qacc: the zero-acceleration force is the bias alone.
    const Eigen::VectorXd bias = kinematics.InverseDynamics(Eigen::VectorXd::Zero(m.nv));
    EXPECT_LT((bias - Eigen::Map<const Eigen::VectorXd>(d.qfrc_bias, m.nv)).cwiseAbs().maxCoeff(),
              1e-10 * scale);
  }
}

// What lets the controller drop its second mjData without changing a bit: the result is exactly
// mj_rne's on a separate mjData given the same state and the same three kinematics passes.
TEST(KinematicsTest, InverseDynamicsIsBitForBitMujocosOnASeparateMjData) {
  const RobotModel& model = Model();
  const mjModel& m = model.mj();
  Kinematics kinematics(model);
  RobotData separate(model);
  mjData& d = separate.mj();
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd rne(m.nv);
  for (const State& state : TestStates(8, 4322)) {
    Eigen::VectorXd qacc(m.nv);
    for (int i = 0; i < m.nv; ++i) qacc[i] = 20.0 * unit(rng);
    kinematics.Update(state.qpos, state.qvel);
    // Queries in between must not disturb what mj_rne reads.
    kinematics.com_jacobian_W();
    kinematics.site_jacobian_W(Model().torso_site());
    const Eigen::VectorXd computed = kinematics.InverseDynamics(qacc);
    Eigen::Map<Eigen::VectorXd>(d.qpos, m.nq) = state.qpos;
    Eigen::Map<Eigen::VectorXd>(d.qvel, m.nv) = state.qvel;
    Eigen::Map<Eigen::VectorXd>(d.qacc, m.nv) = qacc;
    mj_kinematics(&m, &d);
    mj_comPos(&m, &d);
    mj_comVel(&m, &d);
    mj_rne(&m, &d, 1, rne.data());
    for (int i = 0; i < m.nv; ++i) EXPECT_EQ(computed[i], rne[i]) << "dof " << i;
  }
}

// The mass matrix read off the inverse dynamics: its column i is the change of the force
// per unit qacc_i, and it must be symmetric positive definite.
TEST(KinematicsTest, InverseDynamicsIsAffineInQaccWithASymmetricMassMatrix) {
  const RobotModel& model = Model();
  const int nv = model.nv();
  Kinematics kinematics(model);
  for (const State& state : TestStates(3, 555)) {
    kinematics.Update(state.qpos, state.qvel);
    const Eigen::VectorXd bias = kinematics.InverseDynamics(Eigen::VectorXd::Zero(nv));
    Eigen::MatrixXd mass(nv, nv);
    for (int i = 0; i < nv; ++i) {
      mass.col(i) = kinematics.InverseDynamics(Eigen::VectorXd::Unit(nv, i)) - bias;
    }
    const double scale = mass.cwiseAbs().maxCoeff();
    EXPECT_LT((mass - mass.transpose()).cwiseAbs().maxCoeff(), 1e-10 * scale);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 * (mass + mass.transpose()));
    EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
  }
}

// The cached Jacobians belong to the state of the last Update(): after a new one, each query
// gives what a fresh Kinematics computes at that state, and every site keeps its own.
TEST(KinematicsTest, CachedJacobiansFollowTheLastUpdate) {
  const RobotModel& model = Model();
  Kinematics kinematics(model);
  const std::vector<int> sites = IkSites();
  for (const State& state : TestStates(3, 808)) {
    Kinematics fresh(model);
    fresh.Update(state.qpos, state.qvel);
    kinematics.Update(state.qpos, state.qvel);
    const Jacobian6& first = kinematics.site_jacobian_W(sites[0]);
    const Jacobian6& second = kinematics.site_jacobian_W(sites[1]);
    EXPECT_EQ(first, fresh.site_jacobian_W(sites[0]));
    EXPECT_EQ(second, fresh.site_jacobian_W(sites[1]));
    EXPECT_EQ(kinematics.com_jacobian_W(), fresh.com_jacobian_W());
    EXPECT_NE(first, second);
  }
}

TEST(QuaternionErrorTest, IsZeroAtEqualOrientationsWhicheverSign) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
    q.normalize();
    Eigen::Quaterniond negated = q;
    negated.coeffs() = -q.coeffs();
    EXPECT_LT(QuaternionError(q, q).norm(), 1e-15);
    EXPECT_LT(QuaternionError(q, negated).norm(), 1e-15);
    EXPECT_LT(QuaternionError(negated, q).norm(), 1e-15);
  }
}

// current = Rot(delta, axis in W) * desired  =>  e = sin(delta / 2) axis, ~ delta / 2 axis.
TEST(QuaternionErrorTest, IsHalfTheRotationVectorFromDesiredToCurrent) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Quaterniond desired(normal(rng), normal(rng), normal(rng), normal(rng));
    desired.normalize();
    const Eigen::Vector3d axis =
        Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    for (double delta : {1e-4, -1e-3, 0.01, 0.5, -2.0, 3.0}) {
      const Eigen::Quaterniond current = Eigen::AngleAxisd(delta, axis) * desired;
      const Eigen::Vector3d error = QuaternionError(current, desired);
      EXPECT_LT((error - std::sin(0.5 * delta) * axis).norm(), 1e-14) << "delta " << delta;
      if (std::abs(delta) <= 0.01) {
        // sin(x) = x - x^3 / 6 + ...: the small-angle error is (delta / 2)^3 / 6.
        EXPECT_LT((error - 0.5 * delta * axis).norm(), std::pow(std::abs(delta), 3) / 40.0);
      }
      // The sign flip of either quaternion does not change the error.
      Eigen::Quaterniond negated = desired;
      negated.coeffs() = -desired.coeffs();
      EXPECT_LT((QuaternionError(current, negated) - error).norm(), 1e-14);
    }
  }
  // The sign convention spelled out: rotating the current orientation by +0.02 rad about W's z
  // gives +0.01 along z.
  const Eigen::Quaterniond desired(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond current = Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitZ()) * desired;
  const Eigen::Vector3d error = QuaternionError(current, desired);
  EXPECT_NEAR(error.z(), 0.01, 1e-6);
  EXPECT_NEAR(error.x(), 0.0, 1e-12);
  EXPECT_NEAR(error.y(), 0.0, 1e-12);
}

// The IK's orientation task: command the world angular velocity w = -K e and integrate the
// orientation (dR/dt = [w] R). The orientation must converge to the desired one, from far away.
TEST(QuaternionErrorTest, FeedbackOnTheErrorDrivesTheOrientationToTheDesiredOne) {
  std::mt19937_64 rng(8);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double gain_per_s = 10.0;
  const double dt_s = 0.001;
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::Quaterniond desired(normal(rng), normal(rng), normal(rng), normal(rng));
    desired.normalize();
    const Eigen::Vector3d axis =
        Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    Eigen::Quaterniond current = Eigen::AngleAxisd(3.0, axis) * desired;  // 172 deg away
    double previous_angle = current.angularDistance(desired);
    for (int k = 0; k < 4000; ++k) {
      const Eigen::Vector3d w_W = -gain_per_s * QuaternionError(current, desired);
      const double speed = w_W.norm();
      if (speed > 0.0) current = Eigen::AngleAxisd(speed * dt_s, w_W / speed) * current;
      current.normalize();
      const double angle = current.angularDistance(desired);
      ASSERT_LE(angle, previous_angle + 1e-12) << "step " << k;
      previous_angle = angle;
    }
    EXPECT_LT(previous_angle, 1e-6);
  }
}

TEST(YawOfTest, IsTheHeadingOfTheXAxis) {
  for (double yaw = -3.1; yaw <= 3.1; yaw += 0.2) {
    const Eigen::Matrix3d pure = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
    EXPECT_NEAR(YawOf(pure), yaw, 1e-12);
    for (double pitch : {-1.2, -0.3, 0.4, 1.3}) {
      for (double roll : {-2.0, 0.0, 0.7}) {
        // Z-Y-X Euler angles: pitch and roll leave the heading of the x axis alone.
        const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                             .matrix();
        EXPECT_NEAR(YawOf(rotation), yaw, 1e-12) << yaw << " " << pitch << " " << roll;
      }
    }
  }
}

TEST(KinematicsTest, TorsoYawFollowsTheBaseOrientation) {
  const RobotModel& model = Model();
  Kinematics kinematics(model);
  State state = StandState(model);
  const double yaw = 0.8;
  state.qpos.segment<4>(3) << std::cos(0.5 * yaw), 0.0, 0.0, std::sin(0.5 * yaw);
  kinematics.Update(state.qpos, state.qvel);
  EXPECT_NEAR(YawOf(kinematics.site_pose(model.torso_site()).rotation_W), yaw, 1e-12);
}

TEST(KinematicsAllocationTest, TheCounterSeesEveryAllocator) {
  // Without this the zero below could mean a blind counter.
  // Direct calls of operator new, unlike new-expressions, cannot be optimized away.
  const long before = HeapAllocations();
  ::operator delete(::operator new(16));
  EXPECT_GE(HeapAllocations() - before, 1);
  {
    const long start = HeapAllocations();
    mjData* data = mj_makeData(&Model().mj());
    EXPECT_GE(HeapAllocations() - start, 1) << "MuJoCo's allocations are not counted";
    mj_deleteData(data);
  }
#if LIPWALK_HEAP_COUNTER_SEES_MALLOC
  const long start = HeapAllocations();
  Eigen::VectorXd vector = Eigen::VectorXd::Zero(100);
  // Publishing the buffer keeps the compiler from eliding the malloc.
  double* volatile published = vector.data();
  EXPECT_EQ(published[0], 0.0);
  EXPECT_GE(HeapAllocations() - start, 1) << "Eigen's allocations are not counted";
#endif
}

TEST(KinematicsAllocationTest, UpdateAndQueriesDoNotAllocate) {
  const RobotModel& model = Model();
  Kinematics kinematics(model);
  const std::vector<State> states = TestStates(3, 1234);
  const std::vector<int> sites = IkSites();
  // A raw buffer too, as the controller may pass a Map of the simulator's arrays.
  std::vector<double> raw_qpos(states[1].qpos.data(), states[1].qpos.data() + model.nq());
  const Eigen::Map<const Eigen::VectorXd> mapped_qpos(raw_qpos.data(), model.nq());
  double sink = 0.0;

  const long before = HeapAllocations();
  for (const State& state : states) {
    kinematics.Update(state.qpos, state.qvel);
    sink += kinematics.com_jacobian_W()(0, 0);
    for (int site : sites) {
      sink += kinematics.site_jacobian_W(site)(3, 5);
      sink += kinematics.site_pose(site).position_W.z();
      sink += kinematics.site_linear_velocity_W(site).x();
    }
    sink += kinematics.com_position_W().z() + kinematics.com_velocity_W().x();
    sink += kinematics.angular_momentum_about_W(Eigen::Vector3d(0.1, 0.0, 0.0)).y();
    sink += QuaternionError(kinematics.site_pose(sites[2]).orientation_W(),
                            Eigen::Quaterniond::Identity())
                .x();
    sink += YawOf(kinematics.site_pose(sites[2]).rotation_W);
    sink += kinematics.InverseDynamics(state.qvel)(7);
    sink += kinematics.InverseDynamics(state.qvel, Kinematics::Armature::kWithArmature)(8);
  }
  kinematics.Update(mapped_qpos, states[0].qvel);
  const long after = HeapAllocations();

  EXPECT_EQ(after - before, 0) << "heap allocations in the control-tick kinematics";
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace lipwalk::robot
