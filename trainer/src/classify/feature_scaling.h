// svm-scale's scaling, per input feature: the training data's range [min, max] maps onto
// [lower, upper] (default [-1, 1]):
//   x' = lower                                              when x == min
//   x' = upper                                              when x == max
//   x' = lower + (upper - lower) * (x - min) / (max - min)  otherwise (also outside the range:
//                                                           svm-scale does not clip)
// A feature constant in the training data (max == min) is left out by svm-scale, which in a
// dense vector is the value 0.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace puppet::trainer {

struct FeatureScaling {
  double lower = -1;
  double upper = 1;
  std::vector<double> min, max;  // per input feature

  std::size_t size() const { return min.size(); }
  double apply(std::size_t feature, double value) const;
  Eigen::VectorXd apply(const Eigen::VectorXd& x) const;
  Eigen::MatrixXd apply_rows(const Eigen::MatrixXd& x) const;
};

FeatureScaling fit_scaling(const Eigen::MatrixXd& x, double lower = -1, double upper = 1);

}  // namespace puppet::trainer
