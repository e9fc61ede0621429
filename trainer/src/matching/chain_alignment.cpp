#include "matching/chain_alignment.h"

#include <cmath>

namespace puppet::trainer {

std::vector<int> align_chains(const std::vector<std::vector<double>>& gain) {
  const std::size_t m = gain.size();
  const std::size_t n = m ? gain[0].size() : 0;
  // best[i][k]: the best total using the first i user and first k character positions.
  std::vector<std::vector<double>> best(m + 1, std::vector<double>(n + 1, 0.0));
  for (std::size_t i = 1; i <= m; ++i) {
    for (std::size_t k = 1; k <= n; ++k) {
      double b = std::max(best[i - 1][k], best[i][k - 1]);
      const double g = gain[i - 1][k - 1];
      if (std::isfinite(g) && best[i - 1][k - 1] + g > b) b = best[i - 1][k - 1] + g;
      best[i][k] = b;
    }
  }
  std::vector<int> result(m, -1);
  for (std::size_t i = m, k = n; i > 0 && k > 0;) {
    if (best[i][k] == best[i - 1][k]) {
      --i;
    } else if (best[i][k] == best[i][k - 1]) {
      --k;
    } else {
      result[i - 1] = static_cast<int>(k - 1);
      --i;
      --k;
    }
  }
  return result;
}

}  // namespace puppet::trainer
