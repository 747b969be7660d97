#pragma once
// Shared by the QP tests: seeded random problems that are feasible by construction, the ALGLIB
// oracle, and a direct check of the KKT conditions of a solution.

#include <optimization.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "qp/dense_qp.h"

namespace lipwalk::qp::testing {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline double Uniform(std::mt19937_64& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}

inline int UniformInt(std::mt19937_64& rng, int low, int high) {
  return std::uniform_int_distribution<int>(low, high)(rng);
}

inline bool Chance(std::mt19937_64& rng, double probability) {
  return Uniform(rng, 0.0, 1.0) < probability;
}

inline Eigen::MatrixXd Gaussian(std::mt19937_64& rng, int rows, int cols) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) {
      m(r, c) = normal(rng);
    }
  }
  return m;
}

// A random symmetric positive definite matrix with eigenvalues log-uniform in
// [10^min_log10, 10^max_log10] and random eigenvectors.
inline Eigen::MatrixXd RandomSpd(std::mt19937_64& rng, int n, double min_log10, double max_log10) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(Gaussian(rng, n, n));
  const Eigen::MatrixXd q = qr.householderQ();
  Eigen::VectorXd eigenvalues(n);
  for (int i = 0; i < n; ++i) {
    eigenvalues(i) = std::pow(10.0, Uniform(rng, min_log10, max_log10));
  }
  Eigen::MatrixXd h = q * eigenvalues.asDiagonal() * q.transpose();
  return 0.5 * (h + h.transpose());
}

struct RandomProblemShape {
  int num_variables = 32;
  int num_equalities = 6;
  int num_inequalities = 8;
  double min_eigenvalue_log10 = -2.0;
  double max_eigenvalue_log10 = 2.0;
  // Scale of g: large against H, so that the unconstrained minimum is far outside and many
  // constraints are active at the solution.
  double gradient_scale = 10.0;
  // Largest distance of a finite bound or row side from the feasible point (when it does not
  // pass through it).
  double side_distance = 0.5;
};

// A random problem of the given shape that is feasible by construction: a random point x0
// satisfies the equalities exactly and lies inside every bound and row range. Some bounds and
// row sides pass through x0 (so they tend to be active), some are infinite, a few bounds and
// rows have equal sides.
inline DenseQpProblem RandomFeasibleProblem(std::mt19937_64& rng, const RandomProblemShape& shape,
                                            Eigen::VectorXd* feasible_point = nullptr) {
  const int n = shape.num_variables;
  DenseQpProblem problem(n, shape.num_equalities, shape.num_inequalities);
  Eigen::VectorXd x0(n);
  for (int i = 0; i < n; ++i) {
    x0(i) = Uniform(rng, -1.0, 1.0);
  }
  problem.hessian = RandomSpd(rng, n, shape.min_eigenvalue_log10, shape.max_eigenvalue_log10);
  problem.gradient = shape.gradient_scale * Gaussian(rng, n, 1);
  problem.eq_matrix = Gaussian(rng, shape.num_equalities, n);
  problem.eq_rhs = problem.eq_matrix * x0;
  const auto side = [&](double at_point, double direction) {
    if (Chance(rng, 0.1)) {
      return direction * kInf;
    }
    if (Chance(rng, 0.2)) {
      return at_point;
    }
    return at_point + direction * Uniform(rng, 0.0, shape.side_distance);
  };
  for (int i = 0; i < n; ++i) {
    if (Chance(rng, 0.03)) {
      problem.lower(i) = problem.upper(i) = x0(i);
    } else {
      problem.lower(i) = side(x0(i), -1.0);
      problem.upper(i) = side(x0(i), 1.0);
    }
  }
  problem.ineq_matrix = Gaussian(rng, shape.num_inequalities, n);
  const Eigen::VectorXd row_values = problem.ineq_matrix * x0;
  for (int j = 0; j < shape.num_inequalities; ++j) {
    if (Chance(rng, 0.05)) {
      problem.ineq_lower(j) = problem.ineq_upper(j) = row_values(j);
    } else {
      problem.ineq_lower(j) = side(row_values(j), -1.0);
      problem.ineq_upper(j) = side(row_values(j), 1.0);
    }
  }
  if (feasible_point != nullptr) {
    *feasible_point = x0;
  }
  return problem;
}

