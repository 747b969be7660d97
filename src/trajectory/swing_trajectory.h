#pragma once
// The swing-foot trajectory: where the sole of the swing foot should be, and how fast it should
// move, at time t into the step. The walking controller evaluates it every control tick with the
// footstep target of that tick (the footstep law re-plans the landing point as the step
// progresses), so the trajectory is a small value type whose shape depends on the target only
// through the phase s = t / T:
//
//   horizontal  p_xy(s) = start_xy + (target_xy - start_xy) b(s),
//   vertical    z(s)    = piecewise Bezier start_z -> apex (s = 1/2) -> landing (s = 1),
//
// with b the quintic smoothstep Bezier (control points 0 0 0 1 1 1): b(0) = 0, b(1) = 1 and zero
// first and second derivatives at both ends. A target that moves mid-swing therefore moves the
// foot by (target change) * b(s): no jump at lift-off, and wherever the target is, the foot
// arrives at it at s = 1 with zero velocity and zero acceleration (a soft touchdown).
//
// Frames and units: W is the world frame, z up, the floor at z = 0; lengths in m, times in s.
// Nothing here allocates.

#include <Eigen/Core>
#include <algorithm>

#include <array>
#include <cstddef>

namespace lipwalk::trajectory {

// Binomial coefficient C(n, k) for the small degrees of a trajectory Bezier.
constexpr double Binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double c = 1.0;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

// The derivative of order `order` (0 = the curve itself) of the Bezier curve with the given
// control points, at parameter s in [0, 1], with respect to s. Point is a scalar or a fixed-size
// Eigen vector. Uses d^k/ds^k B(s) = n!/(n-k)! sum_i (Delta^k P)_i B_{i,n-k}(s), the forward
// differences of the control points weighted by the Bernstein basis of degree n - k; an order
// above the degree gives zero.
template <typename Point, std::size_t kCount>
Point Bezier(const std::array<Point, kCount>& control, double s, int order = 0) {
  static_assert(kCount >= 1, "a Bezier curve needs at least one control point");
  constexpr int degree = static_cast<int>(kCount) - 1;
  // Multiplying by 0 gives a zero of the right type for scalars and Eigen vectors alike (a
  // default-constructed Eigen vector is uninitialized).
  const Point zero = control[0] * 0.0;
  if (order < 0 || order > degree) return zero;
  std::array<Point, kCount> differences = control;
  for (int k = 0; k < order; ++k) {
    for (int i = 0; i < degree - k; ++i) differences[i] = differences[i + 1] - differences[i];
  }
  const int reduced = degree - order;
  double scale = 1.0;
  for (int k = 0; k < order; ++k) scale *= degree - k;
  const double one_minus_s = 1.0 - s;
  Point sum = zero;
  for (int i = 0; i <= reduced; ++i) {
    double basis = Binomial(reduced, i);
    for (int j = 0; j < i; ++j) basis *= s;
    for (int j = 0; j < reduced - i; ++j) basis *= one_minus_s;
    sum += basis * differences[i];
  }
  return scale * sum;
}

// The quintic smoothstep b(s) = 10 s^3 - 15 s^4 + 6 s^5 as a Bezier: it rises from 0 to 1 with
// zero velocity and acceleration at both ends, so a foot driven by it starts and stops gently.
inline constexpr std::array<double, 6> kSmoothstepControl = {0.0, 0.0, 0.0, 1.0, 1.0, 1.0};

// Below this duration a swing is treated as already over: dividing by T would turn rounding
// into arbitrarily large velocities.
inline constexpr double kMinSwingDuration_s = 1e-6;

// Position, velocity and acceleration of the sole, in W.
struct SwingSample {
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_W = Eigen::Vector3d::Zero();
};

// One swing, lift-off to touchdown. Retargeting is assigning target_xy_W (or landing_z_m) before
// the next Evaluate; the other fields are fixed at lift-off.
struct SwingTrajectory {
  Eigen::Vector3d liftoff_W = Eigen::Vector3d::Zero();    // the sole where the swing starts
  Eigen::Vector2d target_xy_W = Eigen::Vector2d::Zero();  // where it lands [u_x, u_y]
  // Height of the sole at mid-swing (s = 1/2, where the vertical velocity is 0) above the higher
  // of its lift-off and landing heights: relative, so that the swing is the same on a step or a
  // slope, and in an estimated frame whose height drifts.
  double clearance_m = 0.1;
  // Height of the sole at touchdown: a little below the floor (e.g. -3 mm) so that the foot is
  // sure to make contact even when the stance leg sags, reached with zero vertical velocity.
  double landing_z_m = -0.003;
  double duration_s = 0.4;  // T

  // The sole at t_s into the swing. Outside [0, T] it holds the end point, at rest; a NaN time
  // is treated as the lift-off instant, and a duration below kMinSwingDuration_s as a swing that
  // has already landed.
  SwingSample Evaluate(double t_s) const;
  // The sole's height at mid-swing, in W.
  double ApexZ() const { return std::max(liftoff_W.z(), landing_z_m) + clearance_m; }
  // The phase s = t / T clamped to [0, 1], with the conventions of Evaluate.
  double Phase(double t_s) const;
};

}  // namespace lipwalk::trajectory
