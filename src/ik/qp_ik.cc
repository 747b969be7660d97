#include "ik/qp_ik.h"

#include <initializer_list>
#include <memory>
#include <vector>

#include "common/error.h"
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

namespace lipwalk::ik {
namespace {

using robot::Side;

qp::QpOptions QpOptionsOf(const IkSettings& settings) {
  qp::QpOptions options;
  options.max_iterations = settings.max_qp_iterations;
  return options;
}

}  // namespace

// The pieces are shared by the two sets where they are the same; the CoM task is not (the
// horizontal weight differs). The order of registration is the order of the QP's rows.
struct QpInverseKinematics::WalkingSets {
  WalkingSets(const robot::RobotModel& model, const IkSettings& settings)
      : model(&model),
        com_walking(settings.com_horizontal.weight, settings.com_horizontal.gain_per_s),
        com_standing(settings.com_horizontal_standing.weight,
                     settings.com_horizontal_standing.gain_per_s),
        torso(model.torso_site(), settings.torso_orientation.weight,
              settings.torso_orientation.gain_per_s),
        swing_position(model.sole_site(Side::kRight), settings.swing_position.weight,
                       settings.swing_position.gain_per_s),
        swing_orientation(model.sole_site(Side::kRight), settings.swing_orientation.weight,
                          settings.swing_orientation.gain_per_s),
        damping(model, settings.damping),
        posture(model, settings.posture.weight, settings.posture.gain_per_s),
        stance_contact(model, model.sole_site(Side::kLeft)),
        other_contact(model, model.sole_site(Side::kRight)),
        passive_ankle({model.leg(Side::kLeft, robot::kFootMotorA),
                       model.leg(Side::kLeft, robot::kFootMotorB)}),
        springs(model.springs(), PassiveJointConstraint::Rate::kHeldStill),
        limits(model, settings.dt_s),
        single_support(model.nv(), QpOptionsOf(settings)),
        double_support(model.nv(), QpOptionsOf(settings)) {
    for (ComPositionTask* com : {&com_walking, &com_standing}) {
      com->set_weight(2, settings.com_height.weight);
      com->set_gain(2, settings.com_height.gain_per_s);
    }
    posture.set_arm_weight(settings.arm_posture.weight, settings.arm_posture.gain_per_s);
    nominal_qpos = posture.target_qpos();
    posture_target_qpos = nominal_qpos;
    left_shoulder_pitch = model.arm(Side::kLeft, robot::kShoulderPitch).qpos_address;
    right_shoulder_pitch = model.arm(Side::kRight, robot::kShoulderPitch).qpos_address;
    left_forward_sign = model.arm_forward_sign(Side::kLeft);
    right_forward_sign = model.arm_forward_sign(Side::kRight);
    // Closed chains (Digit v3): each rod's end stays on the link it drives.
    for (const robot::LoopClosure& c : model.closures()) {
      closures.push_back(std::make_unique<PointCoincidenceConstraint>(model, c));
    }
    auto add_chain_constraints = [this](IkSolver& solver) {
      if (springs.equality_rows() > 0) solver.AddConstraint(&springs);
      for (auto& closure : closures) solver.AddConstraint(closure.get());
    };

    for (Task* task : std::initializer_list<Task*>{&com_walking, &torso, &swing_position,
                                                   &swing_orientation, &damping, &posture}) {
      single_support.AddTask(task);
    }
    single_support.AddConstraint(&stance_contact);
    single_support.AddConstraint(&passive_ankle);
    add_chain_constraints(single_support);
    single_support.AddConstraint(&limits);
    // The stance contact (the first constraint) ties the base to the joints: a QP in the joint
    // velocities only, the same problem with 6 variables and 6 equalities fewer.
    single_support.set_eliminate_base(true);
    // Closed chains: their loop rows (and the pinned springs and stance toe motors) solved for
    // dependent joints, so that the QP has no equality rows. The open-chain robot's two pinned
    // ankle rows are left to the QP: a change of rounding in the runs it was tuned on, for
    // nothing measurable (bench ik).
    single_support.set_eliminate_equalities(!model.closures().empty());
    single_support.Finalize();

    for (Task* task : std::initializer_list<Task*>{&com_standing, &torso, &damping, &posture}) {
      double_support.AddTask(task);
    }
    double_support.AddConstraint(&stance_contact);
    double_support.AddConstraint(&other_contact);
    add_chain_constraints(double_support);
    double_support.AddConstraint(&limits);
    double_support.set_eliminate_base(true);
    double_support.set_eliminate_equalities(!model.closures().empty());
    double_support.Finalize();
  }

