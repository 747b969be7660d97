#include "qp/working_set_factorization.h"

#include <cmath>

namespace lipwalk::qp::internal {

WorkingSetFactorization::WorkingSetFactorization(int num_variables)
    : j_(Eigen::MatrixXd::Zero(num_variables, num_variables)),
      r_(Eigen::MatrixXd::Zero(num_variables, num_variables)),
      adopted_columns_(Eigen::MatrixXd::Zero(num_variables, num_variables)),
      reflector_(Eigen::VectorXd::Zero(num_variables)),
      reflected_(Eigen::VectorXd::Zero(num_variables)) {}

void WorkingSetFactorization::Reset(const Eigen::MatrixXd& cholesky_lower) {
  // J = L^{-T} is the inverse of the upper triangular U = L', built column by column: column c
  // of U^{-1} is -(1 / u_cc) U^{-1}(0:c, 0:c) U(0:c, c), and U(0:c, c) is row c of L. The
  // product runs as a dense matrix-vector product over the leading block (whose lower part is
  // zero): twice the arithmetic of a triangular one, but vectorized, and faster at these sizes
  // than both the triangular product and a triangular solve against the identity.
  const int n = num_variables();
  j_.setZero();
  for (int c = 0; c < n; ++c) {
    const double inverse_pivot = 1.0 / cholesky_lower(c, c);
    if (c > 0) {
      reflector_.head(c) = cholesky_lower.row(c).head(c).transpose();
      j_.col(c).head(c).noalias() = j_.topLeftCorner(c, c) * reflector_.head(c);
      j_.col(c).head(c) *= -inverse_pivot;
    }
    j_(c, c) = inverse_pivot;
  }
  size_ = 0;
}

void WorkingSetFactorization::AdoptTrailingUnitNormals(const Eigen::VectorXd& signs, int count) {
  // With normal t = signs(t) e_{n-1-t} and new column s = signs(s) J0 e_{n-1-s}:
  // R(s, t) = signs(s) signs(t) J0(n-1-t, n-1-s), zero for s > t (J0 upper triangular), and
  // R(t, t) = J0(n-1-t, n-1-t) = 1 / L(n-1-t, n-1-t) > 0; the other columns of J0 have zeros in
  // the rows n-count..n-1, so they are orthogonal to every adopted normal.
  const int n = num_variables();
  for (int s = 0; s < count; ++s) {
    adopted_columns_.col(s) = signs(s) * j_.col(n - 1 - s);
  }
  for (int c = n - count - 1; c >= 0; --c) {
    j_.col(c + count) = j_.col(c);
  }
  j_.leftCols(count) = adopted_columns_.leftCols(count);
  for (int t = 0; t < count; ++t) {
    for (int s = 0; s <= t; ++s) {
      r_(s, t) = signs(t) * adopted_columns_(n - 1 - t, s);
    }
  }
  size_ = count;
}

void WorkingSetFactorization::Project(const Eigen::VectorXd& normal,
                                      Eigen::VectorXd* projection) const {
  projection->noalias() = j_.transpose() * normal;
}

void WorkingSetFactorization::ProjectUnit(int index, double sign,
                                          Eigen::VectorXd* projection) const {
  *projection = sign * j_.row(index).transpose();
}

double WorkingSetFactorization::NullSpaceNorm(const Eigen::VectorXd& projection) const {
  return projection.tail(num_variables() - size_).norm();
}

void WorkingSetFactorization::PrimalDirection(const Eigen::VectorXd& projection,
                                              Eigen::VectorXd* primal_direction) const {
  const int free = num_variables() - size_;
  primal_direction->noalias() = j_.rightCols(free) * projection.tail(free);
}

void WorkingSetFactorization::DualDirection(const Eigen::VectorXd& projection,
                                            Eigen::VectorXd* dual_direction) const {
  dual_direction->head(size_) = projection.head(size_);
  SolveRInPlace(dual_direction);
}

void WorkingSetFactorization::Append(const Eigen::VectorXd& projection,
                                     const Eigen::VectorXd& primal_direction) {
  // A Householder reflection P of J2's columns maps d2 to alpha e_1, so that the new column q of
  // J is the only one of J2 with a non-zero product with the normal: the new column of R is
  // [d1; alpha]. With v = d2 - alpha e_1 and alpha = -sign(d2_0) |d2| (no cancellation in v_0),
  // P = I - beta v v' with beta = 1 / (|d2| (|d2| + |d2_0|)), and J2 v = z - alpha J2 e_1 comes
  // from the primal direction z = J2 d2 the caller already has.
  const int n = num_variables();
  const int q = size_;
  const int free = n - q;
  const auto d2 = projection.tail(free);
  const double norm = d2.norm();
  const double leading = d2(0);
  const double alpha = leading >= 0.0 ? -norm : norm;
  const double beta = 1.0 / (norm * (norm + std::abs(leading)));

  auto v = reflector_.head(free);
  v = d2;
  v(0) -= alpha;
  reflected_ = primal_direction;
  reflected_ -= alpha * j_.col(q);
  reflected_ *= beta;
  j_.rightCols(free).noalias() -= reflected_ * v.transpose();

  r_.col(q).head(q) = projection.head(q);
  // Flipping the sign of column q (an orthogonal change of Q) keeps R's diagonal positive.
  if (alpha < 0.0) {
    j_.col(q) = -j_.col(q);
  }
  r_(q, q) = norm;
  size_ = q + 1;
}

void WorkingSetFactorization::Remove(int position) {
  // Deleting column `position` of R leaves it upper Hessenberg from there on. Each Givens rotation
  // G of rows (c, c + 1) restores one subdiagonal zero; applying the same rotation to columns
  // (c, c + 1) of J keeps J' N = [R; 0]. The last working column of J then joins J2.
  const int q = size_;
  for (int c = position; c + 1 < q; ++c) {
    r_.col(c).head(c + 2) = r_.col(c + 1).head(c + 2);
  }
  for (int c = position; c + 1 < q; ++c) {
    Eigen::JacobiRotation<double> rotation;
    double diagonal = 0.0;
    rotation.makeGivens(r_(c, c), r_(c + 1, c), &diagonal);
    r_(c, c) = diagonal;
    r_(c + 1, c) = 0.0;
    const int trailing = q - 2 - c;  // columns c + 1 .. q - 2 of the shortened R
    if (trailing > 0) {
      r_.middleCols(c + 1, trailing).applyOnTheLeft(c, c + 1, rotation.adjoint());
    }
    j_.applyOnTheRight(c, c + 1, rotation);
  }
  size_ = q - 1;
}

void WorkingSetFactorization::SolveRTransposedInPlace(Eigen::VectorXd* values) const {
  auto head = values->head(size_);
  r_.topLeftCorner(size_, size_).transpose().triangularView<Eigen::Lower>().solveInPlace(head);
}

void WorkingSetFactorization::SolveRInPlace(Eigen::VectorXd* values) const {
  auto head = values->head(size_);
  r_.topLeftCorner(size_, size_).triangularView<Eigen::Upper>().solveInPlace(head);
}

}  // namespace lipwalk::qp::internal
