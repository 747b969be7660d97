#pragma once
// The ground under the robot, blind (no map): each touchdown's new stance sole is a foothold and
// the ground is the plane z = z_s + g . (xy - xy_s) through the stance sole s, its gradient g the
// least-squares fit of the last ground.footholds footholds. g is estimated only along the
// directions the footholds span by ground.min_spread_m (RMS; stepping in place leaves the
// fore-aft slope unobservable: level), and bounded by ground.max_slope_deg. The CoM height is
// referenced to the plane under the CoM; a jump of that plane at a touchdown (a step, a bump, a
// new fit) is taken in over ground.height_filter_s, on a slope there is none. Fixed storage: no
// heap after construction.

#include <Eigen/Core>
#include <array>

#include "control/walking_settings.h"

namespace lipwalk::control {

class GroundEstimator {
 public:
  explicit GroundEstimator(const GroundSettings& settings);

  // Standing on both soles: they are the first footholds; `stance_W` is the stance sole.
  void Reset(const Eigen::Vector3d& left_sole_W, const Eigen::Vector3d& right_sole_W,
             const Eigen::Vector3d& stance_W);
  // At touchdown: the new stance sole, and the CoM (the height reference does not jump there).
  void OnTouchdown(const Eigen::Vector3d& stance_W, const Eigen::Vector2d& com_xy_W);
  // ground.foothold_delay_s later, the sole flat on the ground: the foothold, and the new fit.
  void OnSettled(const Eigen::Vector3d& stance_W, const Eigen::Vector2d& com_xy_W);
  // Every tick: the height reference's jump decays.
  void Update(double dt_s);

  // dz/dx, dz/dy of the ground in W (zero with ground.adapt off).
  const Eigen::Vector2d& slope() const { return slope_; }
  // The ground plane's height at `xy_W`, through the stance sole `stance_W` (as measured now).
  double PlaneHeightAt(const Eigen::Vector3d& stance_W, const Eigen::Vector2d& xy_W) const;
  // The ground the CoM height is referenced to: the plane plus the decaying jump.
  double ReferenceHeightAt(const Eigen::Vector3d& stance_W, const Eigen::Vector2d& xy_W) const {
    return PlaneHeightAt(stance_W, xy_W) + height_offset_m_;
  }
  double height_offset_m() const { return height_offset_m_; }
  int foothold_count() const { return count_; }

  // The fit alone: the gradient of the least-squares plane through `points`, along the
  // directions they span by min_spread_m (RMS) and zero across the others, its norm bounded by
  // tan(max_slope_deg). Exact for points on a plane that span both directions.
  static Eigen::Vector2d FitSlope(const Eigen::Vector3d* points, int count, double min_spread_m,
                                  double max_slope_deg);

 private:
  void AddFoothold(const Eigen::Vector3d& sole_W);
  void MoveStance(const Eigen::Vector3d& stance_W, const Eigen::Vector2d& com_xy_W, bool refit);

  GroundSettings settings_;
  std::array<Eigen::Vector3d, GroundSettings::kMaxFootholds> footholds_{};
  int count_ = 0;
  int next_ = 0;  // ring buffer: where the next foothold goes
  Eigen::Vector2d slope_ = Eigen::Vector2d::Zero();
  Eigen::Vector3d stance_W_ = Eigen::Vector3d::Zero();
  double height_offset_m_ = 0.0;
};

}  // namespace lipwalk::control
