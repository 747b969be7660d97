#pragma once
// One objective of the QP inverse kinematics: rows J qdot ~ v of the least-squares cost
//
//   sum_r w_r (J_r qdot - v_r)^2,     v = v_d + K (target - current)   (per row r),
//
// for the current kinematics. A task has a row count fixed at construction, a weight w_r and a
// feedback gain K_r per row (set all rows at once, or one row: the CoM weights its height apart
// from the horizontal), and a target set through its own setters. IkSolver (ik/ik_solver.h)
// stacks the tasks it is given into one QP.
//
// Two kinds, chosen by the constructor:
//   - dense tasks (CoM, frames): the solver has Compute() write J and v straight into its stacked
//     rows, scales row r by sqrt(w_r) and forms H = A'A, g = -A'b;
//   - coordinate tasks (posture, damping): every row is one qvel coordinate (J a selection of
//     rows of the identity), so the solver adds w_r on the diagonal of H and -w_r v_r to g
//     without forming J. ComputeTargetVelocity() gives v.
//
// For the Jacobian tests every task also reports the task-space quantity that J differentiates
// (Value) and how two values differ on their manifold (ValueDifference): with q(t) moving at
// qvel, d/dt Value(q(t)) "=" J qvel in the sense of ValueDifference.
//
// Real time: Compute(), ComputeTargetVelocity() and the setters allocate nothing.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "robot/kinematics.h"

namespace lipwalk::ik {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class Task {
 public:
  virtual ~Task() = default;
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  const std::string& name() const { return name_; }
  int rows() const { return static_cast<int>(weights_.size()); }

  double weight(int row) const { return weights_[row]; }
  double gain_per_s(int row) const { return gains_per_s_[row]; }
  void set_weight(double weight);  // every row
  void set_weight(int row, double weight) { weights_[row] = weight; }
  void set_gain(double gain_per_s);  // every row
  void set_gain(int row, double gain_per_s) { gains_per_s_[row] = gain_per_s; }

  // Coordinate tasks: the qvel index that row r selects. Empty for a dense task.
  bool is_coordinate_task() const { return !coordinate_dofs_.empty(); }
  int coordinate_dof(int row) const { return coordinate_dofs_[row]; }

  // J (rows x nv, in W, on MuJoCo's qvel) and v (rows), unweighted, for the kinematics as last
  // updated. Every task implements it (a coordinate task writes its selection matrix); the
  // solver calls it for dense tasks only.
  virtual void Compute(robot::Kinematics& kinematics, Eigen::Ref<RowMajorMatrix> jacobian,
                       Eigen::Ref<Eigen::VectorXd> target_velocity) = 0;
  // v alone (rows), for coordinate tasks (the solver calls it for them only); a dense task
  // throws std::logic_error.
  virtual void ComputeTargetVelocity(robot::Kinematics& kinematics,
                                     Eigen::Ref<Eigen::VectorXd> target_velocity);

  // The task-space quantity J differentiates (value_size() numbers; for the tests).
  virtual int value_size() const { return rows(); }
  virtual void Value(const robot::Kinematics& kinematics,
                     Eigen::Ref<Eigen::VectorXd> value) const = 0;
  // The change (rows) that takes `from` to `to`: plain subtraction unless overridden.
  virtual void ValueDifference(const Eigen::Ref<const Eigen::VectorXd>& to,
                               const Eigen::Ref<const Eigen::VectorXd>& from,
                               Eigen::Ref<Eigen::VectorXd> difference) const;

 protected:
  // A dense task.
  Task(std::string name, int rows, double weight, double gain_per_s);
  // A coordinate task on these qvel indices (one row each).
  Task(std::string name, std::vector<int> coordinate_dofs, double weight, double gain_per_s);

  // Writes the selection matrix of a coordinate task into `jacobian`.
  void FillSelection(Eigen::Ref<RowMajorMatrix> jacobian) const;

 private:
  std::string name_;
  std::vector<double> weights_;
  std::vector<double> gains_per_s_;
  std::vector<int> coordinate_dofs_;
};

// Rows of a site's Jacobian written straight into `destination` (3 x nv) when its rows are
// contiguous, through the kinematics' buffer otherwise. `angular`: the rotational rows.
void WriteSiteJacobian(robot::Kinematics& kinematics, int site_id, bool angular,
                       Eigen::Ref<RowMajorMatrix> destination);

// The rotation vector (rad) of R_to R_from' read from two row-major 3x3 matrices stored as 9
// numbers: the world-frame change of orientation, for orientation ValueDifference()s.
Eigen::Vector3d RotationChange_W(const Eigen::Ref<const Eigen::VectorXd>& to_rowmajor,
                                 const Eigen::Ref<const Eigen::VectorXd>& from_rowmajor);

}  // namespace lipwalk::ik
