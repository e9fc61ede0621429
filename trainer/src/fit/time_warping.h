// Dynamic time warping of two feature series: the monotone path through (i, j) frame pairs,
// from (0, 0) to the two last frames, in steps of (1, 0), (0, 1) or (1, 1), that minimises
// the summed distance sum_f |a(i, f) - b(j, f)| of the frames it pairs.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace puppet::trainer {

struct WarpPath {
  std::vector<std::size_t> a_index, b_index;  // the path's steps, in order
  double cost = 0;                            // summed distance along it
};

// a, b: frames x features, the same features. band > 0 limits the path to
// |i / (Na - 1) - j / (Nb - 1)| <= band (a Sakoe-Chiba band in normalised time, widened to
// stay passable); band <= 0: no limit. Throws std::invalid_argument for an empty series,
// different feature counts, or more than 25 million cells.
WarpPath warp_path(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double band);

// A signal with its rate of change beside it, as warping features: column 0 the signal,
// column 1 `weight` times its central difference, standardised. Matching slopes as well as
// values keeps the path from pairing one frame with a whole flat stretch or peak of the
// other side (the singularities of value-only warping).
Eigen::MatrixXd value_and_slope(const std::vector<double>& signal, double weight);

}  // namespace puppet::trainer
