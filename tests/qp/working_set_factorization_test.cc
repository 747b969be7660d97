// The invariants of the working-set factorization through random appends and removals:
// J J' = H^{-1} (J = L^{-T} Q with Q orthogonal), J' N = [R; 0] with R upper triangular and
// positive on its diagonal, and the primal direction J2 J2' n orthogonal to every working normal.

#include "qp/working_set_factorization.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "qp_testing.h"

namespace lipwalk::qp::internal {
namespace {

using lipwalk::qp::testing::Gaussian;
using lipwalk::qp::testing::RandomSpd;
using lipwalk::qp::testing::UniformInt;

TEST(WorkingSetFactorizationTest, InvariantsHoldThroughAppendsAndRemovals) {
  std::mt19937_64 rng(61);
  const int n = 24;
  const Eigen::MatrixXd hessian = RandomSpd(rng, n, -2.0, 2.0);
  const Eigen::MatrixXd cholesky = hessian.llt().matrixL();
  const Eigen::MatrixXd inverse = hessian.inverse();
  WorkingSetFactorization factorization(n);
  factorization.Reset(cholesky);
  std::vector<Eigen::VectorXd> normals;
  Eigen::VectorXd projection(n);
  Eigen::VectorXd direction(n);

  for (int step = 0; step < 400; ++step) {
    const bool append = normals.empty() ||
                        (normals.size() < static_cast<std::size_t>(n) && UniformInt(rng, 0, 2) > 0);
    if (append) {
      Eigen::VectorXd normal = Gaussian(rng, n, 1);
      if (step % 5 == 0) {  // a bound's normal, through the O(n) path
        const int index = UniformInt(rng, 0, n - 1);
        normal.setZero();
        normal(index) = step % 2 == 0 ? 1.0 : -1.0;
        factorization.ProjectUnit(index, normal(index), &projection);
      } else {
        factorization.Project(normal, &projection);
      }
      if (!(factorization.NullSpaceNorm(projection) > 1e-8 * projection.norm())) {
        continue;  // dependent on the working set (a repeated bound)
      }
      factorization.PrimalDirection(projection, &direction);
      factorization.Append(projection, direction);
      normals.push_back(normal);
    } else {
      const int position = UniformInt(rng, 0, static_cast<int>(normals.size()) - 1);
      factorization.Remove(position);
      normals.erase(normals.begin() + position);
    }
    const int q = factorization.size();
    ASSERT_EQ(q, static_cast<int>(normals.size()));
    const Eigen::MatrixXd& j = factorization.j();
    ASSERT_LE((j * j.transpose() - inverse).norm(), 1e-10 * inverse.norm()) << step;
    Eigen::MatrixXd working(n, q);
    for (int k = 0; k < q; ++k) {
      working.col(k) = normals[k];
    }
    const Eigen::MatrixXd product = j.transpose() * working;
    ASSERT_LE(product.bottomRows(n - q).norm(), 1e-10 * (1.0 + product.norm())) << step;
    // R = top of J' N: recover it through the triangular solves and check them.
    Eigen::VectorXd column(n);
    for (int k = 0; k < q; ++k) {
      ASSERT_GT(product(k, k), 0.0);
      ASSERT_LE(product.col(k).segment(k + 1, q - k - 1).norm(), 1e-10 * product.norm());
      column.head(q) = product.col(k).head(q);
      factorization.SolveRInPlace(&column);
      ASSERT_LE((column.head(q) - Eigen::VectorXd::Unit(q, k)).norm(), 1e-9) << step;
    }
    if (q < n) {
      const Eigen::VectorXd normal = Gaussian(rng, n, 1);
      factorization.Project(normal, &projection);
      factorization.PrimalDirection(projection, &direction);
      ASSERT_LE((working.transpose() * direction).norm(), 1e-10 * (1.0 + direction.norm()));
      ASSERT_NEAR(normal.dot(direction),
                  factorization.NullSpaceNorm(projection) * factorization.NullSpaceNorm(projection),
                  1e-10 * (1.0 + normal.dot(direction)));
    }
  }
}

}  // namespace
}  // namespace lipwalk::qp::internal
