// The 1-nearest-neighbour baseline: every training frame kept, each query answered with the
// class of the closest one (Euclidean, on svm-scaled features; ties: the earlier row). It is
// the best baseline of classifier-findings.md, and as unbudgeted as a model can be.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace puppet::trainer {

// The label of the nearest training row for every query row.
std::vector<int> nearest_neighbour_labels(const Eigen::MatrixXd& train,
                                          const std::vector<int>& labels,
                                          const Eigen::MatrixXd& queries);

}  // namespace puppet::trainer
