#pragma once
// Synthetic measurements for the estimator tests: a base trajectory (position, orientation and
// their rates) with both feet held at their stand-keyframe places on the ground, the legs'
// joints solved for it by Newton iterations on the model's kinematics, the joint rates as the
// difference of the solved angles, the IMU from the trajectory's rates, and the joint torques
// that carry a given ground force on each foot (the robot's weight split between the feet).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <memory>

#include "control/robot_io.h"
#include "estimation/contact_estimator.h"
#include "estimation/estimator_settings.h"
#include "robot/digit_v3.h"
#include "robot/kinematics.h"
#include "robot/loop_closure.h"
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

// Digit v3 settled on its springs in MuJoCo (the closed-chain tests' oracle).
inline const robot::RobotModel& DigitV3() {
  static const robot::RobotModel model = robot::RobotModel::Load(
      robot::RobotModel::DefaultScenePath(robot::RobotKind::kDigitV3), robot::RobotKind::kDigitV3);
  return model;
}

// The vertical force MuJoCo's contacts put on a foot (N, up positive).
inline double SimulatedFootForceZ_N(const mjModel& m, const mjData& d, int foot_geom) {
  double force_z = 0.0;
  for (int c = 0; c < d.ncon; ++c) {
    const mjContact& contact = d.contact[c];
    if (contact.geom1 != foot_geom && contact.geom2 != foot_geom) continue;
    mjtNum local[6];
    mj_contactForce(&m, &d, c, local);
    // Contact frame rows: normal, tangents; the force is geom1's on geom2.
    double world_z = 0.0;
    for (int k = 0; k < 3; ++k) world_z += contact.frame[3 * k + 2] * local[k];
    force_z += contact.geom2 == foot_geom ? world_z : -world_z;
  }
  return force_z;
}

struct StandingDigit {
  StandingDigit() : data(mj_makeData(&DigitV3().mj()), mj_deleteData) {
    const mjModel& m = DigitV3().mj();
    mju_copy(data->qpos, m.key_qpos + DigitV3().stand_key() * m.nq, m.nq);
    mj_forward(&m, data.get());
    std::vector<double> kp, kd;
    robot::DigitV3HoldGains(&m, &kp, &kd);
    // Settle onto the springs (the loads and the deflections build up in the first 0.3 s).
    robot::SimulatePdHold(&m, data.get(), kp, kd, 0.6, robot::DigitV3FootGeoms(&m));
    mj_forward(&m, data.get());
  }
  // The estimate from the simulator's state, the drives' torques and its accelerations.
  std::array<Eigen::Vector3d, 2> Estimate() {
    const robot::RobotModel& model = DigitV3();
    const mjModel& m = model.mj();
    robot::Kinematics kinematics(model);
    kinematics.UpdatePlacingRods(Eigen::Map<const Eigen::VectorXd>(data->qpos, m.nq),
                                 Eigen::Map<const Eigen::VectorXd>(data->qvel, m.nv));
    control::JointVector torque_Nm, joint_acceleration;
    for (int a = 0; a < control::kActuatorCount; ++a) {
      const int dof = model.actuated(a).dof_address;
      torque_Nm(a) = data->qfrc_actuator[dof];
      joint_acceleration(a) = data->qacc[dof];
    }
    control::PassiveVector passive_acceleration = control::PassiveVector::Zero();
    for (int p = 0; p < model.passive_joint_count(); ++p) {
      passive_acceleration(p) = data->qacc[model.passive(p).dof_address];
    }
    ContactEstimator estimator(model, EstimatorSettings{});
    estimator.Update(kinematics, torque_Nm, Eigen::Map<const Eigen::Vector3d>(data->qacc),
                     joint_acceleration, passive_acceleration);
    return {estimator.force_W(robot::Side::kLeft), estimator.force_W(robot::Side::kRight)};
  }
  // What Digit's sensors would read in this state (exact: no noise, no delay).
  control::Measurement Read() const {
    const robot::RobotModel& model = DigitV3();
    control::Measurement m;
    m.time_s = data->time;
    for (int a = 0; a < control::kActuatorCount; ++a) {
      const robot::JointIndex& joint = model.actuated(a);
      m.joint_position_rad(a) = data->qpos[joint.qpos_address];
      m.joint_velocity_radps(a) = data->qvel[joint.dof_address];
      m.joint_torque_Nm(a) = data->qfrc_actuator[joint.dof_address];
    }
    for (int p = 0; p < model.passive_joint_count(); ++p) {
      m.passive_position_rad(p) = data->qpos[model.passive(p).qpos_address];
      m.passive_velocity_radps(p) = data->qvel[model.passive(p).dof_address];
    }
    m.imu_orientation_W =
        Eigen::Quaterniond(data->qpos[3], data->qpos[4], data->qpos[5], data->qpos[6]);
    m.imu_angular_velocity_B = Eigen::Map<const Eigen::Vector3d>(data->qvel + 3);
    m.imu_linear_acceleration_B =
        m.imu_orientation_W.conjugate() *
        (Eigen::Map<const Eigen::Vector3d>(data->qacc) + Eigen::Vector3d(0, 0, 9.80665));
    return m;
  }
  std::unique_ptr<mjData, void (*)(mjData*)> data;
};

}  // namespace lipwalk::estimation::testing
