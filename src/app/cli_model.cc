// `lipwalk model stand`: solves Digit v3's stand keyframe (nominal pose, loop closures closed by
// damped least squares over the passive joints, feet on the floor), checks that a PD hold of it
// settles, prints the numbers as JSON and, with --write, writes the keyframe into the scene file.

#include <nlohmann/json.hpp>
#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "common/error.h"
#include "robot/digit_v3.h"
#include "robot/loop_closure.h"

namespace lipwalk::app {
namespace {

using nlohmann::json;

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

std::unique_ptr<mjModel, ModelDeleter> LoadScene(const std::string& path) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (m == nullptr) throw InputError("--scene '" + path + "': " + error);
  return std::unique_ptr<mjModel, ModelDeleter>(m);
}

void RunStand(const std::string& scene, bool write, double hold_s, bool nominal_toes) {
  auto m = LoadScene(scene);
  const robot::StandSolve solve = robot::SolveDigitV3Stand(m.get(), !nominal_toes);

  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  mju_copy(d->qpos, solve.qpos.data(), m->nq);
  const std::vector<int> feet = robot::DigitV3FootGeoms(m.get());
  const std::vector<double> residuals = robot::ConnectResiduals_m(m.get(), d.get());
  json per_closure = json::object();
  for (int eq = 0, row = 0; eq < m->neq; ++eq) {
    if (m->eq_type[eq] != mjEQ_CONNECT) continue;
    per_closure[mj_id2name(m.get(), mjOBJ_EQUALITY, eq)] =
        std::hypot(residuals[row], residuals[row + 1], residuals[row + 2]);
    row += 3;
  }
  std::vector<double> kp, kd;
  robot::DigitV3HoldGains(m.get(), &kp, &kd);
  const robot::HoldReport hold = robot::SimulatePdHold(m.get(), d.get(), kp, kd, hold_s, feet);

  json out = {
      {"scene", scene},
      {"closure_solve",
       {{"iterations", solve.closure.iterations},
        {"converged", solve.closure.converged},
        {"initial_max_residual_m", solve.closure.initial_residual_m},
        {"final_max_residual_m", solve.closure.final_residual_m},
        {"final_max_foot_tilt_rad", solve.closure.final_extra_residual},
        {"max_toe_motor_change_rad", solve.max_toe_motor_change_rad},
        {"residual_m", per_closure}}},
      {"floor_shift_m", solve.floor_shift_m},
      {"qpos", solve.qpos},
      {"pd_hold",
       {{"duration_s", hold.duration_s},
        {"max_closure_residual_m", hold.max_closure_residual_m},
        {"final_closure_residual_m", hold.final_closure_residual_m},
        {"base_drop_m", hold.base_drop_m},
        {"max_foot_slip_m", hold.max_foot_slip_m},
        {"max_torque_fraction", hold.max_torque_fraction},
        {"fell", hold.fell}}},
  };
  std::cout << out.dump(2) << "\n";
  if (write) robot::WriteStandKeyframe(scene, solve.qpos);
}

}  // namespace

void RegisterModelCommand(CLI::App& app) {
  CLI::App* model = app.add_subcommand("model", "robot model tools");
  model->require_subcommand(1);
  CLI::App* stand = model->add_subcommand(
      "stand", "solve Digit v3's stand keyframe (loop closures, feet on the floor), check a PD hold");
  auto scene = std::make_shared<std::string>("models/scene_digit_v3.xml");
  auto write = std::make_shared<bool>(false);
  auto hold_s = std::make_shared<double>(1.0);
  auto nominal_toes = std::make_shared<bool>(false);
  stand->add_option("--scene", *scene, "scene XML (Digit v3 with stand:begin/end markers)")
      ->capture_default_str();
  stand->add_flag("--write", *write, "write the keyframe into the scene file");
  stand->add_option("--hold", *hold_s, "PD hold to simulate [s]")
      ->check(NonNegativeNumber())
      ->capture_default_str();
  stand->add_flag("--nominal-toes", *nominal_toes,
                  "keep the toe motors at the public nominal pose (feet pitched 1.5 deg) instead "
                  "of levelling the feet");
  stand->callback([scene, write, hold_s, nominal_toes] {
    RunStand(*scene, *write, *hold_s, *nominal_toes);
  });
}

}  // namespace lipwalk::app
