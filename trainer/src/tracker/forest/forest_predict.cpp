#include "tracker/forest/forest_predict.h"

#include <algorithm>
#include <cmath>

#include "tracker/forest/probe_rule.h"

namespace puppet::trainer::tracker {
namespace {

using formats::Vec3;

struct Vote {
  Vec3 at;
  double weight;
};

double squared(const Vec3& a) {
  return a.x * a.x + a.y * a.y + a.z * a.z;
}

// Epanechnikov kernel: 1 - d^2 / b^2 inside the bandwidth.
double kernel(double d2, double b2) {
  return d2 < b2 ? 1 - d2 / b2 : 0;
}

JointEstimate densest_mode(const std::vector<Vote>& votes, double bandwidth, int iterations,
                           int seeds) {
  JointEstimate e;
  if (votes.empty()) return e;
  double total = 0;
  Vec3 mean;
  for (const Vote& v : votes) total += v.weight, mean = mean + v.at * v.weight;
  mean = mean * (1 / total);
  std::vector<Vec3> starts{mean};
  std::vector<std::size_t> order(votes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return votes[a].weight > votes[b].weight; });
  for (std::size_t k = 0; k < order.size() && static_cast<int>(starts.size()) < seeds; ++k) {
    starts.push_back(votes[order[k]].at);
  }
  const double b2 = bandwidth * bandwidth;
  double best_density = -1;
  for (Vec3 m : starts) {
    for (int it = 0; it < iterations; ++it) {
      Vec3 sum;
      double w = 0;
      for (const Vote& v : votes) {
        const double k = v.weight * kernel(squared(v.at - m), b2);
        sum = sum + v.at * k;
        w += k;
      }
      if (w <= 0) break;
      m = sum * (1 / w);
    }
    double density = 0;
    for (const Vote& v : votes) density += v.weight * kernel(squared(v.at - m), b2);
    if (density > best_density) {
      best_density = density;
      e.position_mm = m;
    }
  }
  // Weight within the bandwidth, as a share of the joint's whole vote weight.
  double near = 0;
  for (const Vote& v : votes) {
    if (squared(v.at - e.position_mm) < b2) near += v.weight;
  }
  e.confidence = near / total;
  e.voted = true;
  return e;
}

// A left/right pair's two joints from the union of both sides' votes: the densest mode, then
// the densest of the votes not near it. Which is left is decided by the chain (below), not
// by the leaves, whose side a pixel of a leg or an arm may be wrong about while its offset to
// the nearest knee or elbow is right.
std::array<JointEstimate, 2> pair_modes(const std::vector<Vote>& left,
                                        const std::vector<Vote>& right, double bandwidth,
                                        int iterations, int seeds) {
  std::vector<Vote> both = left;
  both.insert(both.end(), right.begin(), right.end());
  std::array<JointEstimate, 2> out{};
  out[0] = densest_mode(both, bandwidth, iterations, seeds);
  if (!out[0].voted) return out;
  std::vector<Vote> rest;
  const double apart = 2 * bandwidth;
  for (const Vote& v : both) {
    if (squared(v.at - out[0].position_mm) > apart * apart) rest.push_back(v);
  }
  out[1] = densest_mode(rest, bandwidth, iterations, seeds);
  if (!out[1].voted) out[1] = out[0];
  return out;
}

}  // namespace

int sampling_stride(const std::vector<std::uint8_t>& mask, int width, int height,
                    int sample_pixels) {
  for (int s = 1;; ++s) {
    int n = 0;
    for (int r = 0; r < height; r += s) {
      for (int c = 0; c < width; c += s) n += mask[static_cast<std::size_t>(r * width + c)] ? 1 : 0;
    }
    if (n <= sample_pixels || s >= std::max(width, height)) return s;
  }
}

