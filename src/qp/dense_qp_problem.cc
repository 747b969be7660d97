#include "qp/dense_qp_problem.h"

#include <limits>
#include <stdexcept>

namespace lipwalk::qp {

DenseQpProblem::DenseQpProblem(int num_variables, int num_equalities, int num_inequalities) {
  Resize(num_variables, num_equalities, num_inequalities);
}

void DenseQpProblem::Resize(int num_variables, int num_equalities, int num_inequalities) {
  if (num_variables < 0 || num_equalities < 0 || num_inequalities < 0) {
    throw std::invalid_argument("DenseQpProblem::Resize: negative size");
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  hessian.setZero(num_variables, num_variables);
  gradient.setZero(num_variables);
  eq_matrix.setZero(num_equalities, num_variables);
  eq_rhs.setZero(num_equalities);
  lower.setConstant(num_variables, -kInf);
  upper.setConstant(num_variables, kInf);
  ineq_matrix.setZero(num_inequalities, num_variables);
  ineq_lower.setConstant(num_inequalities, -kInf);
  ineq_upper.setConstant(num_inequalities, kInf);
}

}  // namespace lipwalk::qp
