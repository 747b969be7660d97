#include "robot/loop_closure.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "common/error.h"

namespace lipwalk::robot {
namespace {

// World positions of a connect equality's two anchors (kinematics must be current).
void ConnectAnchors(const mjModel* m, const mjData* d, int eq, mjtNum p1[3], mjtNum p2[3]) {
  const mjtNum* data = m->eq_data + mjNEQDATA * eq;
  const int b1 = m->eq_obj1id[eq];
  const int b2 = m->eq_obj2id[eq];
  mju_rotVecMat(p1, data, d->xmat + 9 * b1);
  mju_addTo3(p1, d->xpos + 3 * b1);
  mju_rotVecMat(p2, data + 3, d->xmat + 9 * b2);
  mju_addTo3(p2, d->xpos + 3 * b2);
}

bool IsActiveConnect(const mjModel* m, int eq) {
  return m->eq_type[eq] == mjEQ_CONNECT && m->eq_active[eq];
}

int FreeJoint(const mjModel* m) {
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] == mjJNT_FREE) return j;
  return -1;
}

}  // namespace

std::vector<double> ConnectResiduals_m(const mjModel* m, mjData* d) {
  mj_kinematics(m, d);
  std::vector<double> r;
  for (int eq = 0; eq < m->neq; ++eq) {
    if (!IsActiveConnect(m, eq)) continue;
    mjtNum p1[3], p2[3];
    ConnectAnchors(m, d, eq, p1, p2);
    for (int k = 0; k < 3; ++k) r.push_back(p1[k] - p2[k]);
  }
  return r;
}

double MaxConnectResidual_m(const mjModel* m, mjData* d) {
  const std::vector<double> r = ConnectResiduals_m(m, d);
  double worst = 0;
  for (size_t i = 0; i + 2 < r.size(); i += 3)
    worst = std::max(worst, std::sqrt(r[i] * r[i] + r[i + 1] * r[i + 1] + r[i + 2] * r[i + 2]));
  return worst;
}

std::vector<int> PassiveDofs(const mjModel* m) {
  std::vector<bool> actuated(m->njnt, false);
  for (int a = 0; a < m->nu; ++a)
    if (m->actuator_trntype[a] == mjTRN_JOINT) actuated[m->actuator_trnid[2 * a]] = true;
  std::vector<int> dofs;
  for (int v = 0; v < m->nv; ++v) {
    const int j = m->dof_jntid[v];
    if (!actuated[j] && m->jnt_type[j] != mjJNT_FREE) dofs.push_back(v);
  }
  return dofs;
}

ClosureSolveResult SolveConnectClosures(const mjModel* m, mjData* d, const std::vector<int>& dofs,
                                        double tolerance_m, int max_iterations, double damping,
                                        const ExtraRows& extra) {
  ClosureSolveResult result;
  std::vector<int> eqs;
  for (int eq = 0; eq < m->neq; ++eq)
    if (IsActiveConnect(m, eq)) eqs.push_back(eq);
  const int closure_rows = 3 * static_cast<int>(eqs.size());
  const int cols = static_cast<int>(dofs.size());
  Eigen::VectorXd r(closure_rows), r_extra;
  Eigen::MatrixXd J(closure_rows, cols), J_extra;
  std::vector<mjtNum> jac1(3 * m->nv), jac2(3 * m->nv), qvel(m->nv);
  result.initial_residual_m = MaxConnectResidual_m(m, d);
  for (int it = 0;; ++it) {
    mj_kinematics(m, d);
    mj_comPos(m, d);  // mj_jac needs cdof and subtree_com
    double worst = 0;
    for (int e = 0; e < static_cast<int>(eqs.size()); ++e) {
      mjtNum p1[3], p2[3];
      ConnectAnchors(m, d, eqs[e], p1, p2);
      // Each point's Jacobian at its own anchor: that is what MuJoCo's equality rows use.
      mj_jac(m, d, jac1.data(), nullptr, p1, m->eq_obj1id[eqs[e]]);
      mj_jac(m, d, jac2.data(), nullptr, p2, m->eq_obj2id[eqs[e]]);
      for (int k = 0; k < 3; ++k) {
        r(3 * e + k) = p1[k] - p2[k];
        for (int c = 0; c < cols; ++c)
          J(3 * e + k, c) = jac1[k * m->nv + dofs[c]] - jac2[k * m->nv + dofs[c]];
      }
      worst = std::max(worst, r.segment<3>(3 * e).norm());
    }
    result.final_residual_m = worst;
    result.iterations = it;
    double worst_extra = 0;
    if (extra) {
      extra(m, d, dofs, &r_extra, &J_extra);
      worst_extra = r_extra.size() ? r_extra.cwiseAbs().maxCoeff() : 0.0;
      result.final_extra_residual = worst_extra;
    }
    if (worst < tolerance_m && worst_extra < tolerance_m) {
      result.converged = true;
      break;
    }
    if (it >= max_iterations || cols == 0) break;
    Eigen::VectorXd r_all = r;
    Eigen::MatrixXd J_all = J;
    if (extra && r_extra.size()) {
      r_all.resize(closure_rows + r_extra.size());
      r_all << r, r_extra;
      J_all.resize(closure_rows + J_extra.rows(), cols);
      J_all << J, J_extra;
    }
    const int rows = static_cast<int>(r_all.size());
    const Eigen::MatrixXd JJt =
        J_all * J_all.transpose() + damping * damping * Eigen::MatrixXd::Identity(rows, rows);
    const Eigen::VectorXd step = -J_all.transpose() * JJt.ldlt().solve(r_all);
    std::fill(qvel.begin(), qvel.end(), 0.0);
    for (int c = 0; c < cols; ++c) qvel[dofs[c]] = step(c);
    mj_integratePos(m, d->qpos, qvel.data(), 1.0);  // keeps ball quaternions unit
  }
  return result;
}

