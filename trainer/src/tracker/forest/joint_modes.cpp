#include "tracker/forest/joint_modes.h"

#include <algorithm>
#include <cmath>

namespace puppet::trainer::tracker {
namespace {

using formats::Vec3;

double squared(const Vec3& a) {
  return a.x * a.x + a.y * a.y + a.z * a.z;
}

// The votes one search reads: one list or a pair's two read one after the other; for a
// pair's second mode only those farther than `apart` from `away`; within a parent's reach
// only those at most `reach` from `from`.
struct Pool {
  const std::vector<VoteD>* lists[2] = {nullptr, nullptr};
  double radius = 0;
  bool excluding = false;
  Vec3 away;
  double apart = 0;
  bool reaching = false;
  Vec3 from;
  double reach = 0;

  template <typename F>
  void each(const F& f) const {
    for (const std::vector<VoteD>* l : lists) {
      if (!l) continue;
      for (const VoteD& v : *l) {
        if (excluding && !(squared(v.at - away) > apart * apart)) continue;
        if (reaching && squared(v.at - from) > reach * reach) continue;
        f(v);
      }
    }
  }
};

struct Ball {
  double weight = 0;
  Vec3 sum;
};

Ball gather(const Pool& p, const Vec3& at) {
  Ball b;
  const double r2 = p.radius * p.radius;
  p.each([&](const VoteD& v) {
    if (squared(v.at - at) > r2) return;
    b.weight += v.weight;
    b.sum = b.sum + v.at * v.weight;
  });
  return b;
}

struct Mode {
  Vec3 at;
  double weight = 0, total = 0;
};

// A flat kernel's climb ends exactly: once the ball's votes stop changing, the next mean is
// the same number (the runtime's stop, the rounded mean unchanged, is its integer form).
Mode climb(const Pool& p, Vec3 at, int iterations) {
  Ball b = gather(p, at);
  for (int step = 0; step < iterations && b.weight > 0; ++step) {
    const Vec3 next = b.sum * (1 / b.weight);
    if (next == at) break;
    at = next;
    b = gather(p, at);
  }
  return {at, b.weight, 0};
}

bool near_any(const std::vector<Vec3>& found, const Vec3& p, double distance) {
  return std::any_of(found.begin(), found.end(), [&](const Vec3& f) {
    return std::abs(f.x - p.x) <= distance && std::abs(f.y - p.y) <= distance &&
           std::abs(f.z - p.z) <= distance;
  });
}

Mode find_mode(const Pool& p, int iterations) {
  Ball all;
  const VoteD* heaviest = nullptr;
  p.each([&](const VoteD& v) {
    all.weight += v.weight;
    all.sum = all.sum + v.at * v.weight;
    if (!heaviest || v.weight > heaviest->weight) heaviest = &v;
  });
  if (!heaviest) return {};
  const Vec3 seeds[2] = {all.sum * (1 / all.weight), heaviest->at};
  Mode best;
  std::vector<Vec3> found;
  for (int s = 0; s < 2; ++s) {
    if (near_any(found, seeds[s], std::floor(p.radius / 8))) continue;
    const Mode m = climb(p, seeds[s], iterations);
    found.push_back(m.at);
    if (s == 0 || m.weight > best.weight) best = m;
  }
  best.total = all.weight;
  return best;
}

JointEstimate estimate(const Mode& m, double total, double scale) {
  JointEstimate e;
  if (m.total <= 0) return e;
  e.position_mm = m.at;
  e.confidence = std::min(1.0, scale * m.weight / total);
  e.voted = true;
  return e;
}

void place_pair(const std::array<std::vector<VoteD>, 20>& votes, double radius, int iterations,
                std::size_t a, std::size_t b, std::array<JointEstimate, 20>& out) {
  Pool p;
  p.lists[0] = &votes[a];
  p.lists[1] = &votes[b];
  p.radius = radius;
  const Mode first = find_mode(p, iterations);
  std::array<JointEstimate, 2> m{estimate(first, first.total, 2), JointEstimate{}};
  if (m[0].voted) {
    p.excluding = true;
    p.away = first.at;
    p.apart = 2 * radius;
    m[1] = estimate(find_mode(p, iterations), first.total, 2);
  }
  const JointTree& tree = kinect_joint_tree();
  const JointEstimate& pa = out[static_cast<std::size_t>(tree.parent[a])];
  const JointEstimate& pb = out[static_cast<std::size_t>(tree.parent[b])];
  if (m[0].voted && pa.voted && pb.voted) {
    double keep = squared(m[0].position_mm - pa.position_mm);
    double swap = squared(m[0].position_mm - pb.position_mm);
    if (m[1].voted) {
      keep += squared(m[1].position_mm - pb.position_mm);
      swap += squared(m[1].position_mm - pa.position_mm);
    }
    if (swap < keep) std::swap(m[0], m[1]);
  }
  out[a] = m[0];
  out[b] = m[1];
}

}  // namespace

const JointTree& kinect_joint_tree() {
  static const JointTree kTree = {
      {-1, 0, 1, 2, 2, 4, 5, 6, 2, 8, 9, 10, 0, 12, 13, 14, 0, 16, 17, 18},
      {0, 1, 2, 3, 8, 9, 10, 11, 4, 5, 6, 7, 16, 17, 18, 19, 12, 13, 14, 15}};
  return kTree;
}

std::array<JointEstimate, 20> joint_modes(const std::array<std::vector<VoteD>, 20>& votes,
                                          const JointModeOptions& o) {
  const std::uint32_t by_chain = o.by_chain;
  const auto& bandwidth_mm = o.bandwidth_mm;
  const int iterations = o.iterations;
  std::array<JointEstimate, 20> out{};
  const JointTree& tree = kinect_joint_tree();
  // In joint order: a parent is placed before its children.
  for (std::size_t j = 0; j < 20; ++j) {
    if ((by_chain >> j) & 1u) continue;
    Pool p;
    p.lists[0] = &votes[j];
    p.radius = bandwidth_mm[j];
    if (((o.within_reach >> j) & 1u) && tree.parent[j] >= 0) {
      const JointEstimate& parent = out[static_cast<std::size_t>(tree.parent[j])];
      if (parent.voted) {
        p.reaching = true;
        p.from = parent.position_mm;
        p.reach = o.reach_mm[j];
      }
    }
    const Mode m = find_mode(p, iterations);
    out[j] = estimate(m, m.total, 1);
  }
  // The pairs after the joints on their own, in joint order: their parents come first.
  for (std::size_t j = 0; j < 20; ++j) {
    const auto m = static_cast<std::size_t>(tree.mirror[j]);
    if (((by_chain >> j) & 1u) && j < m) place_pair(votes, bandwidth_mm[j], iterations, j, m, out);
  }
  return out;
}

}  // namespace puppet::trainer::tracker
