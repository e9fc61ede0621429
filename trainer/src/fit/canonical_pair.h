// The first canonical pair of two sets of signals observed on paired rows: the combination
// of each set's columns that correlate best with each other (canonical correlation
// analysis, first pair only). Used to find one signal per side of a pair for time warping.
#pragma once

#include <Eigen/Core>

namespace puppet::trainer {

struct CanonicalPair {
  Eigen::VectorXd a_weights, b_weights;  // combinations of a's and b's columns
  double correlation = 0;                // their correlation over the rows, in [0, 1]
};

// a and b have the same number of rows (row k of a goes with row k of b) and at least one
// column each. A ridge of 1e-6 times the identity keeps the covariances invertible.
CanonicalPair first_canonical_pair(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

}  // namespace puppet::trainer
