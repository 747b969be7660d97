#pragma once
// The linear algebra of the Goldfarb-Idnani dual active-set method (Goldfarb & Idnani, "A
// numerically stable dual method for solving strictly convex quadratic programs", Math.
// Programming 27, 1983, section 3), kept apart from the method's logic in dense_qp.cc.
//
// With H = L L' (L lower triangular) and a working set of q linearly independent constraint
// normals N = [n_1 ... n_q], it keeps
//
//   J = L^{-T} Q   (n x n)   and   R (q x q, upper triangular, positive diagonal)
//
// such that L^{-1} N = Q [R; 0] with Q orthogonal, i.e. J' N = [R; 0]. Splitting J = [J1 J2]
// after its first q columns:
//   - J2 J2' is H^{-1} restricted to the null space of N': for a new normal n with d = J' n,
//     z = J2 d2 is the primal step direction and n' z = |d2|^2 (d2 = 0: n depends on N);
//   - R^{-1} J1' is the dual step operator: r = R^{-1} d1 is how the working multipliers change.
// Appending a normal is one Householder reflection of J2 (O(n (n - q)), reusing z); removing one
// is a chain of Givens rotations (O(n (q - position))); neither refactors.
//
// Internal to lipwalk_qp: DenseQpSolver is the interface.

#include <Eigen/Dense>

namespace lipwalk::qp::internal {

class WorkingSetFactorization {
 public:
  explicit WorkingSetFactorization(int num_variables);

  // Empties the working set: J = L^{-T}, with L in the lower triangle of cholesky_lower.
  void Reset(const Eigen::MatrixXd& cholesky_lower);
  // Right after Reset(), makes the working set the unit normals signs(t) e_{n-1-t}, t < count,
  // at no arithmetic cost: since J = L^{-T} is upper triangular, its last `count` columns are
  // the only ones with non-zero products with those normals, so moving them to the front (in
  // reverse order, times the signs) gives J' N = [R; 0] with R read off J's trailing block.
  // This is why the solver orders the variables of bounds it knows to be active last.
  void AdoptTrailingUnitNormals(const Eigen::VectorXd& signs, int count);

  int size() const { return size_; }
  int num_variables() const { return static_cast<int>(j_.rows()); }

  // projection = J' normal.
  void Project(const Eigen::VectorXd& normal, Eigen::VectorXd* projection) const;
  // projection = J' (sign e_index): a bound's normal, read off one row of J in O(n).
  void ProjectUnit(int index, double sign, Eigen::VectorXd* projection) const;

  // |d2| for d = projection: the part of the normal outside the working set's span.
  double NullSpaceNorm(const Eigen::VectorXd& projection) const;
  // primal_direction = J2 d2 (all n entries).
  void PrimalDirection(const Eigen::VectorXd& projection, Eigen::VectorXd* primal_direction) const;
  // dual_direction.head(q) = R^{-1} d1.
  void DualDirection(const Eigen::VectorXd& projection, Eigen::VectorXd* dual_direction) const;

  // Appends the normal whose projection is given; primal_direction must be PrimalDirection() of
  // that projection with the current factorization (it halves the reflection's cost). The caller
  // guarantees NullSpaceNorm(projection) > 0 and size() < num_variables().
  void Append(const Eigen::VectorXd& projection, const Eigen::VectorXd& primal_direction);
  // Removes the normal at the given working-set position; later ones move down by one.
  void Remove(int position);

  // values.head(q) <- R^{-T} values.head(q) and R^{-1} values.head(q).
  void SolveRTransposedInPlace(Eigen::VectorXd* values) const;
  void SolveRInPlace(Eigen::VectorXd* values) const;

  const Eigen::MatrixXd& j() const { return j_; }

 private:
  int size_ = 0;
  Eigen::MatrixXd j_;
  Eigen::MatrixXd r_;                // R in the top-left size_ x size_ corner; the rest is scratch.
  Eigen::MatrixXd adopted_columns_;  // scratch of AdoptTrailingUnitNormals()
  // Householder vector and J2 times it; sized once.
  Eigen::VectorXd reflector_;
  Eigen::VectorXd reflected_;
};

}  // namespace lipwalk::qp::internal
