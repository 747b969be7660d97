#include "ik/damping_task.h"

#include <numeric>
#include <vector>

namespace lipwalk::ik {
namespace {

std::vector<int> EveryDof(int nv) {
  std::vector<int> dofs(nv);
  std::iota(dofs.begin(), dofs.end(), 0);
  return dofs;
}

}  // namespace

DampingTask::DampingTask(const robot::RobotModel& model, double weight)
    : Task("damping", EveryDof(model.nv()), weight, 0.0), model_(&model) {}

void DampingTask::Compute(robot::Kinematics& kinematics, Eigen::Ref<RowMajorMatrix> jacobian,
                          Eigen::Ref<Eigen::VectorXd> target_velocity) {
  FillSelection(jacobian);
  ComputeTargetVelocity(kinematics, target_velocity);
}

void DampingTask::ComputeTargetVelocity(robot::Kinematics& /*kinematics*/,
                                        Eigen::Ref<Eigen::VectorXd> target_velocity) {
  target_velocity.setZero();
}

int DampingTask::value_size() const { return model_->nq(); }

void DampingTask::Value(const robot::Kinematics& kinematics,
                        Eigen::Ref<Eigen::VectorXd> value) const {
  value = kinematics.qpos();
}

void DampingTask::ValueDifference(const Eigen::Ref<const Eigen::VectorXd>& to,
                                  const Eigen::Ref<const Eigen::VectorXd>& from,
                                  Eigen::Ref<Eigen::VectorXd> difference) const {
  mj_differentiatePos(&model_->mj(), difference.data(), 1.0, from.data(), to.data());
}

}  // namespace lipwalk::ik
