#pragma once
// Eliminating the equality rows of a least-squares QP by coordinate partitioning. The QP over n
// variables x,
//
//   minimize    1/2 |R x - r|^2 + sum_k (1/2 w_k x_k^2 - c_k x_k)
//   subject to  E x = e                       (m rows, full row rank)
//               c_lower <= C x <= c_upper,    lower <= x <= upper,
//
// is solved for m dependent coordinates and becomes a QP in the n - m others without equality
// rows. Two kinds of rows:
//   - fixing rows (u of them): a row with one nonzero, E_rk x_k = e_r, fixes x_k (a pinned
//     joint: a spring held still, a limp ankle moving as measured);
//   - general rows (g = m - u, e.g. loop closures): solved for g chosen coordinates x_d,
//     x_d = M x_i + m0 with M = -E_d^-1 E_i, m0 = E_d^-1 (e - E_f x_f).
// The rows R and C and the diagonal terms on dependent coordinates are mapped through M, and
// the bounds of the g dependent coordinates become general rows. It is the same problem (the
// same minimizer, to rounding) in fewer variables: what a closed kinematic chain's loop
// equations cost the QP inverse kinematics otherwise (Digit v3: 48 joint velocities and 24
// equality rows become 24 variables and no equality row).
//
// Which coordinates are dependent is chosen by a column-pivoted QR of the general rows (the best
// conditioned E_d), and kept while E_d stays well conditioned (the ratio of its LU's extreme
// pivots above 1e-8) and the fixed coordinates stay the same. Otherwise the choice before it is
// tried, then a new one made: a walking IK alternates between two fixed sets (the left or the
// right stance ankle), each with its own choice.
//
// Sizes are fixed at construction; Eliminate() and Expand() allocate nothing.

#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/QR>

#include "qp/dense_qp_problem.h"

namespace lipwalk::qp {

// The QP above in least-squares form, filled in place by its builder (the IK) every tick.
struct LeastSquaresQp {
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  // Every member sized for at most `max_rows` rows of R; the first row_count are used. Every
  // entry zero, the bounds and general rows infinite, every equality row general.
  void Resize(int num_variables, int max_rows, int num_equalities, int num_inequalities);
  int num_variables() const { return static_cast<int>(lower.size()); }

  RowMajorMatrix rows;  // R (max_rows x n), row-major like MuJoCo's Jacobians
  Eigen::VectorXd targets;
  int row_count = 0;
  Eigen::VectorXd diagonal_weight;  // w
  Eigen::VectorXd diagonal_linear;  // c
  Eigen::MatrixXd eq_matrix;        // E (m x n) and e
  Eigen::VectorXd eq_rhs;
  // By equality row: the coordinate it fixes (its only nonzero), or -1 for a general row.
  std::vector<int> eq_fixes;
  Eigen::MatrixXd ineq_matrix;  // C and its two-sided range
  Eigen::VectorXd ineq_lower;
  Eigen::VectorXd ineq_upper;
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;

  // The same problem as a DenseQpProblem of the same sizes: H = R'R + diag(w), g = -R'r - c.
  void ToDense(DenseQpProblem* problem) const;
};

class EqualityElimination {
 public:
  // m = num_fixing + num_general equality rows; 0 < m < n.
  EqualityElimination(int num_variables, int max_rows, int num_fixing, int num_general,
                      int num_inequalities);

  // The QP in the independent coordinates: n - m variables, no equality rows, the
  // inequalities' rows then one row per dependent coordinate of the general rows (its bounds;
  // infinite when it has none). `reduced` must have those sizes, and `qp` as many fixing rows
  // as constructed. Returns false (leaving `reduced` unspecified) when the general rows have
  // not full row rank, an entry is not finite, or a fixed coordinate is out of its bounds.
  bool Eliminate(const LeastSquaresQp& qp, DenseQpProblem* reduced);
  // x (n) from the reduced problem's solution (n - m), for the last Eliminate().
  void Expand(const Eigen::VectorXd& reduced_solution, Eigen::Ref<Eigen::VectorXd> x) const;

  // By coordinate: its index in the reduced problem, or -1 (dependent) or -2 (fixed).
  const std::vector<int>& variable_of() const { return choices_kept_[current_].variable_of; }
  // How many times the dependent coordinates were chosen (the first Eliminate() included).
  int choices() const { return choices_; }

 private:
  // One partition of the coordinates.
  struct Choice {
    std::vector<int> fixed;        // u coordinates, in the order of the fixing rows
    std::vector<int> dependent;    // g coordinates, in the order of E_d's columns
    std::vector<int> independent;  // n - m coordinates, ascending
    std::vector<int> variable_of;
    bool valid = false;
  };
  bool Choose(Choice* choice);
  bool Factor(const Choice& choice);

  int n_;
  int u_;
  int g_;
  int free_;  // n - u - g
  Choice choices_kept_[2];
  int current_ = 0;  // the slot of the last Eliminate()
  int choices_ = 0;
  std::vector<int> fixed_now_;   // this tick's fixed coordinates
  Eigen::VectorXd fixed_value_;  // and their values
  Eigen::MatrixXd general_;      // the general rows, the fixed columns zeroed (g x n)
  Eigen::VectorXd general_rhs_;  // e_g - E_gf x_f
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> chooser_;
  Eigen::MatrixXd dependent_block_;    // E_d
  Eigen::MatrixXd independent_block_;  // E_i
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  std::vector<int> coupled_;  // the independent coordinates with a nonzero column in E_i
  int coupled_count_ = 0;
  Eigen::MatrixXd coupled_map_;                 // M's columns of those (g x coupled_count_ used)
  Eigen::MatrixXd map_;                         // M (g x (n - m))
  Eigen::VectorXd offset_;                      // m0
  LeastSquaresQp::RowMajorMatrix mapped_rows_;  // R mapped, then the dependent diagonal rows
  Eigen::VectorXd mapped_targets_;
  Eigen::MatrixXd dependent_rows_;  // R_d
  Eigen::MatrixXd coupled_rows_;    // R_d M on the coupled columns
  Eigen::MatrixXd dependent_ineq_;  // C_d
};

}  // namespace lipwalk::qp
