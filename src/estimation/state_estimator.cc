#include "estimation/state_estimator.h"

#include <cmath>

#include "common/error.h"

namespace lipwalk::estimation {

StateEstimator::StateEstimator(const robot::RobotModel& model, EstimatorKind kind,
                               const EstimatorSettings& settings, const TruthSource* truth)
    : model_(&model),
      kind_(kind),
      settings_(settings),
      truth_(truth),
      kinematics_(model),
      contact_(model, settings),
      filter_(settings, Eigen::Map<const Eigen::Vector3d>(model.mj().opt.gravity)),
      qpos_(kinematics_.qpos()),
      qvel_(Eigen::VectorXd::Zero(model.nv())) {
  if (kind == EstimatorKind::kTruth && truth == nullptr) {
    throw InputError(
        "estimator: truth needs the simulator's state (a TruthSource); use onboard or robot");
  }
  if (kind != EstimatorKind::kOnboard) used_ = &other_;
}

bool StateEstimator::Accepts(const control::Measurement& m) const {
  return kind_ != EstimatorKind::kRobot || m.base_estimate_valid;
}

void StateEstimator::Initialize(const control::Measurement& m, const Eigen::Matrix3d& R_WB) {
  // The robot starts at rest on both feet: the base height above the feet follows from the
  // kinematics with the base at the origin (the feet on the ground at z = 0), the horizontal
  // position is the origin (or the robot's estimate when it has one).
  qpos_.head<3>().setZero();
  qvel_.setZero();
  const Eigen::Quaterniond q(R_WB);
  qpos_(3) = q.w();
  qpos_(4) = q.x();
  qpos_(5) = q.y();
  qpos_(6) = q.z();
  // The joints' rates are written too; only positions matter here (the feet's height).
  control::WriteMeasuredJoints(*model_, m, qpos_, qvel_);
  // Digit v3's rods are not measured: placed to close their loops (as the controller does).
  kinematics_.UpdatePlacingRods(qpos_, qvel_);
  const double foot_z =
      0.5 * (kinematics_.site_pose(model_->sole_site(robot::Side::kLeft)).position_W.z() +
             kinematics_.site_pose(model_->sole_site(robot::Side::kRight)).position_W.z());
  onboard_.position_W = Eigen::Vector3d(0.0, 0.0, -foot_z);
  if (m.base_estimate_valid) onboard_.position_W.head<2>() = m.base_position_W.head<2>();
  filter_.Reset(Eigen::Vector3d::Zero());
  contact_.Reset(true);
  contact_time_s_ = {1.0, 1.0};
  initialized_ = true;
}

const StateEstimate& StateEstimator::Update(const control::Measurement& m) {
  const Eigen::Quaterniond q = m.imu_orientation_W.normalized();
  const Eigen::Matrix3d R_WB = q.toRotationMatrix();
  double dt_s = 0.0;
  if (!initialized_) {
    Initialize(m, R_WB);
  } else {
    dt_s = m.time_s - last_time_s_;
  }
  last_time_s_ = m.time_s;
  if (dt_s > 0.0) filter_.Predict(R_WB, m.imu_linear_acceleration_B, dt_s);

  // The measured state with the predicted base velocity: the feet's velocities relative to it.
  qpos_.head<3>() = onboard_.position_W;
  qpos_(3) = q.w();
  qpos_(4) = q.x();
  qpos_(5) = q.y();
  qpos_(6) = q.z();
  qvel_.head<3>() = filter_.velocity_W();
  qvel_.segment<3>(3) = m.imu_angular_velocity_B;
  control::WriteMeasuredJoints(*model_, m, qpos_, qvel_);
  kinematics_.UpdatePlacingRods(qpos_, qvel_);
  if (dt_s > 0.0) {
    const double alpha = dt_s / (dt_s + settings_.joint_acceleration_filter_s);
    joint_acceleration_radps2_ +=
        alpha * ((m.joint_velocity_radps - previous_joint_velocity_radps_) / dt_s -
                 joint_acceleration_radps2_);
    passive_acceleration_radps2_ +=
        alpha * ((m.passive_velocity_radps - previous_passive_velocity_radps_) / dt_s -
                 passive_acceleration_radps2_);
  }
  previous_joint_velocity_radps_ = m.joint_velocity_radps;
  previous_passive_velocity_radps_ = m.passive_velocity_radps;
  contact_.Update(kinematics_, m.joint_torque_Nm,
                  filter_.AccelerationW(R_WB, m.imu_linear_acceleration_B),
                  joint_acceleration_radps2_, passive_acceleration_radps2_);

  // Leg odometry: a settled stance foot is at rest, so the base moves at minus its relative
  // velocity (site velocity with the predicted base velocity, minus that prediction).
  // Each settled foot is one measurement, its noise grown by its tilting rate (rolling).
  odometry_velocity_W_.setZero();
  odometry_feet_ = 0;
  for (robot::Side side : {robot::Side::kLeft, robot::Side::kRight}) {
    const int s = static_cast<int>(side);
    contact_time_s_[s] = contact_.contact(side) ? contact_time_s_[s] + dt_s : 0.0;
    if (!contact_.contact(side) || contact_time_s_[s] < settings_.odometry_settle_s) continue;
    const int sole = model_->sole_site(side);
    const robot::Jacobian6& jacobian = kinematics_.site_jacobian_W(sole);
    const Eigen::Vector3d foot_velocity_W = jacobian.topRows<3>() * qvel_;
    const Eigen::Vector3d foot_rate_W = jacobian.bottomRows<3>() * qvel_;
    const Eigen::Vector3d odometry_W = qvel_.head<3>() - foot_velocity_W;
    const double rolling_mps = foot_rate_W.head<2>().norm() * settings_.foot_half_length_m;
    double sigma_mps = std::hypot(settings_.leg_odometry_noise_mps, rolling_mps);
    if (settings_.joint_rate_noise_radps > 0.0) {
      // Each joint's rate noise moves the sole by its Jacobian column: the trace of J S J^T
      // shared over the three axes (the odometry's noise is one isotropic sigma).
      const double joints_mps = settings_.joint_rate_noise_radps *
                                jacobian.topRows<3>().rightCols(model_->nv() - 6).norm() /
                                std::sqrt(3.0);
      sigma_mps = std::hypot(sigma_mps, joints_mps);
    }
    if (!filter_.Correct(odometry_W, sigma_mps, settings_.odometry_delay_s,
                         settings_.odometry_gate_chi2)) {
      ++odometry_rejections_;
    }
    odometry_velocity_W_ += odometry_W;  // the raw odometry, gated or not (scored alone)
    ++odometry_feet_;
  }
  if (odometry_feet_ > 0) odometry_velocity_W_ /= odometry_feet_;

  onboard_.time_s = m.time_s;
  onboard_.orientation_W = q;
  onboard_.angular_velocity_B = m.imu_angular_velocity_B;
  onboard_.linear_velocity_W = filter_.velocity_W();
  onboard_.position_W += onboard_.linear_velocity_W * dt_s;
  onboard_.contact = {contact_.contact(robot::Side::kLeft), contact_.contact(robot::Side::kRight)};

  if (kind_ == EstimatorKind::kTruth) {
    other_ = onboard_;
    truth_->Fill(&other_);
  } else if (kind_ == EstimatorKind::kRobot) {
    other_ = onboard_;
    other_.position_W = m.base_position_W;
    other_.linear_velocity_W = m.base_linear_velocity_W;
  }
  return *used_;
}

}  // namespace lipwalk::estimation
