#include "robot/digit_v3.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"

namespace lipwalk::robot {
namespace {

struct NominalEntry {
  const char* joint;
  double q[4];  // hinge: q[0]; ball: w x y z
};

// roadrunner's MjDigitSim reset pose (facts sheet section 10), loop-consistent to 0.011 mm.
const NominalEntry kNominal[] = {
    {"left-leg/hip-roll", {0.333020}},
    {"left-leg/hip-yaw", {-0.026618}},
    {"left-leg/hip-pitch", {0.192370}},
    {"left-leg/achilles-rod", {0.993410, -0.001041, 0.001825, 0.114598}},
    {"left-leg/knee", {0.228971}},
    {"left-leg/shin", {0.001485}},
    {"left-leg/tarsus", {-0.231456}},
    {"left-leg/heel-spring", {0.000456}},
    {"left-leg/toe-a", {-0.012973}},
    {"left-leg/toe-a-rod", {0.989328, 0.145525, 0.001736, 0.007087}},
    {"left-leg/toe-b", {-0.020385}},
    {"left-leg/toe-b-rod", {0.988035, 0.153877, 0.000066, 0.010391}},
    {"left-leg/toe-pitch", {-0.003528}},
    {"left-leg/toe-roll", {-0.055499}},
    {"left-arm/shoulder-roll", {-0.105543}},
    {"left-arm/shoulder-pitch", {0.894853}},
    {"left-arm/shoulder-yaw", {-0.008638}},
    {"left-arm/elbow", {0.344780}},
    {"right-leg/hip-roll", {-0.333020}},
    {"right-leg/hip-yaw", {0.026620}},
    {"right-leg/hip-pitch", {-0.192382}},
    {"right-leg/achilles-rod", {0.993410, 0.001045, 0.001825, -0.114599}},
    {"right-leg/knee", {-0.228971}},
    {"right-leg/shin", {-0.001486}},
    {"right-leg/tarsus", {0.231455}},
    {"right-leg/heel-spring", {-0.000453}},
    {"right-leg/toe-a", {0.014130}},
    {"right-leg/toe-a-rod", {0.989324, -0.145522, 0.001802, -0.007677}},
    {"right-leg/toe-b", {0.019377}},
    {"right-leg/toe-b-rod", {0.988041, -0.153872, 0.000013, -0.009871}},
    {"right-leg/toe-pitch", {0.002369}},
    {"right-leg/toe-roll", {0.055556}},
    {"right-arm/shoulder-roll", {0.105445}},
    {"right-arm/shoulder-pitch", {-0.894890}},
    {"right-arm/shoulder-yaw", {0.008860}},
    {"right-arm/elbow", {-0.344723}},
};

int RequireId(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw InputError("Digit v3 model: no " + std::string(type == mjOBJ_JOINT ? "joint" : "geom") + " named '" + name + "'");
  return id;
}

}  // namespace

std::vector<double> DigitV3NominalQpos(const mjModel* m) {
  std::vector<double> qpos(m->qpos0, m->qpos0 + m->nq);
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_FREE) continue;
    const int a = m->jnt_qposadr[j];
    const double base[7] = {0, 0, 1, 1, 0, 0, 0};
    for (int k = 0; k < 7; ++k) qpos[a + k] = base[k];
  }
  for (const NominalEntry& entry : kNominal) {
    const int j = RequireId(m, mjOBJ_JOINT, entry.joint);
    const int a = m->jnt_qposadr[j];
    const int n = m->jnt_type[j] == mjJNT_BALL ? 4 : 1;
    for (int k = 0; k < n; ++k) qpos[a + k] = entry.q[k];
    if (n == 4) mju_normalize4(&qpos[a]);  // the sheet's 6-digit quaternions
  }
  return qpos;
}

std::vector<int> DigitV3FootGeoms(const mjModel* m) {
  return {RequireId(m, mjOBJ_GEOM, "left-foot"), RequireId(m, mjOBJ_GEOM, "right-foot")};
}