inline double Objective(const DenseQpProblem& problem, const Eigen::VectorXd& x) {
  return 0.5 * x.dot(problem.hessian * x) + problem.gradient.dot(x);
}

struct OracleAnswer {
  int termination_type = 0;  // ALGLIB's: > 0 converged, -3 infeasible (or too hard)
  Eigen::VectorXd x;
  double objective = 0.0;
};

// ALGLIB's dense interior-point QP (minqpsetalgodenseipm), an independent implementation of an
// unrelated method. Bounds go through minqpsetbc with infinities; A_eq and the finite sides of
// the general rows go through minqpsetlc as rows [a..., b] of type 0 (=), +1 (>=) or -1 (<=).
inline OracleAnswer SolveWithAlglib(const DenseQpProblem& problem, double epsilon = 1e-11) {
  const int n = problem.num_variables();
  alglib::minqpstate state;
  alglib::minqpcreate(n, state);
  alglib::real_2d_array quadratic;
  quadratic.setlength(n, n);
  alglib::real_1d_array linear;
  linear.setlength(n);
  alglib::real_1d_array lower;
  lower.setlength(n);
  alglib::real_1d_array upper;
  upper.setlength(n);
  alglib::real_1d_array scale;
  scale.setlength(n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      quadratic(r, c) = problem.hessian(r, c);
    }
    linear(r) = problem.gradient(r);
    lower(r) = std::isinf(problem.lower(r)) ? alglib::fp_neginf : problem.lower(r);
    upper(r) = std::isinf(problem.upper(r)) ? alglib::fp_posinf : problem.upper(r);
    scale(r) = 1.0;
  }
  alglib::minqpsetquadraticterm(state, quadratic, false);
  alglib::minqpsetlinearterm(state, linear);
  alglib::minqpsetbc(state, lower, upper);
  alglib::minqpsetscale(state, scale);

  int num_rows = problem.num_equalities();
  for (int j = 0; j < problem.num_inequalities(); ++j) {
    const double low = problem.ineq_lower(j);
    const double high = problem.ineq_upper(j);
    num_rows += low == high ? 1 : static_cast<int>(std::isfinite(low)) + std::isfinite(high);
  }
  if (num_rows > 0) {
    alglib::real_2d_array rows;
    rows.setlength(num_rows, n + 1);
    alglib::integer_1d_array types;
    types.setlength(num_rows);
    int k = 0;
    const auto add_row = [&](const Eigen::VectorXd& a, double b, int type) {
      for (int c = 0; c < n; ++c) {
        rows(k, c) = a(c);
      }
      rows(k, n) = b;
      types(k) = type;
      ++k;
    };
    for (int e = 0; e < problem.num_equalities(); ++e) {
      add_row(problem.eq_matrix.row(e).transpose(), problem.eq_rhs(e), 0);
    }
    for (int j = 0; j < problem.num_inequalities(); ++j) {
      const Eigen::VectorXd a = problem.ineq_matrix.row(j).transpose();
      const double low = problem.ineq_lower(j);
      const double high = problem.ineq_upper(j);
      if (low == high) {
        add_row(a, low, 0);
        continue;
      }
      if (std::isfinite(low)) {
        add_row(a, low, 1);
      }
      if (std::isfinite(high)) {
        add_row(a, high, -1);
      }
    }
    alglib::minqpsetlc(state, rows, types, num_rows);
  }
  alglib::minqpsetalgodenseipm(state, epsilon);
  alglib::minqpoptimize(state);
  alglib::real_1d_array x;
  alglib::minqpreport report;
  alglib::minqpresults(state, x, report);

  OracleAnswer answer;
  answer.termination_type = static_cast<int>(report.terminationtype);
  answer.x.resize(n);
  for (int i = 0; i < n; ++i) {
    answer.x(i) = x(i);
  }
  answer.objective = Objective(problem, answer.x);
  return answer;
}

