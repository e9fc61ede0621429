#include "fit/principal_signal.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace puppet::trainer {

namespace {
constexpr double kMinDeviation = 1e-9;
constexpr double kMinShare = 0.01;

// Mean 0, standard deviation 1 in place; false when the column does not vary.
bool standardise_column(Eigen::Ref<Eigen::VectorXd> column) {
  column.array() -= column.mean();
  const double deviation = std::sqrt(column.squaredNorm() / static_cast<double>(column.size()));
  if (deviation <= kMinDeviation) return false;
  column /= deviation;
  return true;
}
}  // namespace

bool standardise(std::vector<double>& values) {
  if (values.empty()) return false;
  Eigen::VectorXd v =
      Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  if (!standardise_column(v)) return false;
  Eigen::Map<Eigen::VectorXd>(values.data(), v.size()) = v;
  return true;
}

PrincipalScores principal_scores(const Eigen::MatrixXd& rows, int components) {
  PrincipalScores out;
  const Eigen::Index n = rows.rows();
  Eigen::MatrixXd z(n, rows.cols());
  Eigen::Index used = 0;
  for (Eigen::Index c = 0; c < rows.cols() && n > 0; ++c) {
    z.col(used) = rows.col(c);
    if (standardise_column(z.col(used))) ++used;
  }
  out.channels_used = static_cast<int>(used);
  if (used == 0 || components <= 0) {
    out.scores.resize(n, 0);
    return out;
  }
  const Eigen::MatrixXd varying = z.leftCols(used);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(varying.transpose() * varying);
  // A component carrying under 1% of the variance is noise (or a channel that is a mix of
  // others): standardised, it would be amplified to look as strong as the first.
  const Eigen::VectorXd& variance = solver.eigenvalues();
  Eigen::Index keep = 0;
  while (keep < std::min<Eigen::Index>(used, components) &&
         variance[used - 1 - keep] >= kMinShare * variance.sum()) {
    ++keep;
  }
  out.scores.resize(n, keep);
  for (Eigen::Index k = 0; k < keep; ++k) {
    // Eigenvalues come in increasing order: the largest last.
    Eigen::VectorXd loading = solver.eigenvectors().col(used - 1 - k);
    Eigen::Index largest = 0;
    loading.cwiseAbs().maxCoeff(&largest);
    if (loading[largest] < 0) loading = -loading;
    out.scores.col(k) = varying * loading;
    if (!standardise_column(out.scores.col(k))) out.scores.col(k).setZero();
  }
  return out;
}

}  // namespace puppet::trainer
