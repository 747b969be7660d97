#pragma once
// Kinematics of the robot computed by MuJoCo on the controller's own mjData (never the
// simulator's): set q and qdot as measured, then read CoM, frame poses, Jacobians and the
// angular momentum. All buffers are allocated at construction; Update() and the queries do not
// touch the heap, so they can run inside the 1 kHz control tick.
//
// Frames: W is the world (inertial) frame; every quantity here is expressed in W. Jacobians map
// qvel (MuJoCo's generalized velocity: free-joint linear velocity in W, angular velocity in the
// body frame, then hinge rates) to velocities in W.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "robot/robot_model.h"

namespace lipwalk::robot {

using Jacobian3 = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;
using Jacobian6 = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>;  // linear; angular

struct FramePose {
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation_W = Eigen::Matrix3d::Identity();  // R_WF: frame axes in W
  Eigen::Quaterniond orientation_W() const { return Eigen::Quaterniond(rotation_W); }
};

class Kinematics {
 public:
  explicit Kinematics(const RobotModel& model);

  // Position and velocity kinematics, CoM and subtree momenta for the given state.
  void Update(const Eigen::Ref<const Eigen::VectorXd>& qpos,
              const Eigen::Ref<const Eigen::VectorXd>& qvel);
  // The same for a state whose rods (RobotModel::rods(), Digit v3's achilles and toe rods) are
  // not measured: each rod's ball joint is first set so that the rod points at its closure's
  // anchor (the smallest rotation from its rest direction; a rod's spin about its own axis moves
  // nothing), and its rate set to zero (the rods weigh 0.09-0.18 kg). qpos() then holds the rods
  // as placed. Without rods it is Update().
  void UpdatePlacingRods(const Eigen::Ref<const Eigen::VectorXd>& qpos,
                         const Eigen::Ref<const Eigen::VectorXd>& qvel);

  Eigen::Vector3d com_position_W() const;
  Eigen::Vector3d com_velocity_W() const;
  FramePose site_pose(int site_id) const;
  Eigen::Vector3d site_linear_velocity_W(int site_id);

  // d(CoM)/d(qvel), 3 x nv. Computed on first use after Update() and kept: the reference stays
  // valid, and repeated queries cost nothing, until the next Update().
  const Jacobian3& com_jacobian_W();
  // Linear (rows 0-2) and angular (rows 3-5) Jacobian of a site, 6 x nv; cached per site like
  // the CoM Jacobian.
  const Jacobian6& site_jacobian_W(int site_id);
  // Whole-body angular momentum about a point, in W (kg m^2/s). This is what the ALIP state
  // estimate uses: unlike the CoM velocity, it does not jump when a heavy leg swings.
  Eigen::Vector3d angular_momentum_about_W(const Eigen::Vector3d& point_W) const;

  // Inverse dynamics at the state of the last Update(): the generalized force
  // M(q) qacc + c(q, qvel) (c: Coriolis, centrifugal and gravity; no passive, actuator or contact
  // force), nv, in qvel's coordinates. It reuses the kinematics already computed by Update() (no
  // second pass over the tree). kRigidBody is MuJoCo's mj_rne on a separately updated mjData
  // (the links only); kWithArmature adds the joints' armature (reflected rotor inertia) times
  // qacc, which MuJoCo's mass matrix qM includes: then it equals qM qacc + qfrc_bias.
  // The returned vector is overwritten by the next call.
  enum class Armature { kRigidBody, kWithArmature };
  const Eigen::VectorXd& InverseDynamics(const Eigen::Ref<const Eigen::VectorXd>& qacc,
                                         Armature armature = Armature::kRigidBody);

  const RobotModel& model() const { return *model_; }
  const mjData& data() const { return data_.mj(); }
  // A loop closure's two anchors' point Jacobians (3 x nv each, at the state of the last
  // Update()); the closure's rows, as MuJoCo's, are body1's minus body2's.
  void ClosureAnchorJacobians_W(const LoopClosure& closure, Jacobian3* body1_anchor,
                                Jacobian3* body2_anchor) const;
  const Eigen::VectorXd& qpos() const { return qpos_; }
  const Eigen::VectorXd& qvel() const { return qvel_; }

 private:
  // Update()'s work on the state already in data_.
  void ComputeFromData();

  const RobotModel* model_;
  RobotData data_;
  Eigen::VectorXd qpos_;
  Eigen::VectorXd qvel_;
  Jacobian3 com_jacobian_;
  bool com_jacobian_valid_ = false;
  std::vector<Jacobian6> site_jacobians_;  // one per site of the model
  std::vector<char> site_jacobian_valid_;  // for the state of the last Update()
  Eigen::VectorXd generalized_force_;      // InverseDynamics' result
  int root_body_;
  Eigen::Matrix<double, 6, 1> momentum_ = Eigen::Matrix<double, 6, 1>::Zero();  // ang at c0; lin
};

// Orientation error of the paper (quaternion form): e = eta_d eps - eta eps_d + eps_d x eps, for
// the current orientation (eta, eps) and the desired (eta_d, eps_d), both in W. For a small
// rotation error it equals half the rotation vector that takes the desired orientation to the
// current one, so the task velocity w_d - K e drives the error to zero.
Eigen::Vector3d QuaternionError(const Eigen::Quaterniond& current_W,
                                const Eigen::Quaterniond& desired_W);

// Yaw (rad) of a rotation's x axis in the world's horizontal plane.
double YawOf(const Eigen::Matrix3d& rotation_W);

}  // namespace lipwalk::robot
