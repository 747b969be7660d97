#include "ik/constraint.h"

#include <utility>

#include "common/error.h"

namespace lipwalk::ik {

Constraint::Constraint(std::string name, int equality_rows, int inequality_rows, bool has_bounds)
    : name_(std::move(name)),
      equality_rows_(equality_rows),
      inequality_rows_(inequality_rows),
      has_bounds_(has_bounds) {
  if (equality_rows < 0 || inequality_rows < 0) {
    throw InputError("ik constraint " + name_ + ": negative row count");
  }
}

void Constraint::ComputeEqualities(robot::Kinematics& /*kinematics*/,
                                   Eigen::Ref<Eigen::MatrixXd> /*matrix*/,
                                   Eigen::Ref<Eigen::VectorXd> /*rhs*/) {}

void Constraint::ComputeInequalities(robot::Kinematics& /*kinematics*/,
                                     const Eigen::Ref<const Eigen::VectorXd>& /*qpos_reference*/,
                                     Eigen::Ref<Eigen::MatrixXd> /*matrix*/,
                                     Eigen::Ref<Eigen::VectorXd> /*lower*/,
                                     Eigen::Ref<Eigen::VectorXd> /*upper*/) {}

void Constraint::ComputeBounds(robot::Kinematics& /*kinematics*/,
                               const Eigen::Ref<const Eigen::VectorXd>& /*qpos_reference*/,
                               const char* /*pinned*/, Eigen::Ref<Eigen::VectorXd> /*lower*/,
                               Eigen::Ref<Eigen::VectorXd> /*upper*/) {}

void Constraint::Value(const robot::Kinematics& /*kinematics*/,
                       Eigen::Ref<Eigen::VectorXd> /*value*/) const {}

void Constraint::ValueDifference(const Eigen::Ref<const Eigen::VectorXd>& to,
                                 const Eigen::Ref<const Eigen::VectorXd>& from,
                                 Eigen::Ref<Eigen::VectorXd> difference) const {
  difference = to - from;
}

}  // namespace lipwalk::ik