ForestPrediction predict_forest(const ForestD& forest, const std::vector<std::uint16_t>& depth_mm,
                                int width, int height, const DepthCamera& camera,
                                const PredictOptions& o) {
  ForestPrediction out;
  std::vector<std::uint8_t> mask(depth_mm.size());
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = depth_mm[i] ? 1 : 0;
  out.stride = sampling_stride(mask, width, height, o.sample_pixels);
  const auto focal_q16 = static_cast<std::int32_t>(std::lround(camera.focal_px * 65536.0));
  const auto read = [&](int c, int r) -> int {
    if (c < 0 || r < 0 || c >= width || r >= height) return o.far_mm;
    const std::uint16_t d = depth_mm[static_cast<std::size_t>(r * width + c)];
    return d ? d : o.far_mm;
  };
  std::array<std::vector<Vote>, 20> votes;
  for (int r = 0; r < height; r += out.stride) {
    for (int c = 0; c < width; c += out.stride) {
      const std::uint16_t z = depth_mm[static_cast<std::size_t>(r * width + c)];
      if (!z) continue;
      if (static_cast<int>(out.sample_pixel.size()) >= o.sample_pixels) break;
      const std::int32_t scale = probe_scale_q16(focal_q16, z);
      const Vec3 point = camera.point_at(c, r, z);
      std::array<double, kPartCount> parts{};
      for (const TreeD& tree : forest.trees) {
        std::uint32_t i = 0;
        while (!tree.nodes[i].leaf) {
          const SplitNode& n = tree.nodes[i];
          const int f = read(c + probe_step(n.u[0], scale), r + probe_step(n.u[1], scale)) -
                        read(c + probe_step(n.v[0], scale), r + probe_step(n.v[1], scale));
          i = f < n.threshold_mm ? i + 1 : n.next;
        }
        const LeafD& leaf = tree.leaves[tree.nodes[i].next];
        const int top = leaf.top_part();
        parts[static_cast<std::size_t>(top)] += leaf.parts[static_cast<std::size_t>(top)];
        for (const JointVoteD& v : leaf.votes) {
          votes[static_cast<std::size_t>(v.joint)].push_back({point + v.offset_mm, v.weight});
        }
      }
      out.sample_pixel.push_back(static_cast<std::uint32_t>(r * width + c));
      out.sample_part.push_back(
          static_cast<std::uint8_t>(std::max_element(parts.begin(), parts.end()) - parts.begin()));
    }
  }
  const auto bandwidth = [&](std::size_t j) {
    return o.bandwidth_mm[j] > 0 ? o.bandwidth_mm[j] : 80;
  };
  for (std::size_t j = 0; j < 20; ++j) {
    out.joints[j] = densest_mode(votes[j], bandwidth(j), o.iterations, o.seeds);
  }
  if (o.pair_limbs) {
    // Each limb pair below its already placed parents, outward along the chains.
    struct Link {
      int left, right, parent_left, parent_right;
    };
    // The legs only: the arms' sides the leaves tell well from the body beside them, while
    // two legs look alike (measured on MSR Action3D s09-s10: knees right in 0.29 of frames
    // by their own votes, 0.91 this way; elbows 0.83 by their own votes, 0.73 this way).
    static constexpr Link kLinks[] = {{13, 17, 12, 16}, {14, 18, 13, 17}, {15, 19, 14, 18}};
    for (const Link& l : kLinks) {
      const auto L = static_cast<std::size_t>(l.left), R = static_cast<std::size_t>(l.right);
      std::array<JointEstimate, 2> m =
          pair_modes(votes[L], votes[R], bandwidth(L), o.iterations, o.seeds);
      if (!m[0].voted) continue;
      const Vec3 pl = out.joints[static_cast<std::size_t>(l.parent_left)].position_mm;
      const Vec3 pr = out.joints[static_cast<std::size_t>(l.parent_right)].position_mm;
      const double keep = squared(m[0].position_mm - pl) + squared(m[1].position_mm - pr);
      const double swap = squared(m[0].position_mm - pr) + squared(m[1].position_mm - pl);
      if (swap < keep) std::swap(m[0], m[1]);
      out.joints[L] = m[0];
      out.joints[R] = m[1];
    }
  }
  return out;
}

}  // namespace puppet::trainer::tracker
