#include "tracker/forest/forest.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace puppet::trainer::tracker {

int LeafD::top_part() const {
  return static_cast<int>(std::max_element(parts.begin(), parts.end()) - parts.begin());
}

int share_q8(double share) {
  return static_cast<int>(std::clamp<long>(std::lround(share * 255), 1, 255));
}

int LeafD::top_part_q8() const {
  return share_q8(parts[static_cast<std::size_t>(top_part())]);
}

int TreeD::depth() const {
  if (nodes.empty()) return 0;
  int deepest = 0;
  std::vector<std::pair<std::uint32_t, int>> stack{{0, 1}};
  while (!stack.empty()) {
    auto [i, d] = stack.back();
    stack.pop_back();
    deepest = std::max(deepest, d);
    if (nodes[i].leaf) continue;
    stack.push_back({i + 1, d + 1});
    stack.push_back({nodes[i].next, d + 1});
  }
  return deepest;
}

}  // namespace puppet::trainer::tracker
