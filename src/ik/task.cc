#include "ik/task.h"

#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

#include "common/error.h"

namespace lipwalk::ik {

Task::Task(std::string name, int rows, double weight, double gain_per_s)
    : name_(std::move(name)), weights_(rows, weight), gains_per_s_(rows, gain_per_s) {
  if (rows <= 0) throw InputError("ik task " + name_ + ": needs at least one row");
}

Task::Task(std::string name, std::vector<int> coordinate_dofs, double weight, double gain_per_s)
    : name_(std::move(name)),
      weights_(coordinate_dofs.size(), weight),
      gains_per_s_(coordinate_dofs.size(), gain_per_s),
      coordinate_dofs_(std::move(coordinate_dofs)) {
  if (coordinate_dofs_.empty()) throw InputError("ik task " + name_ + ": selects no coordinate");
}

void Task::set_weight(double weight) {
  for (double& w : weights_) w = weight;
}

void Task::set_gain(double gain_per_s) {
  for (double& k : gains_per_s_) k = gain_per_s;
}

void Task::ComputeTargetVelocity(robot::Kinematics& /*kinematics*/,
                                 Eigen::Ref<Eigen::VectorXd> /*target_velocity*/) {
  throw std::logic_error("ik task " + name_ + ": a dense task gives v through Compute()");
}

void Task::ValueDifference(const Eigen::Ref<const Eigen::VectorXd>& to,
                           const Eigen::Ref<const Eigen::VectorXd>& from,
                           Eigen::Ref<Eigen::VectorXd> difference) const {
  difference = to - from;
}

void Task::FillSelection(Eigen::Ref<RowMajorMatrix> jacobian) const {
  jacobian.setZero();
  for (int row = 0; row < rows(); ++row) jacobian(row, coordinate_dofs_[row]) = 1.0;
}

void WriteSiteJacobian(robot::Kinematics& kinematics, int site_id, bool angular,
                       Eigen::Ref<RowMajorMatrix> destination) {
  const int nv = kinematics.model().nv();
  if (destination.outerStride() == nv) {
    // MuJoCo writes 3 x nv row-major: the stacked rows themselves.
    mj_jacSite(&kinematics.model().mj(), &kinematics.data(), angular ? nullptr : destination.data(),
               angular ? destination.data() : nullptr, site_id);
    return;
  }
  const robot::Jacobian6& jacobian = kinematics.site_jacobian_W(site_id);
  destination = angular ? jacobian.bottomRows<3>() : jacobian.topRows<3>();
}

Eigen::Vector3d RotationChange_W(const Eigen::Ref<const Eigen::VectorXd>& to_rowmajor,
                                 const Eigen::Ref<const Eigen::VectorXd>& from_rowmajor) {
  using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  const Eigen::Matrix3d to = Eigen::Map<const RowMajor3>(to_rowmajor.data());
  const Eigen::Matrix3d from = Eigen::Map<const RowMajor3>(from_rowmajor.data());
  const Eigen::AngleAxisd change(to * from.transpose());
  return change.angle() * change.axis();
}

}  // namespace lipwalk::ik
