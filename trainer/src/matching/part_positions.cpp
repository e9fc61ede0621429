#include "matching/part_positions.h"

#include <algorithm>

namespace puppet::trainer {

std::vector<double> part_positions(const RigGraph& g) {
  const std::vector<double> down = longest_descent(g);
  std::vector<double> result(g.size(), 0.0);
  for (std::size_t j = 0; j < g.size(); ++j) {
    // Walk up to the base, summing the bones on the way.
    double along = 0;
    int k = static_cast<int>(j);
    while (g.parent[static_cast<std::size_t>(k)] >= 0) {
      along += g.bone_length(k);
      k = g.parent[static_cast<std::size_t>(k)];
      if (g.children[static_cast<std::size_t>(k)].size() > 1) break;
    }
    const double whole = along + down[j];
    result[j] = whole > 0 ? along / whole : 0.0;
  }
  return result;
}

}  // namespace puppet::trainer
