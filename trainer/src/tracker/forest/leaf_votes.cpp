#include "tracker/forest/leaf_votes.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace puppet::trainer::tracker {
namespace {

using formats::Vec3;

double squared(const Vec3& a) {
  return a.x * a.x + a.y * a.y + a.z * a.z;
}

// Mean shift with a Gaussian kernel of `bandwidth` from `start`, over `points`.
Vec3 climb(const std::vector<Vec3>& points, Vec3 start, double bandwidth) {
  const double inv = 1.0 / (2 * bandwidth * bandwidth), reach = 9 * bandwidth * bandwidth;
  Vec3 m = start;
  for (int it = 0; it < 30; ++it) {
    Vec3 sum;
    double w = 0;
    for (const Vec3& p : points) {
      const double d2 = squared(p - m);
      if (d2 > reach) continue;
      const double k = std::exp(-d2 * inv);
      sum = sum + p * k;
      w += k;
    }
    if (w <= 0) break;
    const Vec3 next = sum * (1.0 / w);
    const double moved = squared(next - m);
    m = next;
    if (moved < 0.25) break;
  }
  return m;
}

std::size_t within(const std::vector<Vec3>& points, const Vec3& centre, double radius) {
  const double r2 = radius * radius;
  return static_cast<std::size_t>(std::count_if(
      points.begin(), points.end(), [&](const Vec3& p) { return squared(p - centre) <= r2; }));
}

}  // namespace

LeafD make_leaf(const TrainingSet& set, const std::uint32_t* samples, std::size_t count,
                const ForestOptions& o) {
  LeafD leaf;
  leaf.pixels = static_cast<std::uint32_t>(count);
  if (count == 0) return leaf;
  for (std::size_t i = 0; i < count; ++i) leaf.parts[set.samples[samples[i]].part] += 1.0 / count;
  std::vector<Vec3> offsets;
  for (int j = 0; j < 20; ++j) {
    const double radius = o.vote_radius_mm[static_cast<std::size_t>(j)];
    const std::uint32_t voters = o.votes_from_own_parts ? parts_voting_for(j) : ~0u;
    offsets.clear();
    for (std::size_t i = 0; i < count; ++i) {
      const TrainingSample& s = set.samples[samples[i]];
      if (!(set.joints_in_view[s.image] >> j & 1u) || !(voters >> s.part & 1u)) continue;
      const Vec3 joint = set.joints[s.image][static_cast<std::size_t>(j)];
      const Vec3 d = joint - Vec3{s.point_mm[0], s.point_mm[1], s.point_mm[2]};
      if (squared(d) <= radius * radius) offsets.push_back(d);
    }
    if (static_cast<double>(offsets.size()) < o.min_vote_weight * static_cast<double>(count))
      continue;
    // Two starts: the mean and the per-axis median; the mode with more offsets near it wins.
    Vec3 mean;
    for (const Vec3& d : offsets) mean = mean + d;
    mean = mean * (1.0 / static_cast<double>(offsets.size()));
    Vec3 median;
    std::vector<double> axis(offsets.size());
    for (int a = 0; a < 3; ++a) {
      for (std::size_t i = 0; i < offsets.size(); ++i) axis[i] = offsets[i][a];
      std::nth_element(axis.begin(), axis.begin() + static_cast<std::ptrdiff_t>(axis.size() / 2),
                       axis.end());
      median[a] = axis[axis.size() / 2];
    }
    const double b = o.vote_bandwidth_mm;
    const Vec3 m1 = climb(offsets, mean, b), m2 = climb(offsets, median, b);
    const std::size_t n1 = within(offsets, m1, 2 * b), n2 = within(offsets, m2, 2 * b);
    const Vec3 mode = n2 > n1 ? m2 : m1;
    const double weight = static_cast<double>(std::max(n1, n2)) / static_cast<double>(count);
    if (weight < o.min_vote_weight) continue;
    leaf.votes.push_back({j, mode, weight});
  }
  // The heaviest votes only, back in joint order.
  if (leaf.votes.size() > static_cast<std::size_t>(o.max_votes_per_leaf)) {
    std::stable_sort(leaf.votes.begin(), leaf.votes.end(),
                     [](const JointVoteD& a, const JointVoteD& b) { return a.weight > b.weight; });
    leaf.votes.resize(static_cast<std::size_t>(o.max_votes_per_leaf));
    std::sort(leaf.votes.begin(), leaf.votes.end(),
              [](const JointVoteD& a, const JointVoteD& b) { return a.joint < b.joint; });
  }
  return leaf;
}

}  // namespace puppet::trainer::tracker
