#include "classify/nearest_neighbour.h"

#include <stdexcept>

namespace puppet::trainer {

std::vector<int> nearest_neighbour_labels(const Eigen::MatrixXd& train,
                                          const std::vector<int>& labels,
                                          const Eigen::MatrixXd& queries) {
  if (train.rows() == 0 || labels.size() != static_cast<std::size_t>(train.rows()) ||
      train.cols() != queries.cols()) {
    throw std::invalid_argument("nearest neighbour: training rows, labels and queries disagree");
  }
  // |q - t|^2 = |q|^2 - 2 q.t + |t|^2; |q|^2 is the same for every t, so it is left out.
  const Eigen::VectorXd train_norms = train.rowwise().squaredNorm();
  std::vector<int> out(static_cast<std::size_t>(queries.rows()));
  constexpr Eigen::Index kBlock = 256;
  for (Eigen::Index start = 0; start < queries.rows(); start += kBlock) {
    const Eigen::Index n = std::min(kBlock, queries.rows() - start);
    const Eigen::MatrixXd d =
        (-2.0 * (queries.middleRows(start, n) * train.transpose())).rowwise() +
        train_norms.transpose();
    for (Eigen::Index q = 0; q < n; ++q) {
      Eigen::Index best = 0;
      d.row(q).minCoeff(&best);
      out[static_cast<std::size_t>(start + q)] = labels[static_cast<std::size_t>(best)];
    }
  }
  return out;
}

}  // namespace puppet::trainer
