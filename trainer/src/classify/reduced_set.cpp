#include "classify/reduced_set.h"

#include <algorithm>
#include <limits>
#include <map>
#include <random>

namespace puppet::trainer {

namespace {

// A uniform number in [0, 1) from mt19937's fully specified output (the standard library's
// distributions differ between implementations; this does not).
double uniform(std::mt19937& rng) {
  return static_cast<double>(rng()) / 4294967296.0;
}

std::vector<std::size_t> shares(const std::map<int, std::vector<Eigen::Index>>& rows_of,
                                std::size_t total) {
  std::vector<std::size_t> share(rows_of.size(), 0);
  std::vector<std::size_t> size;
  for (const auto& entry : rows_of) size.push_back(entry.second.size());
  std::size_t left = total;
  std::vector<bool> open(size.size(), true);
  // Water filling: equal shares, capped by each class's size, until nothing is left.
  while (left > 0) {
    std::size_t open_count = 0;
    for (std::size_t c = 0; c < size.size(); ++c) open_count += open[c];
    if (open_count == 0) break;
    const std::size_t each = std::max<std::size_t>(1, left / open_count);
    bool moved = false;
    for (std::size_t c = 0; c < size.size() && left > 0; ++c) {
      if (!open[c]) continue;
      const std::size_t add = std::min({each, size[c] - share[c], left});
      share[c] += add;
      left -= add;
      moved = moved || add > 0;
      if (share[c] == size[c]) open[c] = false;
    }
    if (!moved) break;
  }
  return share;
}

// Points per matrix product of the assignment step (centres x 1024 doubles at most).
constexpr Eigen::Index kAssignBlock = 1024;

}  // namespace

Eigen::MatrixXd kmeans_centres(const Eigen::MatrixXd& x, std::size_t k, unsigned seed,
                               int iterations) {
  const Eigen::Index n = x.rows();
  const auto kk = static_cast<Eigen::Index>(k);
  if (kk >= n) return x;
  std::mt19937 rng(seed);
  Eigen::MatrixXd centres(kk, x.cols());
  // k-means++: each next centre drawn with probability proportional to the squared
  // distance to the nearest centre so far.
  Eigen::VectorXd nearest = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  Eigen::Index pick = static_cast<Eigen::Index>(uniform(rng) * static_cast<double>(n));
  for (Eigen::Index c = 0; c < kk; ++c) {
    centres.row(c) = x.row(pick);
    // Column by column over x (it is column-major), not point by point.
    nearest = nearest.cwiseMin((x.rowwise() - centres.row(c)).rowwise().squaredNorm());
    const double total = nearest.sum();
    if (total <= 0) {
      centres.conservativeResize(c + 1, x.cols());
      return centres;
    }
    double target = uniform(rng) * total;
    pick = n - 1;
    for (Eigen::Index r = 0; r < n; ++r) {
      target -= nearest(r);
      if (target < 0) {
        pick = r;
        break;
      }
    }
  }
  std::vector<Eigen::Index> owner(static_cast<std::size_t>(n), 0);
  const Eigen::MatrixXd x_t = x.transpose();  // one point per column
  for (int it = 0; it < iterations; ++it) {
    bool changed = false;
    // |x - c|^2 = |x|^2 - 2 x.c + |c|^2, and |x|^2 is the same for every centre: the nearest
    // centre of each point from a matrix product (column r: point r against every centre),
    // a block of points at a time to bound the memory.
    const Eigen::VectorXd centre_norms = centres.rowwise().squaredNorm();
    for (Eigen::Index first = 0; first < n; first += kAssignBlock) {
      const Eigen::Index count = std::min(kAssignBlock, n - first);
      Eigen::MatrixXd score = -2.0 * (centres * x_t.middleCols(first, count));
      score.colwise() += centre_norms;
      for (Eigen::Index i = 0; i < count; ++i) {
        Eigen::Index best = 0;
        score.col(i).minCoeff(&best);
        const auto r = static_cast<std::size_t>(first + i);
        if (owner[r] != best || it == 0) changed = true;
        owner[r] = best;
      }
    }
    if (!changed) break;
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(kk, x.cols());
    Eigen::VectorXd count = Eigen::VectorXd::Zero(kk);
    for (Eigen::Index r = 0; r < n; ++r) {
      sum.row(owner[static_cast<std::size_t>(r)]) += x.row(r);
      count(owner[static_cast<std::size_t>(r)]) += 1;
    }
    // An emptied centre stays where it was.
    for (Eigen::Index c = 0; c < kk; ++c) {
      if (count(c) > 0) centres.row(c) = sum.row(c) / count(c);
    }
  }
  return centres;
}

ReducedSet kmeans_reduced_set(const Eigen::MatrixXd& x, const std::vector<int>& y,
                              std::size_t total, unsigned seed, int iterations) {
  std::map<int, std::vector<Eigen::Index>> rows_of;
  for (std::size_t r = 0; r < y.size(); ++r) rows_of[y[r]].push_back(static_cast<Eigen::Index>(r));
  const std::vector<std::size_t> share = shares(rows_of, total);
  ReducedSet out;
  std::vector<Eigen::MatrixXd> parts;
  Eigen::Index rows = 0;
  std::size_t c = 0;
  for (const auto& [label, members] : rows_of) {
    const std::size_t k = share[c++];
    if (k == 0) continue;
    Eigen::MatrixXd mine(static_cast<Eigen::Index>(members.size()), x.cols());
    for (std::size_t i = 0; i < members.size(); ++i)
      mine.row(static_cast<Eigen::Index>(i)) = x.row(members[i]);
    parts.push_back(kmeans_centres(mine, k, seed + static_cast<unsigned>(label), iterations));
    out.y.insert(out.y.end(), static_cast<std::size_t>(parts.back().rows()), label);
    rows += parts.back().rows();
  }
  out.x.resize(rows, x.cols());
  Eigen::Index at = 0;
  for (const Eigen::MatrixXd& part : parts) {
    out.x.middleRows(at, part.rows()) = part;
    at += part.rows();
  }
  return out;
}

}  // namespace puppet::trainer
