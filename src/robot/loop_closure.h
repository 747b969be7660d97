#pragma once
// Closed kinematic chains (MuJoCo `connect` equalities, as in Digit v3's achilles and toe rods):
// their residuals, a damped least-squares solve of the closures over chosen dofs, placing a
// model's feet on the floor, and a short PD-hold check that a pose settles. Model-agnostic: it
// works on any mjModel; nothing here assumes digit_like's joint names.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace lipwalk::robot {

// World-frame residual p1 - p2 (m) of every active `connect` equality, 3 entries per equality
// in equality order; p1/p2 are body1's/body2's anchors. Runs mj_kinematics on `d` first.
std::vector<double> ConnectResiduals_m(const mjModel* m, mjData* d);

// The largest residual norm (m) over the connect equalities (0 if there are none).
double MaxConnectResidual_m(const mjModel* m, mjData* d);

// Dofs a closure solve may move: every hinge/slide/ball dof not driven by an actuator and not of
// a free joint (on Digit v3: shin, tarsus, heel spring, toe pitch/roll and the rod balls).
std::vector<int> PassiveDofs(const mjModel* m);

struct ClosureSolveResult {
  int iterations = 0;
  double initial_residual_m = 0;  // max connect residual norm before / after
  double final_residual_m = 0;
  double final_extra_residual = 0;  // max |entry| of the extra rows (0 without them)
  bool converged = false;
};

// Optional extra rows solved together with the closures (e.g. "feet level"): fills the residual
// r and its Jacobian J over `dofs` (columns in `dofs` order). Kinematics and mj_comPos are
// current when it is called.
using ExtraRows = std::function<void(const mjModel* m, const mjData* d,
                                     const std::vector<int>& dofs, Eigen::VectorXd* r,
                                     Eigen::MatrixXd* J)>;

// Damped least squares on the connect residuals, moving only `dofs` (qpos in `d` is the start
// and receives the solution): dq = -J^T (J J^T + lambda^2 I)^-1 r, J = J_body1(p1) - J_body2(p2)
// restricted to `dofs`, until the max residual is below `tolerance_m` (and every extra row's
// |residual| below it too, in the extra rows' units).
ClosureSolveResult SolveConnectClosures(const mjModel* m, mjData* d, const std::vector<int>& dofs,
                                        double tolerance_m = 1e-9, int max_iterations = 100,
                                        double damping = 1e-6, const ExtraRows& extra = {});

// The lowest world z (m) over the corners of the given box geoms (runs mj_kinematics).
double LowestBoxCorner_m(const mjModel* m, mjData* d, const std::vector<int>& box_geoms);

// Moves the free joint's z so that the lowest corner of `box_geoms` sits at z = 0. Returns the
// shift applied (m). Throws lipwalk::InputError if the model has no free joint first.
double PlaceOnFloor(const mjModel* m, mjData* d, const std::vector<int>& box_geoms);

// What a PD hold of a pose did over a simulated interval.
struct HoldReport {
  double duration_s = 0;
  double max_closure_residual_m = 0;   // over every step
  double final_closure_residual_m = 0;
  double base_drop_m = 0;              // base z at start minus at end
  double max_foot_slip_m = 0;          // largest horizontal displacement of a foot geom
  double max_torque_fraction = 0;      // |ctrl| / ctrl limit, largest over motors and steps
  bool fell = false;                   // base dropped more than 0.15 m
};

// Simulates `duration_s` from `d`'s state, each step setting every motor's ctrl to an explicit PD
// on its joint, kp (q_target - q) - kd qdot (joint side, N m), over the gear and clamped to the
// ctrl range. q_target: the joints' qpos at the start. kp_Nm_per_rad/kd are per actuator.
HoldReport SimulatePdHold(const mjModel* m, mjData* d, const std::vector<double>& kp_Nm_per_rad,
                          const std::vector<double>& kd_Nms_per_rad, double duration_s,
                          const std::vector<int>& foot_geoms);

// Replaces the text between "<!-- stand:begin -->" and "<!-- stand:end -->" in the XML file
// `path` with a `<key name="stand" qpos="..."/>` line. Throws InputError naming the file if it
// cannot be read or lacks the markers.
void WriteStandKeyframe(const std::string& path, const std::vector<double>& qpos);

}  // namespace lipwalk::robot
