#include "classify/feature_scaling.h"

#include <stdexcept>

namespace puppet::trainer {
namespace {

void require_features(const FeatureScaling& scaling, Eigen::Index features) {
  if (static_cast<std::size_t>(features) != scaling.size()) {
    throw std::invalid_argument("scaling: " + std::to_string(features) + " features, expected " +
                                std::to_string(scaling.size()));
  }
}

}  // namespace

double FeatureScaling::apply(std::size_t feature, double value) const {
  const double lo = min[feature];
  const double hi = max[feature];
  if (hi == lo) return 0;
  if (value == lo) return lower;
  if (value == hi) return upper;
  return lower + (upper - lower) * (value - lo) / (hi - lo);
}

Eigen::VectorXd FeatureScaling::apply(const Eigen::VectorXd& x) const {
  require_features(*this, x.size());
  Eigen::VectorXd out(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) out(i) = apply(static_cast<std::size_t>(i), x(i));
  return out;
}

Eigen::MatrixXd FeatureScaling::apply_rows(const Eigen::MatrixXd& x) const {
  require_features(*this, x.cols());
  // Column by column, the storage order: the evaluation scales every fold's whole table.
  Eigen::MatrixXd out(x.rows(), x.cols());
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    const auto feature = static_cast<std::size_t>(c);
    for (Eigen::Index r = 0; r < x.rows(); ++r) out(r, c) = apply(feature, x(r, c));
  }
  return out;
}

FeatureScaling fit_scaling(const Eigen::MatrixXd& x, double lower, double upper) {
  if (x.rows() == 0) throw std::invalid_argument("scaling: no training rows");
  FeatureScaling s;
  s.lower = lower;
  s.upper = upper;
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    s.min.push_back(x.col(c).minCoeff());
    s.max.push_back(x.col(c).maxCoeff());
  }
  return s;
}

}  // namespace puppet::trainer
