#pragma once
// One instance of every task and constraint type of src/ik, on frames and joints of a model,
// with weights, gains and targets away from the defaults. The generic tests
// (tests/ik/task_jacobian_test.cc) loop over these lists, so a type registered here is tested by
// construction: adding a task or constraint = its file plus one line here.

#include <memory>
#include <vector>

#include "ik/constraint.h"
#include "ik/task.h"
#include "robot/robot_model.h"

namespace lipwalk::ik {

struct IkTermCatalog {
  std::vector<std::unique_ptr<Task>> tasks;
  std::vector<std::unique_ptr<Constraint>> constraints;
};

IkTermCatalog EveryTaskAndConstraintType(const robot::RobotModel& model, double dt_s);

}  // namespace lipwalk::ik
