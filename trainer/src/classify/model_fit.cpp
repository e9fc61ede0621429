#include "classify/model_fit.h"

#include "classify/reduced_set.h"

namespace puppet::trainer {

double gamma_reference(const Eigen::MatrixXd& x) {
  const Eigen::Index n = x.rows();
  if (n < 2) return 1;
  const Eigen::Index m = std::min<Eigen::Index>(n, 400);
  double sum = 0;
  std::size_t pairs = 0;
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::Index a = i * n / m;
    for (Eigen::Index j = i + 1; j < m; ++j) {
      sum += (x.row(a) - x.row(j * n / m)).squaredNorm();
      ++pairs;
    }
  }
  const double mean = sum / static_cast<double>(pairs);
  return mean > 0 ? 1 / mean : 1;
}

PreparedChain prepare_chain(const Eigen::MatrixXd& raw, const std::vector<int>& labels,
                            const ChainShape& shape) {
  PreparedChain chain;
  chain.scaling = fit_scaling(raw);
  const Eigen::MatrixXd scaled = chain.scaling.apply_rows(raw);
  chain.reduction = fit_reduction(shape.reduction, shape.dims, scaled, labels);
  const Eigen::MatrixXd reduced = chain.reduction.apply_rows(scaled);
  if (shape.training_points >= static_cast<std::size_t>(reduced.rows())) {
    chain.train_x = reduced;
    chain.train_y = labels;
  } else {
    ReducedSet set = kmeans_reduced_set(reduced, labels, shape.training_points, shape.seed);
    chain.train_x = std::move(set.x);
    chain.train_y = std::move(set.y);
  }
  chain.gamma_reference = gamma_reference(chain.train_x);
  return chain;
}

}  // namespace puppet::trainer