StandSolve SolveDigitV3Stand(const mjModel* m, bool level_feet) {
  StandSolve solve;
  mjData* d = mj_makeData(m);
  const std::vector<double> nominal = DigitV3NominalQpos(m);
  mju_copy(d->qpos, nominal.data(), m->nq);
  // The springs (shin, heel) stay at their nominal, unloaded angles: otherwise the minimum-norm
  // step would spread the levelling over them and pre-load the keyframe.
  std::vector<int> dofs;
  std::vector<int> springs;
  for (const char* spring : {"left-leg/shin", "left-leg/heel-spring", "right-leg/shin", "right-leg/heel-spring"})
    springs.push_back(m->jnt_dofadr[RequireId(m, mjOBJ_JOINT, spring)]);
  for (int v : PassiveDofs(m))
    if (std::find(springs.begin(), springs.end(), v) == springs.end()) dofs.push_back(v);
  const std::vector<int> feet = DigitV3FootGeoms(m);
  std::vector<int> toe_qpos;
  ExtraRows level;
  if (level_feet) {
    for (const char* toe : {"left-leg/toe-a", "left-leg/toe-b", "right-leg/toe-a", "right-leg/toe-b"}) {
      const int j = RequireId(m, mjOBJ_JOINT, toe);
      dofs.push_back(m->jnt_dofadr[j]);
      toe_qpos.push_back(m->jnt_qposadr[j]);
    }
    // Foot box z axis z_W = R e_z; a small world rotation w moves it by w x z_W, about
    // (w_y, -w_x) in x and y for z_W near vertical: rows x and y of the body's rotation Jacobian.
    level = [feet](const mjModel* m, const mjData* d, const std::vector<int>& cols,
                   Eigen::VectorXd* r, Eigen::MatrixXd* J) {
      r->resize(2 * feet.size());
      J->resize(2 * feet.size(), cols.size());
      std::vector<mjtNum> jacr(3 * m->nv);
      for (size_t f = 0; f < feet.size(); ++f) {
        const int g = feet[f];
        const mjtNum* R = d->geom_xmat + 9 * g;
        mj_jac(m, d, nullptr, jacr.data(), d->geom_xpos + 3 * g, m->geom_bodyid[g]);
        (*r)(2 * f) = R[2];
        (*r)(2 * f + 1) = R[5];
        for (size_t c = 0; c < cols.size(); ++c) {
          (*J)(2 * f, c) = jacr[1 * m->nv + cols[c]];
          (*J)(2 * f + 1, c) = -jacr[0 * m->nv + cols[c]];
        }
      }
    };
  }
  solve.closure = SolveConnectClosures(m, d, dofs, 1e-9, 100, 1e-6, level);
  for (int adr : toe_qpos)
    solve.max_toe_motor_change_rad =
        std::max(solve.max_toe_motor_change_rad, std::abs(d->qpos[adr] - nominal[adr]));
  solve.floor_shift_m = PlaceOnFloor(m, d, feet);
  solve.qpos.assign(d->qpos, d->qpos + m->nq);
  mj_deleteData(d);
  return solve;
}

void DigitV3HoldGains(const mjModel* m, std::vector<double>* kp, std::vector<double>* kd) {
  kp->assign(m->nu, 400);
  kd->assign(m->nu, 40);  // arms
  for (int a = 0; a < m->nu; ++a) {
    const std::string name = mj_id2name(m, mjOBJ_ACTUATOR, a) ? mj_id2name(m, mjOBJ_ACTUATOR, a) : "";
    auto ends = [&](const char* s) {
      const std::string t(s);
      return name.size() >= t.size() && name.compare(name.size() - t.size(), t.size(), t) == 0;
    };
    if (ends("hip-roll") || ends("hip-pitch")) (*kp)[a] = 600, (*kd)[a] = 60;
    else if (ends("hip-yaw")) (*kp)[a] = 300, (*kd)[a] = 20;
    else if (ends("knee")) (*kp)[a] = 1400, (*kd)[a] = 120;
    else if (ends("toe-a") || ends("toe-b")) (*kp)[a] = 400, (*kd)[a] = 60;
  }
}

}  // namespace lipwalk::robot
