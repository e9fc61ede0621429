// Dynamic time warping of two 1-D signals: the monotone path through (i, j) frame pairs,
// from (0, 0) to the two last frames, in steps of (1, 0), (0, 1) or (1, 1), that minimises
// the summed |a_i - b_j|.
#pragma once

#include <cstddef>
#include <vector>

namespace puppet::trainer {

struct WarpPath {
  std::vector<std::size_t> a_index, b_index;  // the path's steps, in order
  double cost = 0;                            // sum of |a_i - b_j| along it
};

// band > 0 limits the path to |i / (Na - 1) - j / (Nb - 1)| <= band (a Sakoe-Chiba band in
// normalised time, widened to stay passable); band <= 0: no limit. Throws
// std::invalid_argument for an empty signal or more than 25 million cells.
WarpPath warp_path(const std::vector<double>& a, const std::vector<double>& b, double band);

}  // namespace puppet::trainer
