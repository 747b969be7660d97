#pragma once
// Synthetic measurements for the estimator tests: a base trajectory (position, orientation and
// their rates) with both feet held at their stand-keyframe places on the ground, the legs'
// joints solved for it by Newton iterations on the model's kinematics, the joint rates as the
// difference of the solved angles, the IMU from the trajectory's rates, and the joint torques
// that carry a given ground force on each foot (the robot's weight split between the feet).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>

#include "control/robot_io.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace lipwalk::estimation::testing {

inline const robot::RobotModel& Model() {
  static const robot::RobotModel model =
      robot::RobotModel::Load(robot::RobotModel::DefaultScenePath());
  return model;
}

struct BasePose {
  Eigen::Vector3d position_W;
  Eigen::Quaterniond orientation_W;
  Eigen::Vector3d velocity_W;
  Eigen::Vector3d acceleration_W;
  Eigen::Vector3d angular_velocity_W;
};

class FeetPinnedReplay {
 public:
  explicit FeetPinnedReplay(double dt_s = 0.001)
      : model_(&Model()), kinematics_(Model()), dt_s_(dt_s) {
    const double* key = model_->mj().key_qpos + model_->stand_key() * model_->nq();
    qpos_ = Eigen::Map<const Eigen::VectorXd>(key, model_->nq());
    qvel_ = Eigen::VectorXd::Zero(model_->nv());
    kinematics_.Update(qpos_, qvel_);
    for (robot::Side side : {robot::Side::kLeft, robot::Side::kRight}) {
      feet_[static_cast<int>(side)] = kinematics_.site_pose(model_->sole_site(side));
    }
    start_position_W_ = qpos_.head<3>();
    start_orientation_W_ = Eigen::Quaterniond(qpos_(3), qpos_(4), qpos_(5), qpos_(6));
    previous_q_ = Joints();
  }

  const Eigen::Vector3d& start_position_W() const { return start_position_W_; }
  const Eigen::Quaterniond& start_orientation_W() const { return start_orientation_W_; }

  // The measurement at time t for the base pose; `load_fraction`: each foot's vertical ground
  // force / the robot's weight.
  control::Measurement At(double t_s, const BasePose& base, double load_fraction = 0.5) {
    qpos_.head<3>() = base.position_W;
    qpos_(3) = base.orientation_W.w();
    qpos_(4) = base.orientation_W.x();
    qpos_(5) = base.orientation_W.y();
    qpos_(6) = base.orientation_W.z();
    SolveLegs();
    control::Measurement m;
    m.time_s = t_s;
    m.joint_position_rad = Joints();
    m.joint_velocity_radps = first_ ? control::JointVector::Zero().eval()
                                    : ((m.joint_position_rad - previous_q_) / dt_s_).eval();
    previous_q_ = m.joint_position_rad;
    first_ = false;
    const Eigen::Matrix3d R = base.orientation_W.toRotationMatrix();
    const Eigen::Vector3d gravity_W(model_->mj().opt.gravity);
    m.imu_orientation_W = base.orientation_W;
    m.imu_angular_velocity_B = R.transpose() * base.angular_velocity_W;
    m.imu_linear_acceleration_B = R.transpose() * (base.acceleration_W - gravity_W);
    // Torques: the leg rows of the bias forces minus J^T F (static, joints not accelerating).
    qvel_.head<3>() = base.velocity_W;
    qvel_.segment<3>(3) = m.imu_angular_velocity_B;
    for (int a = 0; a < control::kActuatorCount; ++a) {
      qvel_(model_->actuated(a).dof_address) = m.joint_velocity_radps(a);
    }
    kinematics_.Update(qpos_, qvel_);
    Eigen::VectorXd qacc = Eigen::VectorXd::Zero(model_->nv());
    qacc.head<3>() = base.acceleration_W;
    const Eigen::VectorXd bias =
        kinematics_.InverseDynamics(qacc, robot::Kinematics::Armature::kWithArmature);
    const double weight_N = model_->total_mass_kg() * -gravity_W.z();
    for (robot::Side side : {robot::Side::kLeft, robot::Side::kRight}) {
      const robot::Jacobian6& J = kinematics_.site_jacobian_W(model_->sole_site(side));
      const Eigen::Vector3d force_W(0.0, 0.0, load_fraction * weight_N);
      for (int j = 0; j < robot::kLegJointCount; ++j) {
        const robot::JointIndex& joint = model_->leg(side, static_cast<robot::LegJoint>(j));
        m.joint_torque_Nm(joint.actuator_id) =
            bias(joint.dof_address) - J.block<3, 1>(0, joint.dof_address).dot(force_W) +
            model_->mj().dof_damping[joint.dof_address] * qvel_(joint.dof_address);
      }
    }
    return m;
  }

  // Where a sole site is now (after the last At()).
  Eigen::Vector3d SolePosition(robot::Side side) {
    return kinematics_.site_pose(model_->sole_site(side)).position_W;
  }
  const robot::FramePose& Foot(robot::Side side) const { return feet_[static_cast<int>(side)]; }

 private:
  control::JointVector Joints() const {
    control::JointVector q;
    for (int a = 0; a < control::kActuatorCount; ++a)
      q(a) = qpos_(model_->actuated(a).qpos_address);
    return q;
  }

  // Each leg's six joints put its sole site back at its pose on the ground (position and
  // orientation): Newton on the site's 6 x 6 Jacobian block.
  void SolveLegs() {
    for (int iteration = 0; iteration < 20; ++iteration) {
      kinematics_.Update(qpos_, Eigen::VectorXd::Zero(model_->nv()));
      double worst = 0.0;
      for (robot::Side side : {robot::Side::kLeft, robot::Side::kRight}) {
        const int sole = model_->sole_site(side);
        const robot::FramePose now = kinematics_.site_pose(sole);
        const robot::FramePose& goal = feet_[static_cast<int>(side)];
        Eigen::Matrix<double, 6, 1> error;
        error.head<3>() = goal.position_W - now.position_W;
        const Eigen::AngleAxisd rotation(goal.rotation_W * now.rotation_W.transpose());
        error.tail<3>() = rotation.angle() * rotation.axis();
        worst = std::max(worst, error.norm());
        const robot::Jacobian6& J = kinematics_.site_jacobian_W(sole);
        Eigen::Matrix<double, 6, 6> block;
        for (int j = 0; j < robot::kLegJointCount; ++j) {
          block.col(j) = J.col(model_->leg(side, static_cast<robot::LegJoint>(j)).dof_address);
        }
        const Eigen::Matrix<double, 6, 1> step = block.fullPivLu().solve(error);
        for (int j = 0; j < robot::kLegJointCount; ++j) {
          qpos_(model_->leg(side, static_cast<robot::LegJoint>(j)).qpos_address) += step(j);
        }
      }
      if (worst < 1e-12) break;
    }
  }

  const robot::RobotModel* model_;
  robot::Kinematics kinematics_;
  double dt_s_;
  Eigen::VectorXd qpos_;
  Eigen::VectorXd qvel_;
  robot::FramePose feet_[2];
  Eigen::Vector3d start_position_W_;
  Eigen::Quaterniond start_orientation_W_;
  control::JointVector previous_q_;
  bool first_ = true;
};

}  // namespace lipwalk::estimation::testing
