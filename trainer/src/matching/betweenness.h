// Betweenness centrality of every joint in a skeleton's tree: the number of joint pairs
// (s, t), s != v != t, whose path runs through v. In a tree each pair has one path, so
// removing v splits the tree into components of sizes c_1..c_k (its child subtrees and the
// rest) and v lies between exactly the pairs taken from two different components:
//   B(v) = ((n-1)^2 - sum c_i^2) / 2,
// normalised by (n-1)(n-2)/2, the most any joint can have (a star's centre), so skeletons
// of different sizes compare. O(n).
#pragma once

#include <vector>

namespace puppet::trainer {

// parent[j] < j, -1 for the root (exactly one). Trees of fewer than 3 joints give zeros.
std::vector<double> tree_betweenness(const std::vector<int>& parent);

}  // namespace puppet::trainer
