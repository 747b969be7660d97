#include "ik/qp_ik.h"

#include <cmath>
#include <limits>

#include "common/error.h"

namespace lipwalk::ik {
namespace {

using robot::Side;

constexpr int kMaxTaskRows = 12;  // CoM 3 + torso 3 + swing position 3 + swing orientation 3
constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

QpInverseKinematics::Workspace::Workspace(int nv, int n_eq)
    : solver(nv, n_eq, 0) {
  problem.Resize(nv, n_eq, 0);
}

QpInverseKinematics::QpInverseKinematics(const robot::RobotModel& model,
                                         const IkSettings& settings)
    : model_(&model),
      settings_(settings),
      nv_(model.nv()),
      nominal_qpos_(Eigen::Map<const Eigen::VectorXd>(
          model.mj().key_qpos + model.stand_key() * model.nq(), model.nq())),
      task_rows_(kMaxTaskRows, model.nv()),
      task_targets_(kMaxTaskRows),
      single_support_(model.nv(), 8),
      double_support_(model.nv(), 12) {
  if (!(settings.dt_s > 0.0)) throw InputError("ik: dt_s must be positive");
  qp::QpOptions options;
  options.max_iterations = settings.max_qp_iterations;
  single_support_.solver.set_options(options);
  double_support_.solver.set_options(options);
  result_.qvel_desired = Eigen::VectorXd::Zero(nv_);
  is_arm_actuator_.fill(false);
  for (Side side : {Side::kLeft, Side::kRight}) {
    for (int j = 0; j < robot::kArmJointCount; ++j) {
      is_arm_actuator_[model.arm(side, static_cast<robot::ArmJoint>(j)).actuator_id] = true;
    }
  }
}

void QpInverseKinematics::AddWeightedRows(
    const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>>& jacobian,
                                          const Eigen::Vector3d& target, double weight) {
  if (!(weight > 0.0)) return;
  const double scale = std::sqrt(weight);
  for (int row = 0; row < 3; ++row) {
    task_rows_.row(task_row_count_) = scale * jacobian.row(row);
    task_targets_(task_row_count_) = scale * target(row);
    ++task_row_count_;
  }
}

void QpInverseKinematics::FillBounds(qp::DenseQpProblem& problem,
                                     const Eigen::Ref<const Eigen::VectorXd>& qpos_reference,
                                     int passive_a, int passive_b) const {
  problem.lower.setConstant(-kInfinity);  // floating base: unbounded
  problem.upper.setConstant(kInfinity);
  const double dt = settings_.dt_s;
  for (int a = 0; a < model_->nu(); ++a) {
    const robot::JointIndex& joint = model_->actuated(a);
    const int dof = joint.dof_address;
    if (dof == passive_a || dof == passive_b) continue;  // pinned by an equality instead
    const double q = qpos_reference(joint.qpos_address);
    double lower = std::max(-joint.velocity_limit_radps, (joint.position_min_rad - q) / dt);
    double upper = std::min(joint.velocity_limit_radps, (joint.position_max_rad - q) / dt);
    // A reference already outside its range may only move back toward it, at most at the
    // velocity limit: never an empty interval.
    if (lower > upper) {
      if (q < joint.position_min_rad) {
        lower = upper = std::min(joint.velocity_limit_radps, (joint.position_min_rad - q) / dt);
      } else {
        lower = upper = std::max(-joint.velocity_limit_radps, (joint.position_max_rad - q) / dt);
      }
    }
    problem.lower(dof) = lower;
    problem.upper(dof) = upper;
  }
}

const IkResult& QpInverseKinematics::Solve(robot::Kinematics& kinematics,
                                           const IkTargets& targets,
                                           const Eigen::Ref<const Eigen::VectorXd>& qpos_reference) {
  Workspace& ws = targets.double_support ? double_support_ : single_support_;
  qp::DenseQpProblem& problem = ws.problem;
  const Side stance = targets.stance;
  const Side swing = robot::Other(stance);

  // --- Tasks ---------------------------------------------------------------------------------
  task_row_count_ = 0;
  {
    const robot::Jacobian3& com_jacobian = kinematics.com_jacobian_W();
    const Eigen::Vector3d com_error_W = targets.com_position_W - kinematics.com_position_W();
    const TaskWeight& horizontal =
        targets.double_support ? settings_.com_horizontal_standing : settings_.com_horizontal;
    const double weights[3] = {horizontal.weight, horizontal.weight, settings_.com_height.weight};
    const double gains[3] = {horizontal.gain_per_s, horizontal.gain_per_s,
                             settings_.com_height.gain_per_s};
    for (int axis = 0; axis < 3; ++axis) {
      if (!(weights[axis] > 0.0)) continue;
      const double scale = std::sqrt(weights[axis]);
      task_rows_.row(task_row_count_) = scale * com_jacobian.row(axis);
      task_targets_(task_row_count_) =
          scale * (targets.com_velocity_W(axis) + gains[axis] * com_error_W(axis));
      ++task_row_count_;
    }
  }
  {
    const robot::Jacobian6& torso_jacobian = kinematics.site_jacobian_W(model_->torso_site());
    const Eigen::Vector3d error = robot::QuaternionError(
        kinematics.site_pose(model_->torso_site()).orientation_W(), targets.torso_orientation_W);
    AddWeightedRows(torso_jacobian.bottomRows<3>(),
                    targets.torso_angular_velocity_W -
                        settings_.torso_orientation.gain_per_s * error,
                    settings_.torso_orientation.weight);
  }
  if (!targets.double_support) {
    const int swing_site = model_->sole_site(swing);
    const robot::FramePose swing_pose = kinematics.site_pose(swing_site);
    const robot::Jacobian6& swing_jacobian = kinematics.site_jacobian_W(swing_site);
    AddWeightedRows(swing_jacobian.topRows<3>(),
                    targets.swing_velocity_W + settings_.swing_position.gain_per_s *
                                                   (targets.swing_position_W -
                                                    swing_pose.position_W),
                    settings_.swing_position.weight);
    AddWeightedRows(swing_jacobian.bottomRows<3>(),
                    -settings_.swing_orientation.gain_per_s *
                        robot::QuaternionError(swing_pose.orientation_W(),
                                               targets.swing_orientation_W),
                    settings_.swing_orientation.weight);
  }
  const auto rows = task_rows_.topRows(task_row_count_);
  problem.hessian.noalias() = rows.transpose() * rows;
  // Product first, sign after: negating the product expression would evaluate it into a heap
  // temporary.
  problem.gradient.noalias() = rows.transpose() * task_targets_.head(task_row_count_);
  problem.gradient *= -1.0;

  // Posture and damping act on single coordinates: add them on the diagonal.
  problem.hessian.diagonal().array() += settings_.damping;
  const Eigen::VectorXd& qpos = kinematics.qpos();
  for (int a = 0; a < model_->nu(); ++a) {
    const robot::JointIndex& joint = model_->actuated(a);
    const TaskWeight& posture = is_arm_actuator_[a] ? settings_.arm_posture : settings_.posture;
    const double target_velocity =
        posture.gain_per_s * (nominal_qpos_(joint.qpos_address) - qpos(joint.qpos_address));
    problem.hessian(joint.dof_address, joint.dof_address) += posture.weight;
    problem.gradient(joint.dof_address) -= posture.weight * target_velocity;
  }

  // --- Constraints ---------------------------------------------------------------------------
  int passive_a = -1;
  int passive_b = -1;
  problem.eq_rhs.setZero();
  problem.eq_matrix.topRows<6>() = kinematics.site_jacobian_W(model_->sole_site(stance));
  if (targets.double_support) {
    problem.eq_matrix.middleRows<6>(6) = kinematics.site_jacobian_W(model_->sole_site(swing));
  } else {
    // The stance ankle is unactuated: its velocity is what it is, not ours to choose.
    passive_a = model_->leg(stance, robot::kAnklePitch).dof_address;
    passive_b = model_->leg(stance, robot::kAnkleRoll).dof_address;
    problem.eq_matrix.middleRows<2>(6).setZero();
    problem.eq_matrix(6, passive_a) = 1.0;
    problem.eq_matrix(7, passive_b) = 1.0;
    problem.eq_rhs(6) = kinematics.qvel()(passive_a);
    problem.eq_rhs(7) = kinematics.qvel()(passive_b);
  }
  FillBounds(problem, qpos_reference, passive_a, passive_b);

  const qp::QpResult qp_result = ws.solver.Solve(problem);
  result_.status = qp_result.status;
  result_.qp_iterations = qp_result.iterations;
  if (qp_result.status == qp::QpStatus::kSolved) {
    result_.qvel_desired = ws.solver.solution();
  } else {
    result_.qvel_desired = kinematics.qvel();
  }
  return result_;
}

}  // namespace lipwalk::ik
