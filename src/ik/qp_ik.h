#pragma once
// The paper's QP-based resolved inverse kinematics: every control tick, find the generalized
// velocity qdot_d (floating base included) that best realizes the task-space references,
//
//   min  sum_i w_i |J_i qdot_d - v_i|^2 + posture + damping
//   s.t. J_stance qdot_d = 0                       (the stance foot, or both feet, do not move)
//        qdot_d[passive] = qdot[passive]           (the limp stance ankle moves as measured)
//        -v_max <= qdot_d <= v_max,  q_min <= q_ref + dt qdot_d <= q_max,
//
// with task velocities v_i = v_d + K (p_d - p) for positions and w_d - K e for orientations (e the
// paper's quaternion error). Tasks: CoM position (height and horizontal weighted apart), torso
// orientation, swing-foot position and orientation. The caller integrates q_d = q_ref + dt qdot_d.
//
// The tasks and constraints are the generic pieces of ik/task.h and ik/constraint.h, stacked by
// ik/ik_solver.h. Everything is preallocated at construction: Solve() does not allocate.

#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common/settings.h"
#include "qp/dense_qp.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace lipwalk::ik {

struct TaskWeight {
  double weight = 0.0;      // relative importance (dimensionless)
  double gain_per_s = 0.0;  // feedback gain on the task error (1/s)

  template <class Fields>
  static void Describe(Fields& f) {
    f.Flow();
    f.Number("weight", &TaskWeight::weight, settings::Closed(0.0, 1e6), "task weight");
    f.Number("gain_per_s", &TaskWeight::gain_per_s, settings::Closed(0.0, 1000.0),
             "feedback gain on the task error");
  }
};

struct IkSettings {
  double dt_s = 0.001;
  TaskWeight com_height{100.0, 10.0};
  TaskWeight com_horizontal{1.0, 1.0};
  TaskWeight com_horizontal_standing{100.0, 5.0};
  TaskWeight torso_orientation{100.0, 20.0};
  TaskWeight swing_position{100.0, 30.0};
  TaskWeight swing_orientation{30.0, 20.0};
  TaskWeight posture{0.01, 5.0};     // every actuated joint toward its nominal angle
  TaskWeight arm_posture{1.0, 5.0};  // the arms, held at their nominal angles
  double damping = 1e-3;             // Tikhonov term on qdot_d
  int max_qp_iterations = 200;

  // dt_s is not a key: the controller sets it from the one control period.
  template <class Fields>
  static void Describe(Fields& f) {
    using S = IkSettings;
    f.Section("com_height", &S::com_height, "CoM height over the stance foot");
    f.Section("com_horizontal", &S::com_horizontal, "CoM horizontal, walking");
    f.Section("com_horizontal_standing", &S::com_horizontal_standing, "CoM horizontal, standing");
    f.Section("torso_orientation", &S::torso_orientation, "torso upright, along the heading");
    f.Section("swing_position", &S::swing_position, "swing foot position");
    f.Section("swing_orientation", &S::swing_orientation, "swing foot orientation");
    f.Section("posture", &S::posture, "leg joints toward the nominal posture");
    f.Section("arm_posture", &S::arm_posture, "arm joints toward the nominal posture");
    f.Number("damping", &S::damping, settings::Closed(0.0, 1e6), "weight on |qdot_d|^2");
    f.Int("max_qp_iterations", &S::max_qp_iterations, 1, 100000, "QP iteration limit");
  }
};

// What the IK is asked to do in one tick. All quantities in the world frame W.
struct IkTargets {
  bool double_support = false;  // standing: both feet fixed, no swing task, ankles actuated
  robot::Side stance = robot::Side::kLeft;
  Eigen::Vector3d com_position_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_velocity_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond torso_orientation_W = Eigen::Quaterniond::Identity();
  Eigen::Vector3d torso_angular_velocity_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d swing_position_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d swing_velocity_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond swing_orientation_W = Eigen::Quaterniond::Identity();
  // Arm swing: the left arm's posture target swings forward by this (shoulder pitch, rad), the
  // right one's backward by it (RobotModel::arm_forward_sign gives each joint's direction).
  double arm_swing_rad = 0.0;
};

struct IkResult {
  qp::QpStatus status = qp::QpStatus::kSolved;
  int qp_iterations = 0;
  Eigen::VectorXd qvel_desired;  // nv; on a failed solve: the measured velocity (a safe hold)
};

// The walking IK: the standard task and constraint sets of the paper, built from the generic
// pieces and solved by two IkSolvers (one per support mode, each warm started from its own
// previous solve, the stance side switching inside single support):
//
//   single support: tasks CoM (com_horizontal / com_height), torso orientation, swing-sole
//                   position and orientation, damping, posture; constraints stance-sole contact,
//                   passive stance ankle (pitch, roll), joint limits.
//   double support: tasks CoM (com_horizontal_standing / com_height), torso orientation,
//                   damping, posture; constraints contact of both soles, joint limits.
//
// Solve() sets the pieces' frames and targets from IkTargets. A controller that wants other
// sets uses IkSolver and the tasks directly (see tests/ik/ik_solver_test.cc).
class QpInverseKinematics {
 public:
  QpInverseKinematics(const robot::RobotModel& model, const IkSettings& settings);
  ~QpInverseKinematics();
  QpInverseKinematics(QpInverseKinematics&&) noexcept;
  QpInverseKinematics& operator=(QpInverseKinematics&&) noexcept;

  // `kinematics` must have been updated with the measured state. `qpos_reference` is the
  // configuration that q_d is integrated from (the measured q, or the previous reference): the
  // position limits apply to q_d = qpos_reference + dt qdot_d.
  const IkResult& Solve(robot::Kinematics& kinematics, const IkTargets& targets,
                        const Eigen::Ref<const Eigen::VectorXd>& qpos_reference);

  const IkSettings& settings() const { return settings_; }
  // The QP of the last Solve(), for benchmarks and tests that re-solve it: in the joint
  // velocities (qvel coordinates 6..nv-1), the base eliminated with the stance contact.
  const qp::DenseQpProblem& last_problem(bool double_support) const;
  const Eigen::VectorXd& nominal_qpos() const { return nominal_qpos_; }

 private:
  struct WalkingSets;  // the tasks, constraints and the two solvers (ik/qp_ik.cc)

  IkSettings settings_;
  Eigen::VectorXd nominal_qpos_;
  // Behind a pointer so that the solvers' pointers into it survive a move of the facade.
  std::unique_ptr<WalkingSets> sets_;
  IkResult result_;
};

}  // namespace lipwalk::ik