double LowestBoxCorner_m(const mjModel* m, mjData* d, const std::vector<int>& box_geoms) {
  mj_kinematics(m, d);
  double lowest = INFINITY;
  for (int g : box_geoms) {
    const mjtNum* size = m->geom_size + 3 * g;
    const mjtNum* R = d->geom_xmat + 9 * g;
    for (int corner = 0; corner < 8; ++corner) {
      const mjtNum local[3] = {(corner & 1 ? 1 : -1) * size[0], (corner & 2 ? 1 : -1) * size[1],
                               (corner & 4 ? 1 : -1) * size[2]};
      const double z = d->geom_xpos[3 * g + 2] + R[6] * local[0] + R[7] * local[1] + R[8] * local[2];
      lowest = std::min(lowest, z);
    }
  }
  return lowest;
}

double PlaceOnFloor(const mjModel* m, mjData* d, const std::vector<int>& box_geoms) {
  const int free = FreeJoint(m);
  if (free < 0) throw InputError("PlaceOnFloor: the model has no free joint to move");
  const double shift = -LowestBoxCorner_m(m, d, box_geoms);
  d->qpos[m->jnt_qposadr[free] + 2] += shift;
  mj_kinematics(m, d);
  return shift;
}

HoldReport SimulatePdHold(const mjModel* m, mjData* d, const std::vector<double>& kp_Nm_per_rad,
                          const std::vector<double>& kd_Nms_per_rad, double duration_s,
                          const std::vector<int>& foot_geoms) {
  HoldReport report;
  const int free = FreeJoint(m);
  const int zadr = free >= 0 ? m->jnt_qposadr[free] + 2 : -1;
  std::vector<double> target(m->nu);
  for (int a = 0; a < m->nu; ++a) target[a] = d->qpos[m->jnt_qposadr[m->actuator_trnid[2 * a]]];
  mj_forward(m, d);
  const double z0 = zadr >= 0 ? d->qpos[zadr] : 0;
  std::vector<double> foot0;
  for (int g : foot_geoms) {
    foot0.push_back(d->geom_xpos[3 * g]);
    foot0.push_back(d->geom_xpos[3 * g + 1]);
  }
  const int steps = static_cast<int>(std::lround(duration_s / m->opt.timestep));
  for (int s = 0; s < steps; ++s) {
    for (int a = 0; a < m->nu; ++a) {
      const int j = m->actuator_trnid[2 * a];
      const double q = d->qpos[m->jnt_qposadr[j]];
      const double qd = d->qvel[m->jnt_dofadr[j]];
      const double tau_Nm = kp_Nm_per_rad[a] * (target[a] - q) - kd_Nms_per_rad[a] * qd;
      const double lo = m->actuator_ctrlrange[2 * a], hi = m->actuator_ctrlrange[2 * a + 1];
      const double ctrl = std::clamp(tau_Nm / m->actuator_gear[6 * a], lo, hi);
      d->ctrl[a] = ctrl;
      report.max_torque_fraction = std::max(report.max_torque_fraction, std::abs(ctrl) / hi);
    }
    mj_step(m, d);
    report.max_closure_residual_m = std::max(report.max_closure_residual_m,
                                             MaxConnectResidual_m(m, d));
    for (size_t f = 0; f < foot_geoms.size(); ++f) {
      const int g = foot_geoms[f];
      report.max_foot_slip_m =
          std::max(report.max_foot_slip_m, std::hypot(d->geom_xpos[3 * g] - foot0[2 * f],
                                                      d->geom_xpos[3 * g + 1] - foot0[2 * f + 1]));
    }
  }
  report.duration_s = steps * m->opt.timestep;
  report.final_closure_residual_m = MaxConnectResidual_m(m, d);
  report.base_drop_m = zadr >= 0 ? z0 - d->qpos[zadr] : 0;
  report.fell = report.base_drop_m > 0.15;
  return report;
}

void WriteStandKeyframe(const std::string& path, const std::vector<double>& qpos) {
  std::ifstream in(path);
  if (!in) throw InputError("stand keyframe: cannot read '" + path + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const std::string begin = "<!-- stand:begin -->", end = "<!-- stand:end -->";
  const size_t b = text.find(begin), e = text.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b)
    throw InputError("stand keyframe: '" + path + "' lacks the markers '" + begin + "' and '" +
                     end + "'");
  // Keep the indentation of the end marker's line.
  const size_t line_start = text.rfind('\n', e);
  const std::string indent = text.substr(line_start + 1, e - line_start - 1);
  std::ostringstream key;
  key << begin << "\n" << indent << "<key name=\"stand\" qpos=\"";
  key << std::setprecision(9);
  for (size_t i = 0; i < qpos.size(); ++i) key << (i ? " " : "") << qpos[i];
  key << "\"/>\n" << indent;
  text.replace(b, e - b, key.str());
  std::ofstream out(path);
  if (!out) throw InputError("stand keyframe: cannot write '" + path + "'");
  out << text;
}

}  // namespace lipwalk::robot
