#include "ik/term_registry.h"

#include <Eigen/Geometry>

#include "ik/com_task.h"
#include "ik/damping_task.h"
#include "ik/frame_contact_constraint.h"
#include "ik/frame_orientation_task.h"
#include "ik/frame_position_task.h"
#include "ik/joint_limit_constraint.h"
#include "ik/passive_joint_constraint.h"
#include "ik/point_coincidence_constraint.h"
#include "ik/posture_task.h"

namespace lipwalk::ik {

IkTermCatalog EveryTaskAndConstraintType(const robot::RobotModel& model, double dt_s) {
  using robot::Side;
  IkTermCatalog catalog;
  const mjModel& m = model.mj();

  auto com = std::make_unique<ComPositionTask>(2.0, 3.0);
  com->set_weight(2, 50.0);
  com->set_gain(2, 7.0);
  com->set_target(Eigen::Vector3d(0.05, -0.02, 0.9), Eigen::Vector3d(0.3, 0.1, -0.05));
  catalog.tasks.push_back(std::move(com));

  auto torso = std::make_unique<FrameOrientationTask>(model.torso_site(), 100.0, 20.0);
  torso->set_target(Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ())),
                    Eigen::Vector3d(0.0, 0.1, 0.3));
  catalog.tasks.push_back(std::move(torso));

  auto sole = std::make_unique<FramePositionTask>(model.sole_site(Side::kRight), 100.0, 30.0);
  sole->set_target(Eigen::Vector3d(0.2, -0.1, 0.05), Eigen::Vector3d(0.5, 0.0, 0.1));
  catalog.tasks.push_back(std::move(sole));

  auto posture = std::make_unique<JointPostureTask>(model, 0.01, 5.0);
  posture->set_arm_weight(1.0, 4.0);
  catalog.tasks.push_back(std::move(posture));

  catalog.tasks.push_back(std::make_unique<DampingTask>(model, 1e-3));

  catalog.constraints.push_back(
      std::make_unique<FrameContactConstraint>(model, model.sole_site(Side::kLeft)));
  catalog.constraints.push_back(
      std::make_unique<PassiveJointConstraint>(std::vector<robot::JointIndex>{
          model.leg(Side::kLeft, robot::kFootMotorA), model.leg(Side::kLeft, robot::kFootMotorB)}));
  catalog.constraints.push_back(std::make_unique<JointLimitConstraint>(model, dt_s));
  // A rod from the thigh to the foot of the free leg, as a closed chain would have it.
  BodyPoint thigh{m.jnt_bodyid[model.leg(Side::kRight, robot::kHipPitch).joint_id],
                  Eigen::Vector3d(0.06, 0.02, -0.10)};
  BodyPoint foot{m.jnt_bodyid[model.leg(Side::kRight, robot::kFootMotorA).joint_id],
                 Eigen::Vector3d(0.06, 0.0, 0.35)};
  catalog.constraints.push_back(std::make_unique<PointCoincidenceConstraint>(model, thigh, foot));
  return catalog;
}

}  // namespace lipwalk::ik