// The KKT conditions of a candidate solution, each as a scaled worst violation:
//   primal:          equalities, bounds and rows hold;
//   stationarity:    H x + g + A_eq' y_eq + y_bound + C' y_ineq = 0;
//   complementarity: a negative multiplier only on a finite lower side that holds with equality,
//                    a positive one only on a finite upper side that does (this is also the sign
//                    condition: the product is infinite on a side that does not exist).
struct KktResiduals {
  double primal = 0.0;
  double stationarity = 0.0;
  double complementarity = 0.0;
};

inline double SideProduct(double multiplier, double value, double lower, double upper) {
  if (multiplier < 0.0) {
    return std::isfinite(lower) ? -multiplier * std::abs(value - lower) : kInf;
  }
  if (multiplier > 0.0) {
    return std::isfinite(upper) ? multiplier * std::abs(upper - value) : kInf;
  }
  return 0.0;
}

inline KktResiduals CheckKkt(const DenseQpProblem& problem, const Eigen::VectorXd& x,
                             const Eigen::VectorXd& eq_multipliers,
                             const Eigen::VectorXd& bound_multipliers,
                             const Eigen::VectorXd& ineq_multipliers) {
  KktResiduals residuals;
  const Eigen::VectorXd eq_values = problem.eq_matrix * x;
  const Eigen::VectorXd row_values = problem.ineq_matrix * x;
  const double x_scale = 1.0 + x.lpNorm<Eigen::Infinity>();
  for (int e = 0; e < problem.num_equalities(); ++e) {
    const double scale = problem.eq_matrix.row(e).norm() * x_scale + std::abs(problem.eq_rhs(e));
    residuals.primal =
        std::max(residuals.primal, std::abs(eq_values(e) - problem.eq_rhs(e)) / scale);
  }
  for (int i = 0; i < problem.num_variables(); ++i) {
    const double below = std::max(0.0, problem.lower(i) - x(i));
    const double above = std::max(0.0, x(i) - problem.upper(i));
    residuals.primal = std::max(residuals.primal, std::max(below, above) / x_scale);
    residuals.complementarity =
        std::max(residuals.complementarity,
                 SideProduct(bound_multipliers(i), x(i), problem.lower(i), problem.upper(i)));
  }
  for (int j = 0; j < problem.num_inequalities(); ++j) {
    const double scale = problem.ineq_matrix.row(j).norm() * x_scale;
    const double below = std::max(0.0, problem.ineq_lower(j) - row_values(j));
    const double above = std::max(0.0, row_values(j) - problem.ineq_upper(j));
    residuals.primal = std::max(residuals.primal, std::max(below, above) / scale);
    residuals.complementarity = std::max(residuals.complementarity,
                                         SideProduct(ineq_multipliers(j), row_values(j),
                                                     problem.ineq_lower(j), problem.ineq_upper(j)));
  }
  const Eigen::VectorXd gradient_of_lagrangian =
      problem.hessian * x + problem.gradient + problem.eq_matrix.transpose() * eq_multipliers +
      bound_multipliers + problem.ineq_matrix.transpose() * ineq_multipliers;
  const double gradient_scale = 1.0 + problem.gradient.lpNorm<Eigen::Infinity>() +
                                (problem.hessian * x).lpNorm<Eigen::Infinity>();
  residuals.stationarity = gradient_of_lagrangian.lpNorm<Eigen::Infinity>() / gradient_scale;
  residuals.complementarity /= gradient_scale * x_scale;
  return residuals;
}

inline KktResiduals CheckKkt(const DenseQpProblem& problem, const DenseQpSolver& solver) {
  return CheckKkt(problem, solver.solution(), solver.eq_multipliers(), solver.bound_multipliers(),
                  solver.ineq_multipliers());
}

}  // namespace lipwalk::qp::testing
