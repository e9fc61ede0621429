#include "fit/canonical_pair.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace puppet::trainer {

namespace {
constexpr double kRidge = 1e-6;

Eigen::MatrixXd centred(const Eigen::MatrixXd& m) {
  return m.rowwise() - m.colwise().mean();
}

// C^-1/2 of a covariance with the ridge added.
Eigen::MatrixXd inverse_root(const Eigen::MatrixXd& covariance) {
  const Eigen::MatrixXd ridged =
      covariance + kRidge * Eigen::MatrixXd::Identity(covariance.rows(), covariance.cols());
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(ridged).operatorInverseSqrt();
}
}  // namespace

CanonicalPair first_canonical_pair(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const double n = static_cast<double>(a.rows());
  const Eigen::MatrixXd ca = centred(a), cb = centred(b);
  const Eigen::MatrixXd wa = inverse_root(ca.transpose() * ca / n);
  const Eigen::MatrixXd wb = inverse_root(cb.transpose() * cb / n);
  // In whitened coordinates the canonical directions are the top singular vectors of the
  // cross-covariance, and the singular value is the correlation.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(wa * (ca.transpose() * cb / n) * wb,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  CanonicalPair pair;
  pair.a_weights = wa * svd.matrixU().col(0);
  pair.b_weights = wb * svd.matrixV().col(0);
  pair.correlation = svd.singularValues()[0];
  return pair;
}

}  // namespace puppet::trainer
