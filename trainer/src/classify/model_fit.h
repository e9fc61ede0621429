// One fit of the classifier chain on a set of rows: svm-scale scaling, the dimension
// reduction, the reduced training set that bounds the support vectors, the SVM. Split in
// two so the grid search prepares each fold once and trains it for every (C, gamma).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "classify/dimension_reduction.h"
#include "classify/feature_scaling.h"
#include "classify/svm_model.h"

namespace puppet::trainer {

constexpr std::size_t kNoLimit = std::numeric_limits<std::size_t>::max();

struct ChainShape {
  ReductionKind reduction = ReductionKind::Pca;
  std::size_t dims = 16;
  std::size_t training_points = kNoLimit;  // k-means centres in all (kNoLimit: every row)
  unsigned seed = 1;
};

// The chain up to the SVM, fitted on training rows (raw features).
struct PreparedChain {
  FeatureScaling scaling;
  DimensionReduction reduction;
  Eigen::MatrixXd train_x;  // the reduced training set, in the SVM's input space
  std::vector<int> train_y;
  double gamma_reference = 1;  // 1 / mean squared distance between training points

  Eigen::VectorXd svm_input(const Eigen::VectorXd& raw) const {
    return reduction.apply(scaling.apply(raw));
  }
  Eigen::MatrixXd svm_input_rows(const Eigen::MatrixXd& raw) const {
    return reduction.apply_rows(scaling.apply_rows(raw));
  }
};

PreparedChain prepare_chain(const Eigen::MatrixXd& raw, const std::vector<int>& labels,
                            const ChainShape& shape);

// 1 / the mean squared distance between points of x (an evenly spaced subset of at most
// 400 rows): a scale for gamma that follows the data.
double gamma_reference(const Eigen::MatrixXd& x);

}  // namespace puppet::trainer
