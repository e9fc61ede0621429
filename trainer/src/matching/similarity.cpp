#include "matching/similarity.h"

#include <algorithm>
#include <cmath>

namespace puppet::trainer {

double k_orientation(const Eigen::Vector3d& du, const Eigen::Vector3d& dc) {
  if (du.isZero() || dc.isZero()) return 0.5;
  return std::clamp((1 - du.dot(dc)) / 2, 0.0, 1.0);
}

MatchTerms match_terms(const JointFeatures& u, int ju, const JointFeatures& c, int jc) {
  const auto iu = static_cast<std::size_t>(ju), ic = static_cast<std::size_t>(jc);
  return {k_orientation(u.direction[iu], c.direction[ic]),
          std::abs(u.betweenness[iu] - c.betweenness[ic]), std::abs(u.part[iu] - c.part[ic])};
}

double match_cost(const MatchTerms& t, const MatchWeights& w) {
  return w.ori * t.ori + w.bet * t.bet + w.per * t.per;
}

double similarity_from_cost(double cost) {
  return 1.0 / std::max(cost, 1.0 / kMaxSimilarity);
}

}  // namespace puppet::trainer
