#pragma once
// Stage 5 of the controller: the task-space references the IK tracks. Standing: both feet fixed,
// the CoM held where it started. Stepping: the CoM keeps its LIP motion horizontally (footstep
// placement, not the IK, steers it) at height z0 over the stance foot; the torso is upright along
// the commanded heading; the swing foot follows a Bezier curve from lift-off to the landing point,
// its horizontal motion done early (gait.swing_horizontal_finish_phase) so that it arrives over
// the target before it can touch, landing along the heading it will have at touchdown. On uneven
// ground (the ground plane of GroundEstimator): the CoM is z0 above the ground under it, the
// landing point and the sole's tilt on the plane, the apex clearance above the higher end, and
// a foot that has not touched by the planned touchdown keeps descending (ground.late_descent_mps).

#include <Eigen/Core>

#include "control/walking_settings.h"
#include "ik/qp_ik.h"
#include "trajectory/swing_trajectory.h"

namespace lipwalk::control {

class TaskReferences {
 public:
  explicit TaskReferences(const GaitSettings& gait, const GroundSettings& ground = {});

  // A new swing starts at `liftoff_W` and lasts `duration_s`.
  void StartSwing(const Eigen::Vector3d& liftoff_W, double duration_s);
  // Timing adaptation moved the touchdown: the swing's path is stretched (or shortened) to it.
  void SetSwingDuration(double duration_s) { swing_.duration_s = duration_s; }
  // How far below the ground the swing target ends (from the next SetLanding on).
  void SetLandingDepth(double depth_m) { landing_depth_m_ = depth_m; }
  double landing_depth_m() const { return landing_depth_m_; }
  // The landing point: `u_H` from the stance foot in the planning heading frame R_WH, on the
  // ground plane through the stance foot with gradient `ground_slope_W` (dz/dx, dz/dy).
  void SetLanding(const Eigen::Vector3d& stance_foot_W, const Eigen::Matrix2d& R_WH,
                  const Eigen::Vector2d& u_H,
                  const Eigen::Vector2d& ground_slope_W = Eigen::Vector2d::Zero());

  struct Standing {
    Eigen::Vector3d com_W;  // held where it was at the start
  };
  struct Stepping {
    robot::Side stance;
    Eigen::Vector3d com_W;  // measured
    Eigen::Vector3d stance_foot_W;
    Eigen::Vector2d com_velocity_H;  // LIP velocities (sagittal, frontal)
    double swing_time_s;
    double touchdown_heading_rad;
    double ground_height_m;          // the ground the CoM height is referenced to, under the CoM
    Eigen::Vector2d ground_slope_W;  // dz/dx, dz/dy
    Eigen::Vector2d com_velocity_W;  // measured, horizontal: the CoM moves along the plane
  };
  void FillStanding(const Standing& state, double heading_rad, double yaw_rate_radps,
                    ik::IkTargets* targets) const;
  void FillStepping(const Stepping& state, double heading_rad, double yaw_rate_radps,
                    ik::IkTargets* targets);

  const Eigen::Vector3d& swing_target_W() const { return swing_target_W_; }
  const Eigen::Vector3d& swing_reference_W() const { return swing_reference_W_; }

 private:
  GaitSettings gait_;
  GroundSettings ground_;
  trajectory::SwingTrajectory swing_;
  Eigen::Vector2d ground_slope_W_ = Eigen::Vector2d::Zero();  // of the last SetLanding
  double landing_depth_m_ = 0.0;
  Eigen::Vector3d swing_target_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d swing_reference_W_ = Eigen::Vector3d::Zero();
};

}  // namespace lipwalk::control
