#include "trajectory/swing_trajectory.h"

namespace lipwalk::trajectory {

double SwingTrajectory::Phase(double t_s) const {
  // `!(x > y)` rather than `x <= y` so that NaN durations and times take the safe branch.
  if (!(duration_s >= kMinSwingDuration_s)) return 1.0;
  if (!(t_s > 0.0)) return 0.0;
  if (t_s >= duration_s) return 1.0;
  return t_s / duration_s;
}

SwingSample SwingTrajectory::Evaluate(double t_s) const {
  const double s = Phase(t_s);
  // Outside the open interval the foot is held at an end point, so its time derivatives are 0
  // (and the profiles' derivatives there are 0 anyway, so nothing jumps at the clamp).
  const bool moving = s > 0.0 && s < 1.0;
  const double ds_dt = moving ? 1.0 / duration_s : 0.0;

  SwingSample sample;
  const Eigen::Vector2d start_xy = liftoff_W.head<2>();
  const Eigen::Vector2d travel_xy = target_xy_W - start_xy;
  // Blended rather than start + travel b so that the end points are hit exactly, bit for bit.
  const double b = Bezier(kSmoothstepControl, s);
  sample.position_W.head<2>() = (1.0 - b) * start_xy + b * target_xy_W;
  sample.velocity_W.head<2>() = travel_xy * (Bezier(kSmoothstepControl, s, 1) * ds_dt);
  sample.acceleration_W.head<2>() = travel_xy * (Bezier(kSmoothstepControl, s, 2) * ds_dt * ds_dt);

  // Vertical: two quintic segments, each flat (zero velocity and acceleration) at its ends, so
  // the apex is the maximum (for a clearance above both ends) and the profile is C2 across it.
  const double start_z = liftoff_W.z();
  const bool rising = s < 0.5;
  const double apex_z = ApexZ();
  const double from_z = rising ? start_z : apex_z;
  const double to_z = rising ? apex_z : landing_z_m;
  const std::array<double, 6> vertical = {from_z, from_z, from_z, to_z, to_z, to_z};
  const double sigma = rising ? 2.0 * s : 2.0 * s - 1.0;
  const double dsigma_dt = 2.0 * ds_dt;
  sample.position_W.z() = Bezier(vertical, sigma);
  sample.velocity_W.z() = Bezier(vertical, sigma, 1) * dsigma_dt;
  sample.acceleration_W.z() = Bezier(vertical, sigma, 2) * dsigma_dt * dsigma_dt;
  return sample;
}

}  // namespace lipwalk::trajectory
