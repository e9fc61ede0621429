#include "fit/principal_signal.h"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace puppet::trainer {

namespace {
constexpr double kMinDeviation = 1e-9;
}

void standardise(std::vector<double>& values) {
  if (values.empty()) return;
  double mean = 0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double square = 0;
  for (double v : values) square += (v - mean) * (v - mean);
  const double deviation = std::sqrt(square / static_cast<double>(values.size()));
  if (deviation <= kMinDeviation) return;
  for (double& v : values) v = (v - mean) / deviation;
}

PrincipalSignal principal_signal(const Eigen::MatrixXd& rows) {
  PrincipalSignal out;
  const Eigen::Index n = rows.rows();
  out.values.assign(static_cast<std::size_t>(n), 0.0);
  if (n == 0) return out;
  std::vector<Eigen::Index> varying;
  Eigen::MatrixXd z(n, rows.cols());
  for (Eigen::Index c = 0; c < rows.cols(); ++c) {
    const Eigen::VectorXd centred = rows.col(c).array() - rows.col(c).mean();
    const double deviation = std::sqrt(centred.squaredNorm() / static_cast<double>(n));
    if (deviation <= kMinDeviation) continue;
    z.col(static_cast<Eigen::Index>(varying.size())) = centred / deviation;
    varying.push_back(c);
  }
  out.channels_used = static_cast<int>(varying.size());
  if (varying.empty()) return out;
  const Eigen::MatrixXd used = z.leftCols(static_cast<Eigen::Index>(varying.size()));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(used.transpose() * used);
  Eigen::VectorXd loading = solver.eigenvectors().col(solver.eigenvectors().cols() - 1);
  Eigen::Index largest = 0;
  loading.cwiseAbs().maxCoeff(&largest);
  if (loading[largest] < 0) loading = -loading;
  const Eigen::VectorXd scores = used * loading;
  for (Eigen::Index i = 0; i < n; ++i) out.values[static_cast<std::size_t>(i)] = scores[i];
  standardise(out.values);
  return out;
}

}  // namespace puppet::trainer