  // Frames and targets of the set for this tick.
  IkSolver& Prepare(const IkTargets& targets) {
    const Side stance = targets.stance;
    const Side swing = robot::Other(stance);
    torso.set_target(targets.torso_orientation_W, targets.torso_angular_velocity_W);
    posture_target_qpos = nominal_qpos;  // same size: no allocation
    posture_target_qpos(left_shoulder_pitch) += left_forward_sign * targets.arm_swing_rad;
    posture_target_qpos(right_shoulder_pitch) -= right_forward_sign * targets.arm_swing_rad;
    posture.set_target_qpos(posture_target_qpos);
    stance_contact.set_site(model->sole_site(stance));
    if (targets.double_support) {
      com_standing.set_target(targets.com_position_W, targets.com_velocity_W);
      other_contact.set_site(model->sole_site(swing));
      return double_support;
    }
    com_walking.set_target(targets.com_position_W, targets.com_velocity_W);
    swing_position.set_site(model->sole_site(swing));
    swing_position.set_target(targets.swing_position_W, targets.swing_velocity_W);
    swing_orientation.set_site(model->sole_site(swing));
    swing_orientation.set_target(targets.swing_orientation_W, Eigen::Vector3d::Zero());
    // The stance ankle is unactuated: its velocity is what it is, not ours to choose.
    passive_ankle.set_joint(0, model->leg(stance, robot::kFootMotorA));
    passive_ankle.set_joint(1, model->leg(stance, robot::kFootMotorB));
    return single_support;
  }

  const robot::RobotModel* model;
  ComPositionTask com_walking;
  ComPositionTask com_standing;
  FrameOrientationTask torso;
  FramePositionTask swing_position;
  FrameOrientationTask swing_orientation;
  DampingTask damping;
  JointPostureTask posture;
  Eigen::VectorXd nominal_qpos;         // the posture's target without arm swing
  Eigen::VectorXd posture_target_qpos;  // with it, this tick
  int left_shoulder_pitch = -1;         // qpos addresses
  int right_shoulder_pitch = -1;
  double left_forward_sign = 1.0;  // RobotModel::arm_forward_sign
  double right_forward_sign = 1.0;
  FrameContactConstraint stance_contact;
  FrameContactConstraint other_contact;
  PassiveJointConstraint passive_ankle;
  PassiveJointConstraint springs;
  std::vector<std::unique_ptr<PointCoincidenceConstraint>> closures;
  JointLimitConstraint limits;
  IkSolver single_support;
  IkSolver double_support;
};

QpInverseKinematics::QpInverseKinematics(const robot::RobotModel& model, const IkSettings& settings)
    : settings_(settings), nominal_qpos_(StandQpos(model)) {
  if (!(settings.dt_s > 0.0)) throw InputError("ik: dt_s must be positive");
  sets_ = std::make_unique<WalkingSets>(model, settings);
  result_.qvel_desired = Eigen::VectorXd::Zero(model.nv());
}

QpInverseKinematics::~QpInverseKinematics() = default;
QpInverseKinematics::QpInverseKinematics(QpInverseKinematics&&) noexcept = default;
QpInverseKinematics& QpInverseKinematics::operator=(QpInverseKinematics&&) noexcept = default;

const qp::DenseQpProblem& QpInverseKinematics::last_problem(bool double_support) const {
  return double_support ? sets_->double_support.problem() : sets_->single_support.problem();
}

const IkResult& QpInverseKinematics::Solve(
    robot::Kinematics& kinematics, const IkTargets& targets,
    const Eigen::Ref<const Eigen::VectorXd>& qpos_reference) {
  IkSolver& solver = sets_->Prepare(targets);
  const qp::QpResult qp_result = solver.Solve(kinematics, qpos_reference);
  result_.status = qp_result.status;
  result_.qp_iterations = qp_result.iterations;
  if (qp_result.status == qp::QpStatus::kSolved) {
    result_.qvel_desired = solver.solution();
  } else {
    result_.qvel_desired = kinematics.qvel();
  }
  return result_;
}

}  // namespace lipwalk::ik
