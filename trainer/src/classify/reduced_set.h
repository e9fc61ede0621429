// Fewer training points, so that the SVM keeps fewer support vectors (a support vector is
// always a training point): per class, k-means centres of its rows. The share of each class
// is equal (classes are balanced before the class weights see them); a class with fewer
// rows than its share keeps them all and leaves the rest to the others.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace puppet::trainer {

struct ReducedSet {
  Eigen::MatrixXd x;
  std::vector<int> y;
};

// k-means++ seeding from a fixed seed, then Lloyd iterations: deterministic for a seed.
ReducedSet kmeans_reduced_set(const Eigen::MatrixXd& x, const std::vector<int>& y,
                              std::size_t total, unsigned seed, int iterations = 12);

// k centres of the rows of x (k <= rows): the k-means step above, for one class.
Eigen::MatrixXd kmeans_centres(const Eigen::MatrixXd& x, std::size_t k, unsigned seed,
                               int iterations);

}  // namespace puppet::trainer
