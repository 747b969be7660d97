// The generic tests of every task and constraint type (ik::EveryTaskAndConstraintType): each
// Jacobian against central finite differences of the quantity it differentiates, on the
// configuration manifold (q (+) h e_i with mj_integratePos, differences by the type's own
// ValueDifference), at the stand pose and seeded random configurations; the bounds against
// their defining property; and the loop closure's zero-velocity property.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "ik/constraint.h"
#include "ik/joint_limit_constraint.h"
#include "ik/point_coincidence_constraint.h"
#include "ik/posture_task.h"
#include "ik/task.h"
#include "ik/term_registry.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace lipwalk::ik {
namespace {

using robot::Kinematics;
using robot::RobotModel;

constexpr double kDt = 0.001;

const RobotModel& Model() {
  static const RobotModel model = RobotModel::Load(RobotModel::DefaultScenePath());
  return model;
}

struct State {
  Eigen::VectorXd qpos;
  Eigen::VectorXd qvel;
};

// The stand pose, then random states: base near the origin with a uniformly random
// orientation, every hinge uniformly inside its range, velocities in [-2, 2].
std::vector<State> TestStates(int random_count, std::uint64_t seed) {
  const mjModel& m = Model().mj();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<State> states = {{StandQpos(Model()), Eigen::VectorXd::Zero(m.nv)}};
  for (int k = 0; k < random_count; ++k) {
    State state{Eigen::VectorXd::Zero(m.nq), Eigen::VectorXd::Zero(m.nv)};
    for (int j = 0; j < m.njnt; ++j) {
      const int adr = m.jnt_qposadr[j];
      if (m.jnt_type[j] == mjJNT_FREE) {
        state.qpos.segment<3>(adr) = Eigen::Vector3d(unit(rng), unit(rng), 1.0 + 0.5 * unit(rng));
        const Eigen::Vector4d quaternion(normal(rng), normal(rng), normal(rng), normal(rng));
        state.qpos.segment<4>(adr + 3) = quaternion.normalized();
      } else {
        const double low = m.jnt_range[2 * j];
        const double high = m.jnt_range[2 * j + 1];
        state.qpos[adr] = low + (high - low) * 0.5 * (unit(rng) + 1.0);
      }
    }
    for (int i = 0; i < m.nv; ++i) state.qvel[i] = 2.0 * unit(rng);
    states.push_back(state);
  }
  return states;
}

Eigen::VectorXd Integrate(const Eigen::VectorXd& qpos, const Eigen::VectorXd& direction,
                          double step) {
  Eigen::VectorXd result = qpos;
  mj_integratePos(&Model().mj(), result.data(), direction.data(), step);
  return result;
}

// Central differences of a term's value along every qvel direction: column i is
// ValueDifference(value(q (+) h e_i), value(q (+) -h e_i)) / 2h. Leaves `kinematics` at `state`.
template <typename Term>
Eigen::MatrixXd FiniteDifferenceJacobian(const Term& term, int rows, Kinematics& kinematics,
                                         const State& state) {
  const int nv = Model().nv();
  const double h = 1e-6;
  Eigen::MatrixXd jacobian(rows, nv);
  Eigen::VectorXd plus(term.value_size());
  Eigen::VectorXd minus(term.value_size());
  Eigen::VectorXd difference(rows);
  for (int i = 0; i < nv; ++i) {
    const Eigen::VectorXd direction = Eigen::VectorXd::Unit(nv, i);
    kinematics.Update(Integrate(state.qpos, direction, h), state.qvel);
    term.Value(kinematics, plus);
    kinematics.Update(Integrate(state.qpos, direction, -h), state.qvel);
    term.Value(kinematics, minus);
    term.ValueDifference(plus, minus, difference);
    jacobian.col(i) = difference / (2.0 * h);
  }
  kinematics.Update(state.qpos, state.qvel);
  return jacobian;
}

// Central differences: truncation O(h^2) ~ 1e-12, rounding ~ 1e-16 / h ~ 1e-10 (as in the
// kinematics test).
constexpr double kTolerance = 1e-7;

TEST(TaskJacobianTest, EveryTaskJacobianMatchesFiniteDifferencesOfItsValue) {
  const int nv = Model().nv();
  IkTermCatalog catalog = EveryTaskAndConstraintType(Model(), kDt);
  ASSERT_GE(catalog.tasks.size(), 5u);
  Kinematics kinematics(Model());
  int coordinate_tasks = 0;
  for (const State& state : TestStates(6, 20240711)) {
    for (const auto& task : catalog.tasks) {
      SCOPED_TRACE(task->name());
      kinematics.Update(state.qpos, state.qvel);
      RowMajorMatrix jacobian = RowMajorMatrix::Constant(task->rows(), nv, 7.0);
      Eigen::VectorXd target = Eigen::VectorXd::Constant(task->rows(), 7.0);
      task->Compute(kinematics, jacobian, target);
      EXPECT_TRUE(target.allFinite());
      const Eigen::MatrixXd expected =
          FiniteDifferenceJacobian(*task, task->rows(), kinematics, state);
      EXPECT_LT((Eigen::MatrixXd(jacobian) - expected).cwiseAbs().maxCoeff(), kTolerance);

      // The rows as the solver receives them, inside a wider matrix (rows not contiguous),
      // are the same numbers.
      RowMajorMatrix wide = RowMajorMatrix::Zero(task->rows(), nv + 3);
      Eigen::VectorXd wide_target(task->rows());
      task->Compute(kinematics, wide.leftCols(nv), wide_target);
      EXPECT_EQ(RowMajorMatrix(wide.leftCols(nv)), jacobian);
      EXPECT_EQ(wide_target, target);

      if (task->is_coordinate_task()) {
        ++coordinate_tasks;
        // Its selection is what coordinate_dof says, and v alone is the v of Compute().
        for (int row = 0; row < task->rows(); ++row) {
          EXPECT_TRUE(jacobian.row(row) == Eigen::RowVectorXd::Unit(nv, task->coordinate_dof(row)))
              << "row " << row;
        }
        Eigen::VectorXd alone(task->rows());
        task->ComputeTargetVelocity(kinematics, alone);
        EXPECT_EQ(alone, target);
      }
    }
  }
  EXPECT_GT(coordinate_tasks, 0) << "no coordinate task in the catalog";
}

TEST(ConstraintJacobianTest, EveryEqualityRowMatchesFiniteDifferencesOfItsValue) {
  const int nv = Model().nv();
  IkTermCatalog catalog = EveryTaskAndConstraintType(Model(), kDt);
  Kinematics kinematics(Model());
  int checked = 0;
  for (const State& state : TestStates(6, 20240712)) {
    for (const auto& constraint : catalog.constraints) {
      const int rows = constraint->equality_rows();
      if (rows == 0) continue;
      SCOPED_TRACE(constraint->name());
      ASSERT_EQ(constraint->inequality_rows(), 0) << "extend this test to inequality rows";
      kinematics.Update(state.qpos, state.qvel);
      Eigen::MatrixXd matrix = Eigen::MatrixXd::Constant(rows, nv, 7.0);
      Eigen::VectorXd rhs = Eigen::VectorXd::Constant(rows, 7.0);
      constraint->ComputeEqualities(kinematics, matrix, rhs);
      EXPECT_TRUE(rhs.allFinite());
      const Eigen::MatrixXd expected =
          FiniteDifferenceJacobian(*constraint, rows, kinematics, state);
      EXPECT_LT((matrix - expected).cwiseAbs().maxCoeff(), kTolerance);
      // A pinned coordinate is one the rows fix on their own: a unit row with rhs = qdot_j.
      for (int k = 0; k < constraint->pinned_dof_count(); ++k) {
        const int dof = constraint->pinned_dof(k);
        bool found = false;
        for (int row = 0; row < rows; ++row) {
          if (matrix.row(row) == Eigen::RowVectorXd::Unit(nv, dof)) {
            found = true;
            EXPECT_EQ(rhs(row), state.qvel(dof));
          }
        }
        EXPECT_TRUE(found) << "pinned dof " << dof << " has no unit row";
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

// Every bound constraint gives an interval (never empty) on the coordinates it bounds and
// leaves pinned coordinates alone; the joint limits keep q_ref + dt qdot in range (or move a
// reference outside its range back toward it), within the velocity limits.
TEST(ConstraintBoundsTest, BoundsAreNonEmptyRespectPinningAndKeepTheReferenceInRange) {
  const RobotModel& model = Model();
  const int nv = model.nv();
  IkTermCatalog catalog = EveryTaskAndConstraintType(model, kDt);
  Kinematics kinematics(model);
  std::mt19937_64 rng(20240713);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int bound_constraints = 0;
  int outside_references = 0;
  for (const auto& constraint : catalog.constraints) {
    if (!constraint->has_bounds()) continue;
    SCOPED_TRACE(constraint->name());
    ++bound_constraints;
    const auto* limits = dynamic_cast<const JointLimitConstraint*>(constraint.get());
    for (int trial = 0; trial < 50; ++trial) {
      // References anywhere from 10% below their range to 10% above it.
      Eigen::VectorXd qpos_reference = StandQpos(model);
      for (int a = 0; a < model.nu(); ++a) {
        const robot::JointIndex& joint = model.actuated(a);
        const double span = joint.position_max_rad - joint.position_min_rad;
        qpos_reference(joint.qpos_address) =
            joint.position_min_rad + span * (1.2 * unit(rng) - 0.1);
      }
      std::vector<char> pinned(nv, 0);
      const int pinned_dof = model.actuated(trial % model.nu()).dof_address;
      pinned[pinned_dof] = 1;
      kinematics.Update(StandQpos(model), Eigen::VectorXd::Zero(nv));
      Eigen::VectorXd lower =
          Eigen::VectorXd::Constant(nv, -std::numeric_limits<double>::infinity());
      Eigen::VectorXd upper =
          Eigen::VectorXd::Constant(nv, std::numeric_limits<double>::infinity());
      constraint->ComputeBounds(kinematics, qpos_reference, pinned.data(), lower, upper);
      EXPECT_EQ(lower(pinned_dof), -std::numeric_limits<double>::infinity());
      EXPECT_EQ(upper(pinned_dof), std::numeric_limits<double>::infinity());
      for (int i = 0; i < nv; ++i) EXPECT_LE(lower(i), upper(i)) << "dof " << i;
      if (limits == nullptr) continue;
      for (int i = 0; i < 6; ++i) EXPECT_TRUE(std::isinf(lower(i)) && std::isinf(upper(i)));
      for (int a = 0; a < model.nu(); ++a) {
        const robot::JointIndex& joint = model.actuated(a);
        if (joint.dof_address == pinned_dof) continue;
        const double q = qpos_reference(joint.qpos_address);
        const double v_max = joint.velocity_limit_radps;
        for (double qdot : {lower(joint.dof_address), upper(joint.dof_address)}) {
          EXPECT_LE(std::abs(qdot), v_max * (1.0 + 1e-12)) << "actuator " << a;
          const double q_next = q + limits->dt_s() * qdot;
          if (q >= joint.position_min_rad && q <= joint.position_max_rad) {
            EXPECT_GE(q_next, joint.position_min_rad - 1e-12) << "actuator " << a;
            EXPECT_LE(q_next, joint.position_max_rad + 1e-12) << "actuator " << a;
          } else {
            ++outside_references;
            // Back toward the range, never farther out.
            const double distance_before =
                std::max(joint.position_min_rad - q, q - joint.position_max_rad);
            const double distance_after =
                std::max(joint.position_min_rad - q_next, q_next - joint.position_max_rad);
            EXPECT_LT(distance_after, distance_before) << "actuator " << a;
          }
        }
      }
    }
  }
  EXPECT_GT(bound_constraints, 0);
  EXPECT_GT(outside_references, 0) << "the outside-the-range rule was never exercised";
}

// The loop closure keeps the two points together: along any qdot in the null space of its rows,
// the separation p_a - p_b does not change to first order (central differences of the real
// positions), while along a generic qdot it does (the test is not vacuous).
TEST(PointCoincidenceTest, RowsPreserveTheSeparationAlongTheirNullSpace) {
  const RobotModel& model = Model();
  const int nv = model.nv();
  Kinematics kinematics(model);
  // Two closures: the catalog's thigh-to-foot rod, and one between the two soles' sites.
  IkTermCatalog catalog = EveryTaskAndConstraintType(model, kDt);
  std::vector<Constraint*> closures;
  for (const auto& constraint : catalog.constraints) {
    if (dynamic_cast<const PointCoincidenceConstraint*>(constraint.get())) {
      closures.push_back(constraint.get());
    }
  }
  PointCoincidenceConstraint soles(model, SitePoint(model, model.sole_site(robot::Side::kLeft)),
                                   SitePoint(model, model.sole_site(robot::Side::kRight)));
  closures.push_back(&soles);
  ASSERT_EQ(closures.size(), 2u);
  std::mt19937_64 rng(20240714);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double h = 1e-6;
  for (Constraint* closure : closures) {
    for (const State& state : TestStates(4, 20240715)) {
      kinematics.Update(state.qpos, state.qvel);
      Eigen::MatrixXd rows(3, nv);
      Eigen::VectorXd rhs(3);
      closure->ComputeEqualities(kinematics, rows, rhs);
      EXPECT_EQ(rhs, Eigen::Vector3d::Zero());
      // The value at a site point is where MuJoCo puts the site.
      Eigen::VectorXd separation(3);
      closure->Value(kinematics, separation);
      if (closure == &soles) {
        const Eigen::Vector3d expected =
            kinematics.site_pose(model.sole_site(robot::Side::kLeft)).position_W -
            kinematics.site_pose(model.sole_site(robot::Side::kRight)).position_W;
        EXPECT_LT((separation - expected).cwiseAbs().maxCoeff(), 1e-12);
      }
      const Eigen::MatrixXd null_space = Eigen::FullPivLU<Eigen::MatrixXd>(rows).kernel();
      ASSERT_EQ(null_space.cols(), nv - 3);
      for (int sample = 0; sample < 3; ++sample) {
        Eigen::VectorXd generic = Eigen::VectorXd::NullaryExpr(nv, [&] { return normal(rng); });
        Eigen::VectorXd preserving =
            null_space *
            Eigen::VectorXd::NullaryExpr(null_space.cols(), [&] { return normal(rng); });
        preserving /= preserving.norm();
        generic /= generic.norm();
        for (const Eigen::VectorXd* direction : {&preserving, &generic}) {
          Eigen::VectorXd plus(3);
          Eigen::VectorXd minus(3);
          kinematics.Update(Integrate(state.qpos, *direction, h), state.qvel);
          closure->Value(kinematics, plus);
          kinematics.Update(Integrate(state.qpos, *direction, -h), state.qvel);
          closure->Value(kinematics, minus);
          const double rate = ((plus - minus) / (2.0 * h)).norm();
          if (direction == &preserving) {
            EXPECT_LT(rate, kTolerance) << "a null-space velocity separates the points";
          } else {
            EXPECT_NEAR(rate, (rows * generic).norm(), kTolerance);
            EXPECT_GT(rate, 1e-3) << "a generic velocity keeps the points together: vacuous";
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace lipwalk::ik
